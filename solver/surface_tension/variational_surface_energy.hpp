#pragma once
// Variational surface tension (docs/formulation.md §4): the force is the exact gradient of the
// discrete surface energy E_s = sigma sum_a V_a delta_a, with the colour-difference normal of the raw
// colour n_a = sum_b V_b (c_b - c_a) grad_a W_ab (Morris 2000 R 4.10 without the smoothing), the
// volumes held at V = m / rho0 and delta = sqrt(|n|^2 + eps^2) - eps (eps = 1e-6 / h). The force is the pair
// sum F_k = -sigma V_k sum_b V_b (c_b - c_k) H_kb (n^_k + n^_b), H the kernel Hessian: antisymmetric
// (momentum to round-off), not central (angular momentum only in total, E_s being rotation
// invariant); with an energy-conserving flow (summation density, rho2 pressure, no viscosity) the total
// energy kinetic + compressional + E_s is conserved to the integrator's order. The model brings its
// own geometry (in place of §3's): it uses neither the smoothed colour nor the curvature.
#include <span>

#include "interface/gather.hpp"
#include "interface/geometry_pairs.hpp"
#include "interface/interface_fields.hpp"
#include "kernels/kernel.hpp"
#include "particles/particles.hpp"
#include "physics/evaluation_context.hpp"
#include "physics/sweep.hpp"
#include "scene/scene_config.hpp"
#include "surface_tension/surface_tension.hpp"
#include "surface_tension/surface_tension_pairs.hpp"

namespace sphst {

// The regularisation of the surface delta, in units of 1/h of the normal stage.
inline constexpr Real variational_delta_eps_h = 1e-6;

// The model's geometry (g sized to the particles), for the owned particles (the normal stage's kernel): volume = m / rho0 of the
// particle's phase, color_smoothed = the raw colour (the particles', or `color` with three or more
// phases: no smoothing), normal = n, normal_magnitude = delta, unit_normal = dDelta/dn
// (regularised_unit_normal), reliable = |n| h > reliable_eps as in §3 (for the diagnostics only), kappa = 0.
template <int Dim, class Neighbours = NeighbourList<Dim>>
void compute_variational_geometry(const SceneConfig& scene, const EvaluationContext& context, const Particles<Dim>& p,
                                  const Neighbours& neighbours, std::span<const Real> color, InterfaceFields<Dim>& g) {
  const std::span<const Real> c = color.empty() ? std::span<const Real>(p.color) : color;
  const Real eps = variational_delta_eps_h / context.normal.h;
  for_each_owned_particle(p.owned, [&](Index a) {  // wall particles keep V = 0, as in §3: the energy is the fluid's
    const auto s = static_cast<std::size_t>(a);
    g.volume[s] = p.mass[s] / scene.phases[static_cast<std::size_t>(p.phase[s])].rho0;
    g.color_smoothed[s] = c[s];
  });
  with_stage_kernel<Dim>(context, context.normal, [&](const auto& kernel) {
    gather(
        neighbours, kernel, std::span<const Vec<Dim>>(p.position), p.owned, Vec<Dim>::Zero().eval(),
        [&](Vec<Dim>& n, Index a, Index b, const auto& k) {
          const auto sa = static_cast<std::size_t>(a), sb = static_cast<std::size_t>(b);
          if (c[sb] != c[sa]) n += difference_gradient_term<Dim>(g.volume[sb], c[sa], c[sb], k.grad());
        },
        [&](Index a, const Vec<Dim>& n) {
          const auto s = static_cast<std::size_t>(a);
          g.normal[s] = n;
          g.normal_magnitude[s] = regularised_surface_delta<Dim>(n, eps);
          g.unit_normal[s] = regularised_unit_normal<Dim>(n, eps);
          g.reliable[s] = n.norm() * context.normal.h > context.reliable_eps;
          g.kappa[s] = 0;
        });
  });
}

// a_k = F_k / m_k with F_k the pair sum above, over the model's geometry; only unlike pairs contribute.
template <int Dim, class Neighbours = NeighbourList<Dim>>
void add_variational_acceleration(const SurfaceTensionInputs<Dim, Neighbours>& in, std::span<Vec<Dim>> acceleration) {
  const Particles<Dim>& p = in.particles;
  const InterfaceFields<Dim>& g = in.geometry;
  with_stage_kernel<Dim>(in.context, in.context.normal, [&](const auto& kernel) {
    gather(
        in.neighbours, kernel, std::span<const Vec<Dim>>(p.position), p.owned, Vec<Dim>::Zero().eval(),
        [&](Vec<Dim>& force, Index a, Index b, const auto& k) {
          const auto sa = static_cast<std::size_t>(a), sb = static_cast<std::size_t>(b);
          const Real c_a = g.color_smoothed[sa], c_b = g.color_smoothed[sb];
          if (c_a == c_b) return;
          force += surface_energy_pair_force<Dim>(in.sigma, g.volume[sa], g.volume[sb], c_a, c_b,
                                                  k.hessian_times(g.unit_normal[sa] + g.unit_normal[sb]));
        },
        [&](Index a, const Vec<Dim>& force) {
          const auto s = static_cast<std::size_t>(a);
          acceleration[s] += force / p.mass[s];
        });
  });
}

}  // namespace sphst
