#pragma once
// The hydrostatic pressure of a lattice-filled scene at rest under gravity along one axis: the
// solution of dp/dd = |g| rho(p) in the depth d below the top (the domain's end against g, p = 0
// there), rho(p) the density of pressure p under each phase's EOS and the phases those of the
// fill (setup/lattice_fill.hpp). Integrated cell by cell from the top down (one classical
// Runge-Kutta step per cell, error O((|g| dx / c^2)^5) of the cell's increment), which follows
// layers that end on lattice cell faces exactly. Negative beyond the top (a wall particle there).
#include <array>

#include "physics/equation_of_state.hpp"
#include "scene/scene_config.hpp"

namespace sphst {

// The scene must have gravity along exactly one axis (read_scene_config checks it for
// [initial] hydrostatic).
Real hydrostatic_pressure(const SceneConfig& scene, const EquationOfState& eos, const std::array<Real, 3>& x);

}  // namespace sphst
