#pragma once
// The surface-stress form of Hu & Adams (2006, JCP 213:844), with its own colour gradient
// (docs/formulation.md §4.5): grad c_a = (1/V_a) sum_b (V_a^2 + V_b^2) c~_ab grad_a W_ab over the raw
// colour, c~_ab its density-weighted inter-particle value (Eq. 17, Adami et al. 2010 Eq. 14), the stress
// Pi = sigma |grad c| (I/d - n^ n^) (Eq. 13) where the gradient is reliable (|grad c| h > reliable_eps, as in §3)
// and the acceleration a_a = (1/m_a) sum_b (V_a^2 Pi_a + V_b^2 Pi_b) grad_a W_ab (Eq. 12). Pairwise antisymmetric:
// momentum to round-off; the pair force is not central (angular momentum to discretisation error). No
// curvature: the `kappa` output is 0. The gradient uses the normal stage's kernel, the stress sum the
// curvature stage's (as `stress`: the divergence is where the curvature enters).
#include <span>

#include "interface/gather.hpp"
#include "interface/geometry_stages.hpp"
#include "interface/interface_fields.hpp"
#include "kernels/kernel.hpp"
#include "particles/particles.hpp"
#include "physics/evaluation_context.hpp"
#include "physics/sweep.hpp"
#include "scene/scene_config.hpp"
#include "surface_tension/stress_divergence.hpp"
#include "surface_tension/surface_tension.hpp"
#include "surface_tension/surface_tension_pairs.hpp"

namespace sphst {

// The model's geometry for the owned particles: volume = m / rho, color_smoothed = the raw colour (the particles',
// or `color` with three or more phases), normal = grad c, normal_magnitude = |grad c| (the surface delta of the
// diagnostics' energy), reliable and unit_normal as in §3, kappa = 0.
template <int Dim, class Neighbours = NeighbourList<Dim>>
void compute_hu_adams_geometry(const SceneConfig&, const EvaluationContext& context, const Particles<Dim>& p,
                               const Neighbours& neighbours, std::span<const Real> color, InterfaceFields<Dim>& g) {
  const std::span<const Real> c = color.empty() ? std::span<const Real>(p.color) : color;
  compute_volumes(p, g);
  for_each_owned_particle(p.owned, [&](Index a) {
    g.color_smoothed[static_cast<std::size_t>(a)] = c[static_cast<std::size_t>(a)];
    g.kappa[static_cast<std::size_t>(a)] = 0;
  });
  with_stage_kernel<Dim>(context, context.normal, [&](const auto& kernel) {
    gather(
        neighbours, kernel, std::span<const Vec<Dim>>(p.position), p.owned, Vec<Dim>::Zero().eval(),
        [&](Vec<Dim>& n, Index a, Index b, const auto& k) {
          if (a == b) return;
          const auto sa = static_cast<std::size_t>(a), sb = static_cast<std::size_t>(b);
          n += hu_adams_color_gradient_term<Dim>(g.volume[sa], p.mass[sb] / p.density[sb], c[sa], c[sb], p.density[sa],
                                                 p.density[sb], k.grad());
        },
        [&](Index a, const Vec<Dim>& n) { g.normal[static_cast<std::size_t>(a)] = n; });
  });
  finish_normals(p.owned, context.reliable_eps, context.normal.h, g);
}

template <int Dim, class Neighbours = NeighbourList<Dim>>
void add_hu_adams_stress_acceleration(const SurfaceTensionInputs<Dim, Neighbours>& in, std::span<Vec<Dim>> acceleration) {
  const Particles<Dim>& p = in.particles;
  const InterfaceFields<Dim>& g = in.geometry;
  auto stress_times = [&](std::size_t s, const Vec<Dim>& grad_W) {  // Pi_s grad_W / sigma
    return hu_adams_stress_times<Dim>(g.normal_magnitude[s], g.unit_normal[s], g.reliable[s] != 0, grad_W);
  };
  add_stress_divergence(in, acceleration, [&](std::size_t sa, std::size_t sb, const Vec<Dim>& grad_W) {
    return hu_adams_stress_term<Dim>(in.sigma, p.mass[sa], g.volume[sa], g.volume[sb], stress_times(sa, grad_W),
                                     stress_times(sb, grad_W));
  });
}

}  // namespace sphst
