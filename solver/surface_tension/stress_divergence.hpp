#pragma once
// The pair sweep the stress forms share (stress_lafaurie1994.hpp, stress_hu_adams2006.hpp): the divergence of a
// per-particle stress as a_a += sum_{b != a} pair_term(a, b, grad_a W_ab), over the curvature stage's kernel (the
// divergence is where the curvature enters).
#include <span>

#include "interface/gather.hpp"
#include "kernels/kernel.hpp"
#include "physics/evaluation_context.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst {

template <int Dim, class Neighbours, class PairTerm>
void add_stress_divergence(const SurfaceTensionInputs<Dim, Neighbours>& in, std::span<Vec<Dim>> acceleration,
                           PairTerm&& pair_term) {
  const Particles<Dim>& p = in.particles;
  with_stage_kernel<Dim>(in.context, in.context.curvature, [&](const auto& kernel) {
    gather(
        in.neighbours, kernel, std::span<const Vec<Dim>>(p.position), p.owned, Vec<Dim>::Zero().eval(),
        [&](Vec<Dim>& sum, Index a, Index b, const auto& k) {
          if (a == b) return;
          sum += pair_term(static_cast<std::size_t>(a), static_cast<std::size_t>(b), k.grad());
        },
        [&](Index a, const Vec<Dim>& sum) { acceleration[static_cast<std::size_t>(a)] += sum; });
  });
}

}  // namespace sphst
