#pragma once
// The Neumann-triangle lens (Hu & Adams 2006; docs/formulation.md §6.7; issue 8): verification/cases/three_phase/
// neumann_lens.toml (equal coefficients) or neumann_lens_unequal.toml run with a chosen
// surface-tension model and resolution until the lens has settled, then its shape measured:
// circles fitted to the 0/2 and 1/2 interfaces, a line to the 0/1 interface away from the lens,
// the triple points where the two circles meet, and there the angle inside each phase between
// the interfaces' tangents, compared with the Neumann triangle of the pair coefficients.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "particles/particles.hpp"
#include "scene/physics_config.hpp"
#include "scene/scene_config.hpp"

namespace sphst::three_phase {

enum class SigmaSet { equal, unequal };  // neumann_lens.toml, neumann_lens_unequal.toml
const char* sigma_set_name(SigmaSet set);

struct LensConfig {
  SurfaceTensionModel model = SurfaceTensionModel::csf;
  SigmaSet sigmas = SigmaSet::equal;
  int resolution = 50;          // particles across the unit box: dx = 1 / resolution
  std::optional<double> t_end;  // the scene's when not given
  int record_every = 20;
  std::string label() const;    // e.g. "neumann_lens_equal_csf_n50"
};

// The angles inside phases 0, 1, 2 (radians) at a triple point of the lens, by the Neumann
// triangle: s01 t01 + s02 t02 + s12 t12 = 0 for the unit tangents t_kl leaving the triple point,
// so by the law of cosines cos(theta_0) = (s12^2 - s01^2 - s02^2) / (2 s01 s02) and cyclically.
std::array<double, 3> neumann_angles(double sigma_01, double sigma_02, double sigma_12);

// The measured shape of a lens (2D, phase 2 on the flat 0/1 interface).
struct LensShape {
  struct Circle {
    double cx = 0, cy = 0, radius = 0, rms = 0;  // rms distance of the points from the circle
    int points = 0;
  };
  Circle arc_02, arc_12;          // the lens's lower (0/2) and upper (1/2) interfaces
  double line_y0 = 0, line_slope = 0, line_rms = 0;  // the 0/1 interface y = y0 + slope x, away from the lens
  int line_points = 0;
  bool valid = false;             // two circles that intersect
  std::array<std::array<double, 2>, 2> triple_points{};  // left, right (where the circles meet)
  std::array<std::array<double, 3>, 2> angles{};         // [left/right][phase]: radians
  double line_offset = 0;         // largest |y_triple - line(x_triple)|: how far the triple points sit from the line
  double area = 0;                // lens area enclosed by the two arcs (between the triple points)
  double perimeter = 0;           // length of the two arcs between the triple points
};

// Interface points are the midpoints of the pairs of particles of the two phases closer than
// 1.5 dx (minimum image in x); points within `exclusion` of another interface's points (the
// triple junction, where the SPH interfaces are smeared together) are left out of the fits, as
// are 0/1 points farther than 0.25 from y = 0.5 (the scene's other flat interface).
LensShape measure_lens(const Particles<2>& p, double dx, double box_x, double exclusion);

struct LensSample {
  double t, kinetic_energy, max_speed, surface_energy;
};

struct LensResult {
  LensConfig config;
  double dx = 0, h = 0, support = 0, t_end = 0;
  std::array<double, 3> sigma_pairs{};  // s01, s02, s12
  std::array<double, 3> phase_sigma{};  // sigma_0, sigma_1, sigma_2
  std::array<double, 3> neumann{};      // exact angles inside phases 0, 1, 2 (radians)
  double initial_area = 0;              // pi R0^2 of the initial disc
  double lens_volume_t0 = 0, lens_volume = 0;  // sum of V = m / rho over phase 2, at t = 0 and the end
  double pressure_lens = 0, pressure_outside = 0;  // mean EOS p in the lens core and in phases 0, 1 away from it
  LensShape shape;
  std::vector<std::array<double, 3>> final_particles;  // x, y, phase of every owned particle at the end
  std::vector<LensSample> samples;
  bool blown_up = false;
  std::string blow_up_reason;
  long steps = 0, particles = 0;
  double wall_seconds = 0;
};

// The largest relative error of the six angles at the two triple points against `neumann`: the lens
// gate's measure (test_three_phase.cpp), written by the study as its summary's largest_angle_error.
double largest_angle_error(const LensShape& shape, const std::array<double, 3>& neumann);

// The scene a configuration runs: the scene file with the configuration's overrides.
SceneConfig lens_scene(const LensConfig& config);

LensResult run_lens(const LensConfig& config);

}  // namespace sphst::three_phase
