#pragma once
// Momentum-conserving capillary stress (Lafaurie et al. 1994; Morris 2000, R 4.19-4.22):
// a = sigma sum_b m_b (S_a + S_b)/(rho_a rho_b) . grad_a W_ab with S = |n| (I - n^ n^) at
// reliable particles and 0 elsewhere; stabilised, S* = S - I max(|n|) at every particle, which
// adds the uniform positive pressure sigma max|n|. The pair sum uses the curvature stage's
// kernel (the tensor's divergence is where the curvature enters). Pairwise antisymmetric:
// total momentum is conserved to round-off; the pair force is not central, so angular momentum
// is conserved only to discretisation error.
#include <algorithm>

#include "interface/gather.hpp"
#include "physics/evaluation_context.hpp"
#include "kernels/kernel.hpp"
#include "surface_tension/stress_divergence.hpp"
#include "surface_tension/surface_tension.hpp"
#include "surface_tension/surface_tension_pairs.hpp"

namespace sphst {

template <int Dim, class Neighbours = NeighbourList<Dim>>
void add_stress_acceleration(const SurfaceTensionInputs<Dim, Neighbours>& in, std::span<Vec<Dim>> acceleration) {
  const Particles<Dim>& p = in.particles;
  const InterfaceFields<Dim>& g = in.geometry;
  Real offset = 0;  // max delta_s over the particles (a fixed-order reduction)
  if (in.scene.physics.surface_tension.stabilised)
    for (Index a = 0; a < p.owned; ++a) offset = std::max(offset, g.normal_magnitude[static_cast<std::size_t>(a)]);
  auto stress_times = [&](std::size_t s, const Vec<Dim>& grad_W) {  // S_s grad_W
    return capillary_stress_times<Dim>(g.normal_magnitude[s], g.unit_normal[s], g.reliable[s] != 0, offset, grad_W);
  };
  add_stress_divergence(in, acceleration, [&](std::size_t sa, std::size_t sb, const Vec<Dim>& grad_W) {
    return stress_term<Dim>(in.sigma, p.mass[sb], stress_times(sa, grad_W), stress_times(sb, grad_W), p.density[sa],
                            p.density[sb]);
  });
}

}  // namespace sphst
