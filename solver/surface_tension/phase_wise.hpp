#pragma once
// Surface tension of three or more phases by the phase-wise decomposition (Hu & Adams 2006,
// J. Comput. Phys. 213:844; docs/formulation.md §3): one colour C_k per phase (1 on phase k,
// 0 elsewhere), its own interface geometry, and the scene's model applied to each with the
// per-phase coefficient sigma_k of phase_decomposition.hpp, the accelerations and the p*
// replacements summed over k (p* = p - sum_k sigma_k kappa_k c~_k). A two-phase scene keeps its
// one colour (the particles', C_1) and one geometry with sigma: with C_0 = 1 - C_1 the two
// phases' terms are one term with sigma_0 + sigma_1 = sigma, so it is not split.
#include <algorithm>
#include <limits>
#include <span>
#include <vector>

#include "interface/interface_fields.hpp"
#include "interface/interface_geometry.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"
#include "physics/sweep.hpp"
#include "scene/scene_config.hpp"
#include "surface_tension/surface_tension.hpp"
#include "surface_tension/surface_tension_pairs.hpp"

namespace sphst {

// The interface geometries surface tension needs, in arrays allocated once (sized to the
// particles): `two_phase` from the particles' colour, or, with three or more phases, per_phase[k]
// from C_k, written into `color` (one value per particle) before phase k's geometry is computed;
// each the model's own geometry when it has one, else that of docs/formulation.md §3.
template <int Dim>
void compute_surface_tension_geometry(const SceneConfig& scene, const EvaluationContext& context,
                                      const SurfaceTensionModelEntry<Dim>& model, const Particles<Dim>& p,
                                      const NeighbourList<Dim>& neighbours, InterfaceFields<Dim>& two_phase,
                                      std::span<InterfaceFields<Dim>> per_phase, std::span<Real> color) {
  const auto geometry = [&](InterfaceFields<Dim>& fields, std::span<const Real> c) {
    if (model.compute_geometry) model.compute_geometry(scene, context, p, neighbours, c, fields);
    else compute_interface_geometry(context, scene.interface, p, neighbours, fields, c);
  };
  if (!scene.physics.surface_tension_phases.multiphase()) {
    geometry(two_phase, {});
    return;
  }
  for (std::size_t k = 0; k < per_phase.size(); ++k) {
    for (std::size_t s = 0; s < static_cast<std::size_t>(p.size()); ++s) color[s] = p.phase[s] == static_cast<std::int32_t>(k) ? 1 : 0;
    geometry(per_phase[k], std::span<const Real>(color));
  }
}

// fn(inputs) once with the two-phase geometry and sigma, or once per phase k with its geometry
// and sigma_k.
template <int Dim, class Fn>
void for_each_surface_tension_input(const SceneConfig& scene, const EvaluationContext& context, const Particles<Dim>& p,
                                    const NeighbourList<Dim>& neighbours, const InterfaceFields<Dim>& two_phase,
                                    std::span<const InterfaceFields<Dim>> per_phase, Fn&& fn) {
  const SurfaceTensionPhases& phases = scene.physics.surface_tension_phases;
  if (!phases.multiphase()) {
    fn(SurfaceTensionInputs<Dim>{p, neighbours, two_phase, scene, context, context.sigma});
    return;
  }
  for (std::size_t k = 0; k < per_phase.size(); ++k)
    fn(SurfaceTensionInputs<Dim>{p, neighbours, per_phase[k], scene, context, phases.phase_sigma[k]});
}

// Surface energy: sigma sum_a V_a |n|_a of the two-phase geometry, or sum_k sigma_k sum_a V_a |n_k|_a.
template <int Dim>
Real surface_energy(const SceneConfig& scene, const Particles<Dim>& p, const InterfaceFields<Dim>& two_phase,
                    std::span<const InterfaceFields<Dim>> per_phase) {
  const SurfaceTensionPhases& phases = scene.physics.surface_tension_phases;
  if (!phases.multiphase()) return surface_energy(p, two_phase, scene.physics.surface_tension.sigma);
  Real energy = 0;
  for (std::size_t k = 0; k < per_phase.size(); ++k) energy += surface_energy(p, per_phase[k], phases.phase_sigma[k]);
  return energy;
}

// Capillary limit of the worst interface (docs/formulation.md §5): the smallest over the pairs of
// phases (i, j) with sigma_ij > 0 of the limit with rho_avg = (rho0_i + rho0_j)/2; for two
// phases the one pair with the scene's sigma.
inline Real capillary_time_step(const SceneConfig& scene, Real h) {
  const SurfaceTensionPhases& phases = scene.physics.surface_tension_phases;
  const auto rho_avg = [&](int i, int j) {
    return 0.5 * (scene.phases[static_cast<std::size_t>(i)].rho0 + scene.phases[static_cast<std::size_t>(j)].rho0);
  };
  if (!phases.multiphase()) return capillary_time_step_limit(h, rho_avg(0, 1), scene.physics.surface_tension.sigma);
  Real dt = std::numeric_limits<Real>::infinity();
  for (const SurfaceTensionPair& pair : phases.pairs)
    if (pair.sigma > 0) dt = std::min(dt, capillary_time_step_limit(h, rho_avg(pair.i, pair.j), pair.sigma));
  return dt;
}

}  // namespace sphst
