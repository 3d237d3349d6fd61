#pragma once
// The measurements of a drop (the particles of phase 1 in another phase) that the drop cases
// record and `sphst analyse` computes from a run's particle files: the pressure jump across the
// interface, the parasitic speeds, the shape (deformation moment, semi-axis, equivalent and
// dividing radii) and how far the phases have mixed.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "particles/particles.hpp"
#include "scene/scene_config.hpp"
#include "run/diagnostics.hpp"
#include "setup/scene_domain.hpp"

namespace sphst::analysis {

// A particle has crossed the interface when it lies more than this many dx on the wrong side of
// the drop's dividing circle (DropSample::dividing_radius): the first layer of the other phase is
// centred about dx/2 beyond the dividing circle and the second about 1.5 dx, so a crossed particle
// sits among the other phase's second layer, beyond any re-packing of the interface layers (which
// moves a particle by at most dx/2). The margin of the static-interface study
// (surface_tension_cases/static_interface.hpp).
inline constexpr double crossing_margin_dx = 1.5;

struct DropSample {
  double t;
  double kinetic_energy, max_speed, mean_speed;
  double pressure_jump;        // mean p (EOS, not p*) inside r < R - support minus outside r > R + support
  double deformation;          // D = <(x - xc)^2> - <(y - yc)^2> over the drop; 3D: <x^2> - (<y^2> + <z^2>)/2 (mode 2 about x)
  double x_semi_axis;          // half the x-extent of the drop
  double quarter_com_x;        // x - xc of the centre of mass of the drop's quarter x > xc, y > yc
  double equivalent_radius;    // sqrt(2 <|x - xc|^2>): R for a disc; sqrt(5/3 <|x - xc|^2>) for a ball
  double corner_radius;        // largest |x - xc| over the drop (a square's corner, a circle's R)
  double dividing_radius;      // R_d = sqrt(V_drop / pi) (3D: cbrt(3 V_drop / (4 pi))), V_drop = sum of m / rho over the drop
  int crossed;                 // particles more than crossing_margin_dx dx on the wrong side of R_d
  // rms width of the radial colour transition: the phase fraction f(r) falls from 1 to 0 across
  // the interface, and the variance of -f'(r) about R_d is 2 int (r - R_d)(f - H(R_d - r)) dr (by
  // parts); with the volume element S dr (S = 2 pi R_d, 3D 4 pi R_d^2) it is, over the particles on
  // the wrong side of R_d, 2 sum V |r - R_d| / S. Zero for a sharp interface whatever the lattice; dx when about half
  // of the particle pairs either side of the interface have swapped.
  double transition_width;
};

// Radius of the disc (ball) of this area (volume), and the length (area) of its boundary.
inline Real equal_volume_radius(int dim, Real volume) {
  return dim == 2 ? std::sqrt(volume / std::numbers::pi) : std::cbrt(3 * volume / (4 * std::numbers::pi));
}
inline Real sphere_surface(int dim, Real radius) { return dim == 2 ? 2 * std::numbers::pi * radius : 4 * std::numbers::pi * radius * radius; }

// The drop a scene places: its first region of phase 1 that is a disc, sphere or box (not a band),
// with its centre and nominal radius (a box's: that of the disc or ball of its area or volume).
struct NominalDrop {
  std::array<Real, 3> center{};
  Real radius = 0;
};
inline std::optional<NominalDrop> nominal_drop(const SceneConfig& scene) {
  for (const RegionConfig& r : scene.regions) {
    if (r.phase != 1 || r.shape == RegionConfig::Shape::band) continue;
    NominalDrop drop;
    Real volume = 1;
    for (std::size_t k = 0; k < static_cast<std::size_t>(scene.dim); ++k) {
      drop.center[k] = r.shape == RegionConfig::Shape::ball ? r.center[k] : 0.5 * (r.min[k] + r.max[k]);
      volume *= r.max[k] - r.min[k];
    }
    drop.radius = r.shape == RegionConfig::Shape::ball ? r.radius : equal_volume_radius(scene.dim, volume);
    return drop;
  }
  return std::nullopt;
}

// Measures the drop (phase 1) at time t in the frame of its centroid (d: the state's diagnostics); positions by minimum image from the
// nominal centre, so a drop across the periodic boundary is measured whole.
template <int Dim>
DropSample measure_drop(const Particles<Dim>& p, const Domain<Dim>& domain, const Diagnostics& d, Real t, const Vec<Dim>& center,
                        Real radius, Real support, Real dx) {
  const auto n = static_cast<std::size_t>(p.owned);
  Vec<Dim> centroid = Vec<Dim>::Zero();
  Real drop_mass = 0, drop_volume = 0, speed_sum = 0;
  for (std::size_t a = 0; a < n; ++a) {
    speed_sum += p.velocity[a].norm();
    if (p.phase[a] != 1) continue;
    centroid += p.mass[a] * domain.minimum_image(p.position[a] - center);
    drop_mass += p.mass[a];
    drop_volume += p.mass[a] / p.density[a];
  }
  centroid /= drop_mass;
  const Real dividing = equal_volume_radius(Dim, drop_volume), margin = crossing_margin_dx * dx;
  Vec<Dim> second_moment = Vec<Dim>::Zero();  // sum m x_k^2 over the drop
  Real x_min = 0, x_max = 0, corner = 0, quarter_x = 0, quarter_mass = 0;
  Real p_in = 0, p_out = 0, misplaced = 0;
  Index n_in = 0, n_out = 0;
  int crossed = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const Vec<Dim> r = domain.minimum_image(p.position[a] - center) - centroid;
    const Real distance = r.norm();
    if (distance < radius - support) p_in += p.pressure[a], ++n_in;
    if (distance > radius + support) p_out += p.pressure[a], ++n_out;
    const Real wrong_side = p.phase[a] == 1 ? distance - dividing : dividing - distance;  // > 0: on the other phase's side
    if (wrong_side > 0) misplaced += p.mass[a] / p.density[a] * wrong_side;
    crossed += wrong_side > margin;
    if (p.phase[a] != 1) continue;
    second_moment += p.mass[a] * r.cwiseProduct(r);
    x_min = std::min(x_min, r[0]);
    x_max = std::max(x_max, r[0]);
    corner = std::max(corner, distance);
    if (r[0] > 0 && r[1] > 0) quarter_x += p.mass[a] * r[0], quarter_mass += p.mass[a];
  }
  const Vec<Dim> mean_square = second_moment / drop_mass;
  DropSample s{};
  s.t = t;
  s.kinetic_energy = d.kinetic_energy;
  s.max_speed = d.max_speed;
  s.mean_speed = speed_sum / static_cast<Real>(n);
  s.pressure_jump = (n_in > 0 && n_out > 0) ? p_in / static_cast<Real>(n_in) - p_out / static_cast<Real>(n_out) : NAN;
  s.deformation = mean_square[0] - mean_square.tail(Dim - 1).sum() / (Dim - 1);
  s.x_semi_axis = 0.5 * (x_max - x_min);
  s.quarter_com_x = quarter_mass > 0 ? quarter_x / quarter_mass : 0;
  s.equivalent_radius = std::sqrt((Dim + 2) / Real(Dim) * mean_square.sum());  // <r^2> = d R^2 / (d + 2) in a ball
  s.corner_radius = corner;
  s.dividing_radius = dividing;
  s.crossed = crossed;
  s.transition_width = std::sqrt(2 * misplaced / sphere_surface(Dim, dividing));  // DropSample::transition_width
  return s;
}

}  // namespace sphst::analysis
