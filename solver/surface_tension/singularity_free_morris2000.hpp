#pragma once
// Singularity-free surface tension of Morris (2000) (R 4.23-4.25): sigma kappa grad c =
// grad(sigma kappa c) - sigma c grad kappa; the first term is folded into the pressure that the
// pressure force sees, p* = p - sigma kappa c~, the second applied as -(sigma/rho) c~ grad kappa.
// Defaults (docs/formulation.md §4): the smoothed colour c~ in both; kappa = 0 where the normal is
// not reliable (only reliable curvature is used); grad kappa by the difference form over every
// neighbour (with that kappa = 0), with the curvature stage's kernel, so that the jump of
// kappa at the edge of the reliable band is seen from both sides, as the p* pressure force sees
// it (summing over reliable neighbours only halves the force; the half-circle test shows it).
// The reported pressure stays the EOS pressure p. The replacement is applied to the pressure it
// is given (p, or p* after another phase's term with three or more phases), so the terms add up.
#include "interface/gather.hpp"
#include "interface/geometry_pairs.hpp"
#include "physics/evaluation_context.hpp"
#include "kernels/kernel.hpp"
#include "physics/sweep.hpp"
#include "surface_tension/surface_tension.hpp"
#include "surface_tension/surface_tension_pairs.hpp"

namespace sphst {

template <int Dim, class Neighbours = NeighbourList<Dim>>
void singularity_free_force_pressure(const SurfaceTensionInputs<Dim, Neighbours>& in, std::span<Real> pressure) {
  const Particles<Dim>& p = in.particles;
  const InterfaceFields<Dim>& g = in.geometry;
  for_each_owned_particle(p.owned, [&](Index a) {
    const auto s = static_cast<std::size_t>(a);
    pressure[s] = singularity_free_pressure(pressure[s], in.sigma, g.kappa[s], g.color_smoothed[s]);
  });
}

template <int Dim, class Neighbours = NeighbourList<Dim>>
void add_singularity_free_acceleration(const SurfaceTensionInputs<Dim, Neighbours>& in, std::span<Vec<Dim>> acceleration) {
  const Particles<Dim>& p = in.particles;
  const InterfaceFields<Dim>& g = in.geometry;
  with_stage_kernel<Dim>(in.context, in.context.curvature, [&](const auto& kernel) {
    gather(
        in.neighbours, kernel, std::span<const Vec<Dim>>(p.position), p.owned, Vec<Dim>::Zero().eval(),
        [&](Vec<Dim>& grad_kappa, Index a, Index b, const auto& k) {
          const auto sa = static_cast<std::size_t>(a), sb = static_cast<std::size_t>(b);
          grad_kappa += difference_gradient_term<Dim>(g.volume[sb], g.kappa[sa], g.kappa[sb], k.grad());
        },
        [&](Index a, const Vec<Dim>& grad_kappa) {
          const auto s = static_cast<std::size_t>(a);
          acceleration[s] += singularity_free_acceleration<Dim>(in.sigma, p.density[s], g.color_smoothed[s], grad_kappa);
        });
  });
}

}  // namespace sphst
