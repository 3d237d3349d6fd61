#pragma once
// Weakly compressible flow (docs/formulation.md §2) assembled from a scene's choices: density by
// summation or continuity, an EOS per phase, the pressure force in the symmetric or p/rho^2
// form, a viscosity model or none, XSPH, particle shifting and the thermal energy equation only
// when asked for, a surface-tension model (docs/formulation.md §4) with the interface geometry
// it needs, gravity, and wall particles when the scene has walls.
// evaluate() computes the rates at the current state; a term that is not selected runs no
// loop and owns no array.
#include <string>
#include <vector>

#include "interface/interface_fields.hpp"
#include "surface_tension/surface_tension.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"
#include "physics/equation_of_state.hpp"
#include "physics/evaluation_context.hpp"
#include "run/stage_timers.hpp"
#include "scene/scene_config.hpp"

namespace sphst {

// Time derivatives from one evaluation. Optional arrays are empty unless their term is on.
template <int Dim>
struct Rates : NamedArrays<Rates<Dim>> {
  std::vector<Vec<Dim>> acceleration;
  std::vector<Vec<Dim>> viscous_acceleration;  // a viscosity model only: its part of `acceleration`, for the energy budget
  std::vector<Real> density_rate;       // continuity density only
  std::vector<Vec<Dim>> xsph_velocity;  // XSPH only: added to v when moving particles
  std::vector<Vec<Dim>> shifting_velocity;  // particle shifting only: added to v when moving particles
  std::vector<Real> energy_rate;        // thermal energy equation only
  std::vector<Real> force_pressure;     // the pressure the pressure force sees, when a model replaces p (p*)
  InterfaceFields<Dim> interface;       // colour, normals, curvature: two-phase surface tension only
  std::vector<InterfaceFields<Dim>> phase_interface;  // three or more phases: the geometry of each phase's colour C_k
  std::vector<Real> phase_color;        // three or more phases: C_k of the phase being computed (scratch, not state)
  Real max_acceleration = 0;            // max |a| over owned particles, for the force limit

  // Every per-particle array, the interface geometry's included: see NamedArrays.
  template <class Self, class Fn>
  static void visit_arrays(Self& r, Fn& fn) {
    fn("acceleration", r.acceleration); fn("viscous_acceleration", r.viscous_acceleration); fn("density_rate", r.density_rate); fn("xsph_velocity", r.xsph_velocity);
    fn("shifting_velocity", r.shifting_velocity); fn("energy_rate", r.energy_rate);
    fn("force_pressure", r.force_pressure);
    r.interface.for_each_array([&](const char* name, auto& array) { fn((std::string("interface.") + name).c_str(), array); });
    for (std::size_t k = 0; k < r.phase_interface.size(); ++k)
      r.phase_interface[k].for_each_array([&](const char* name, auto& array) {
        fn(("phase_interface." + std::to_string(k) + "." + name).c_str(), array);
      });
  }
};

template <int Dim>
class FluidModel {
 public:
  // The surface-tension model is the scene's, or `surface_tension` when given: a model built
  // outside the registry (a user's own, or a deliberately broken one in a test), used with the
  // scene's sigma and geometry.
  explicit FluidModel(const SceneConfig& scene, const SurfaceTensionModelEntry<Dim>* surface_tension = nullptr);

  const PhysicsConfig& physics() const { return scene_.physics; }
  const EquationOfState& eos() const { return eos_; }
  // The kernel stages, sigma, reliable_eps and dx, derived once from the scene.
  const EvaluationContext& context() const { return context_; }
  Real h() const { return context_.flow.h; }
  Real support() const { return context_.support; }
  Real max_sound_speed() const { return c_max_; }
  Real max_kinematic_viscosity() const { return nu_max_; }
  bool has_surface_tension() const { return surface_tension_ != nullptr; }
  // Capillary limit (docs/formulation.md §5) with rho_avg the mean of the two phases' rho0 (with three
  // or more phases: of the worst pair, surface_tension/phase_wise.hpp); unbounded without surface
  // tension.
  Real capillary_time_step() const;

  // Sizes the rate arrays and the particles' optional arrays this model uses.
  void allocate(Particles<Dim>& particles, Rates<Dim>& rates) const;

  // Density (summation), pressure (EOS), the wall particles' state (physics/wall_boundary.hpp)
  // and every selected rate at the current state, over the pairs of `neighbours` (within
  // support() at the current positions). `wall_neighbours`, the wall particles' pairs with the
  // owned ones (NeighbourList::build_for_points), is needed only when there are wall particles.
  void evaluate(Particles<Dim>& particles, const NeighbourList<Dim>& neighbours, Rates<Dim>& rates, StageTimers& timers,
                const NeighbourList<Dim>* wall_neighbours = nullptr) const;

  // The surface-tension model's acceleration alone at the state of the last evaluate() (its
  // interface fields in `rates`), written over `out` (an [output] field; the singularity-free
  // form's p* is its other part). The same sums evaluate() added to the acceleration.
  void surface_tension_acceleration(const Particles<Dim>& particles, const NeighbourList<Dim>& neighbours,
                                    const Rates<Dim>& rates, std::span<Vec<Dim>> out) const;

  // Sum of m u(rho) over owned particles (storage order).
  Real compressional_energy(const Particles<Dim>& particles) const;
  // -sum m g . x over owned particles (0 without gravity).
  Real potential_energy(const Particles<Dim>& particles) const;
  // sigma sum V |n| from the last evaluation's geometry (three or more phases: sum_k sigma_k
  // sum V |n_k|; 0 without surface tension).
  Real surface_energy(const Particles<Dim>& particles, const Rates<Dim>& rates) const;

 private:
  SceneConfig scene_;
  const SurfaceTensionModelEntry<Dim>* surface_tension_;  // null without surface tension
  EvaluationContext context_;
  EquationOfState eos_;
  Real c_max_ = 0, nu_max_ = 0;
  Vec<Dim> gravity_ = Vec<Dim>::Zero();
  std::vector<Real> mu_, c_;  // per phase
};

}  // namespace sphst
