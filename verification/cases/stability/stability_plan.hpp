#pragma once
// The stability map of issue 7 ("Stability at the extremes"): the equilibrium rod
// (docs/formulation.md §6.3, verification/cases/morris/equilibrium_rod.toml) with one parameter varied per axis
// around the base case (sigma = 1, c = 20, rho_drop / rho_outer = 1, quintic hdx 1.5, automatic
// dt), at 25 particles across the box (dx = 0.04, R = 6.25 dx: the coarsest level of the Morris
// rod study, whose pressure-jump errors at 25, 50, 100 across are in reports/results/morris), so
// that the map's 60 cells (51 distinct runs), to t = 10 but for c = 200 (t = 2), fit in about an hour on one core.
#include <optional>
#include <string>
#include <vector>

#include "morris_case.hpp"
#include "scene/physics_config.hpp"

namespace sphst::stability {

enum class Axis {
  sigma,               // surface-tension coefficient, automatic dt (it shrinks with sigma)
  sound_speed,         // c of both phases (the Mach number), automatic dt
  density_ratio,       // rho0 of the drop over rho0 of the outer phase (1), automatic dt
  hdx,                 // h / dx, automatic dt
  dt_capillary_bound,  // fixed dt = k x capillary limit where the capillary limit binds (sigma = 10)
  dt_sound_bound,      // fixed dt = k x capillary limit where the sound limit binds (sigma = 0.1)
};
const char* axis_name(Axis axis);
Axis parse_axis(const std::string& name);  // std::invalid_argument naming the axes

// One cell of the map: every parameter of its run (the base case's but the axis').
struct Cell {
  Axis axis = Axis::sigma;
  double value = 1;  // the axis' value: sigma, c, density ratio, hdx or k = dt / capillary limit
  SurfaceTensionModel model = SurfaceTensionModel::csf;
  double sigma = 1, sound_speed = 20, density_ratio = 1, hdx = 1.5;
  std::optional<double> dt_over_capillary;  // fixed dt = k x the capillary limit at t = 0, allow_unstable_dt; nullopt: auto
  int particles_across = 25;
  double t_end = 10;
  // Names the run: equal for the cells of different axes that are the same run (the base case).
  std::string run_label() const;
};

// The map's cells in table order: axis by axis, value by value, model by model. quick: the CI
// corners (base case, the largest sigma, the capillary-bound dt axis at 0.5 and 8 x the capillary
// limit) to t = 0.5.
std::vector<Cell> map_cells(bool quick, const std::vector<SurfaceTensionModel>& models, const std::vector<Axis>& axes);

// The drop-case configuration of a cell (a fixed dt is computed from the capillary limit of the
// cell's own scene).
morris_cases::DropCaseConfig drop_case_config(const Cell& cell);

}  // namespace sphst::stability
