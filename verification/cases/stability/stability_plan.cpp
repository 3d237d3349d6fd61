#include "stability_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "case_scene.hpp"
#include "physics/fluid_model.hpp"
#include "physics/time_step_limits.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::stability {
namespace {

constexpr Axis all_axes[] = {Axis::sigma, Axis::sound_speed, Axis::density_ratio, Axis::hdx, Axis::dt_capillary_bound,
                             Axis::dt_sound_bound};

// The dt axis needs the capillary and sound limits apart (docs/formulation.md §5). At h = 1.5 dx =
// 0.06 their ratio is dt_sound / dt_capillary = sqrt(2 pi sigma / (rho h)) / c = 10.2 sqrt(sigma) / c
// (0.51 in the base case), and the capillary limit binds only where sigma / c^2 > 0.0096, i.e. the
// Laplace jump is more than 3.8 % of rho c^2: the separation costs compressibility.
// sigma = 10, c = 20: the capillary limit is 0.62 x the sound limit (the jump 10 % of rho c^2, the
// edge of weak compressibility), so k <= 1 is within both limits and k >= 2 exceeds both.
constexpr double capillary_bound_sigma = 10;
// sigma = 0.1, c = 20: the capillary limit is 6.2 x the sound limit, so every k >= 0.5 exceeds the
// sound limit (by 3.1 to 50 x) and k < 1 is within the capillary limit.
constexpr double sound_bound_sigma = 0.1;

// The values per axis: the ends of the ranges of issue 7 and one or two between, as many as fit
// the map into an hour on one core shared with other work (25 across: a base-case run to t = 10 is
// about 13,000 steps, 40 s of one free core). On the capillary-bound dt axis k = 1 is left out: the
// sigma axis' automatic-dt run at sigma = 10 is nearly that run (its dt is the capillary limit, the
// smallest at t = 0).
std::vector<double> axis_values(Axis axis, bool quick) {
  switch (axis) {
    case Axis::sigma: return quick ? std::vector<double>{1e3} : std::vector<double>{1e-3, 1, 10, 100, 1e3};
    case Axis::sound_speed: return quick ? std::vector<double>{} : std::vector<double>{5, 20, 200};
    case Axis::density_ratio: return quick ? std::vector<double>{} : std::vector<double>{1, 2, 10};
    case Axis::hdx: return quick ? std::vector<double>{1.5} : std::vector<double>{0.8, 1.5, 2.5};
    case Axis::dt_capillary_bound: return quick ? std::vector<double>{0.5, 8} : std::vector<double>{0.5, 2, 8};
    case Axis::dt_sound_bound: return quick ? std::vector<double>{} : std::vector<double>{0.5, 2, 8};
  }
  return {};
}

constexpr double full_t_end = 10;  // issue 7's long runs: 8 viscous decay times R^2 / nu = 1.25
constexpr double quick_t_end = 0.5;  // CI: 40 % of R^2 / nu, 20 acoustic crossings R / c of the drop
// c = 200 needs 10 x the base case's steps (dt = 0.25 h / c): run to t = 2 (1.6 x R^2 / nu, past the
// start-up transient) so that the map fits its hour; its rows carry t_end = 2 and the report says so.
constexpr double costly_sound_speed = 200, costly_t_end = 2;

Cell cell_on(Axis axis, double value, SurfaceTensionModel model, bool quick) {
  Cell c;
  c.axis = axis;
  c.value = value;
  c.model = model;
  c.t_end = quick ? quick_t_end : full_t_end;
  switch (axis) {
    case Axis::sigma: c.sigma = value; break;
    case Axis::sound_speed: c.sound_speed = value; break;
    case Axis::density_ratio: c.density_ratio = value; break;
    case Axis::hdx: c.hdx = value; break;
    case Axis::dt_capillary_bound: c.sigma = capillary_bound_sigma, c.dt_over_capillary = value; break;
    case Axis::dt_sound_bound: c.sigma = sound_bound_sigma, c.dt_over_capillary = value; break;
  }
  if (!quick && c.sound_speed >= costly_sound_speed) c.t_end = costly_t_end;
  return c;
}

}  // namespace

const char* axis_name(Axis axis) {
  switch (axis) {
    case Axis::sigma: return "sigma";
    case Axis::sound_speed: return "sound_speed";
    case Axis::density_ratio: return "density_ratio";
    case Axis::hdx: return "hdx";
    case Axis::dt_capillary_bound: return "dt_capillary_bound";
    case Axis::dt_sound_bound: return "dt_sound_bound";
  }
  return "";
}

Axis parse_axis(const std::string& name) {
  std::string known;
  for (Axis a : all_axes) {
    if (name == axis_name(a)) return a;
    known += std::string(known.empty() ? "" : ", ") + axis_name(a);
  }
  throw std::invalid_argument("unknown axis '" + name + "' (" + known + ")");
}

std::string Cell::run_label() const {
  char text[240];
  std::snprintf(text, sizeof text, "%s_sigma%g_c%g_ratio%g_hdx%g_n%d_t%g", surface_tension_model<2>(model).name, sigma,
                sound_speed, density_ratio, hdx, particles_across, t_end);
  std::string label = text;
  if (dt_over_capillary) {
    std::snprintf(text, sizeof text, "_dt%gxcap", *dt_over_capillary);
    label += text;
  }
  return label;
}

std::vector<Cell> map_cells(bool quick, const std::vector<SurfaceTensionModel>& models, const std::vector<Axis>& axes) {
  std::vector<Cell> cells;
  for (Axis axis : axes.empty() ? std::vector<Axis>(std::begin(all_axes), std::end(all_axes)) : axes)
    for (double value : axis_values(axis, quick))
      for (SurfaceTensionModel model : models) cells.push_back(cell_on(axis, value, model, quick));
  return cells;
}

morris_cases::DropCaseConfig drop_case_config(const Cell& cell) {
  morris_cases::DropCaseConfig c;
  c.drop_case = morris_cases::DropCase::equilibrium_rod;
  c.model = cell.model;
  c.hdx = cell.hdx;
  c.particles_across = cell.particles_across;
  c.t_end = cell.t_end;
  char text[96];
  std::snprintf(text, sizeof text, "physics.surface_tension.sigma=%.17g", cell.sigma);
  c.overrides.push_back(text);
  for (const char* phase : {"phase.0", "phase.1"}) {
    std::snprintf(text, sizeof text, "%s.c=%.17g", phase, cell.sound_speed);
    c.overrides.push_back(text);
  }
  std::snprintf(text, sizeof text, "phase.1.rho0=%.17g", cell.density_ratio);  // the drop; the outer phase keeps rho0 = 1
  c.overrides.push_back(text);
  // The limits of the cell's own scene at rest (the force limit needs the particles; it never
  // binds at rest here): the fixed dt, and the step count that sets the sampling.
  const FluidModel<2> model(morris_cases::drop_case_scene(c));
  double dt = std::min({sound_time_step_limit(model.h(), model.max_sound_speed(), 0),
                        viscous_time_step_limit(model.h(), model.max_kinematic_viscosity()), model.capillary_time_step()});
  if (cell.dt_over_capillary) {
    dt = *cell.dt_over_capillary * model.capillary_time_step();
    std::snprintf(text, sizeof text, "time.dt=%.17g", dt);
    c.overrides.push_back(text);
    c.overrides.push_back("time.allow_unstable_dt=true");
  }
  c.record_every = std::max(1, static_cast<int>(cell.t_end / dt / 200));  // about 200 samples per run
  return c;
}

}  // namespace sphst::stability
