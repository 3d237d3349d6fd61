#pragma once
// Weakly compressible flow (FORMULATION.md §2) assembled from a scene's choices: density by
// summation or continuity, an EOS per phase, the pressure force in the symmetric or p/rho^2
// form, a viscosity model or none, XSPH and the thermal energy equation only when asked for.
// evaluate() computes the rates at the current state; a term that is not selected runs no
// loop and owns no array.
#include <vector>

#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"
#include "physics/equation_of_state.hpp"
#include "run/stage_timers.hpp"
#include "scene/scene_config.hpp"

namespace sphst {

// Time derivatives from one evaluation. Optional arrays are empty unless their term is on.
template <int Dim>
struct Rates {
  std::vector<Vec<Dim>> acceleration;
  std::vector<Real> density_rate;       // continuity density only
  std::vector<Vec<Dim>> xsph_velocity;  // XSPH only: added to v when moving particles
  std::vector<Real> energy_rate;        // thermal energy equation only
  Real max_acceleration = 0;            // max |a| over owned particles, for the force limit
};

template <int Dim>
class FluidModel {
 public:
  explicit FluidModel(const SceneConfig& scene);

  const PhysicsConfig& physics() const { return physics_; }
  const EquationOfState& eos() const { return eos_; }
  Real h() const { return h_; }
  Real support() const { return support_; }
  Real max_sound_speed() const { return c_max_; }
  Real max_kinematic_viscosity() const { return nu_max_; }

  // Sizes the rate arrays and the particles' optional arrays this model uses.
  void allocate(Particles<Dim>& particles, Rates<Dim>& rates) const;

  // Density (summation), pressure (EOS) and every selected rate at the current state. The
  // particles must be sorted by the grid's last build.
  void evaluate(Particles<Dim>& particles, const CellGrid<Dim>& grid, Rates<Dim>& rates, StageTimers& timers) const;

  // Sum of m u(rho) over owned particles (storage order).
  Real compressional_energy(const Particles<Dim>& particles) const;

 private:
  PhysicsConfig physics_;
  EquationOfState eos_;
  KernelType kernel_;
  Real h_, support_, c_max_ = 0, nu_max_ = 0;
  std::vector<Real> mu_, c_;  // per phase
};

}  // namespace sphst
