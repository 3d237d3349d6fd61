#pragma once
// The hydrostatic column between walls (verification/cases/hydrostatic/hydrostatic_column.toml; issue: beyond
// Morris, walls verified first on a hydrostatic column): the scene run at a chosen dx from its
// hydrostatic start, sampled for the spurious flow (max |v|) and the pressure profile against
// the exact isothermal column (plus the lattice sum's uniform offset). Used by the ctest gate
// (test_walls.cpp) and the study program (hydrostatic_study).
#include <string>
#include <vector>

#include "core/types.hpp"
#include "scene/scene_config.hpp"

namespace sphst::hydrostatic {

// Pressure at depth d below the top of an isothermal layer of rho0 (sound speed c, gravity g)
// whose top is at p_top: dp/dd = g (rho0 + p / c^2) gives (p_top + rho0 c^2) e^(g d / c^2) - rho0 c^2.
Real isothermal_layer_pressure(Real depth, Real p_top, Real rho0, Real c, Real g);

// The lattice sum S = sum_b dx^d W(|x_a - x_b|) of the scene's kernel and h at an interior lattice
// point (2D): a uniform lattice's summation density is S rho, not rho, so its pressure carries the
// uniform offset c^2 rho0 (S - 1), which no pressure force sees.
Real lattice_sum(const SceneConfig& scene);

struct ColumnSample {
  Real t, max_speed;
  Real max_pressure_error;  // max over fluid particles of |p - p_exact(y) - offset|
};

struct ColumnResult {
  Real dx = 0, t_end = 0, height = 0, gravity = 0, c = 0, rho0 = 0;
  Real offset = 0;  // c^2 rho0 (S - 1)
  std::vector<ColumnSample> samples;
  std::vector<Real> y, pressure, exact;  // the fluid particles at the end: height, p, p_exact + offset
  Real mass_change = 0, energy0 = 0, energy_change = 0;
  std::string blow_up;  // the reason, when the run blew up; empty otherwise
  long steps = 0, particles = 0, wall_particles = 0;
  double wall_seconds = 0;
  std::string label() const;  // e.g. "hydrostatic_column_dx0.02"
};

// Runs the scene's one-phase column at `dx` to `t_end`, sampling every `record_every` steps.
ColumnResult run_hydrostatic_column(Real dx, Real t_end, int record_every);

}  // namespace sphst::hydrostatic
