#pragma once
// Gaussian kernel truncated at 3h, UNSHIFTED; docs/formulation.md §1.
//
// f(q) = exp(-q^2) for q < 3 and 0 beyond, the common form. It is not shifted to reach zero at
// the cutoff, so W jumps by sigma_d / h^d * e^-9 (e^-9 = 1.2e-4 of W(0)) at q = 3, and the
// normalisation integral falls short of 1 by the mass beyond 3h:
//   1D: 1 - erf(3) = 2.2e-5;  2D: e^-9 = 1.2e-4;  3D: 1 - erf(3) + (6/sqrt(pi)) e^-9 = 4.4e-4.
// (The jump also gives grad W a delta shell at r = 3h that SPH sums never see.)
#include <cmath>
#include <numbers>

#include "core/types.hpp"
#include "kernels/kernel_type.hpp"

namespace sphst {

struct GaussianTruncated {
  static constexpr Real support = 3;
  static constexpr KernelType type = KernelType::gaussian;

  // f(q) = exp(-q^2) for q < 3, else 0; docs/formulation.md §1. (A select, not a branch.)
  static Real f(Real q) { return q < support ? std::exp(-q * q) : Real(0); }

  // (df/dq)/q = -2 exp(-q^2) for q < 3, else 0.
  static Real df_over_q(Real q) { return q < support ? -2 * std::exp(-q * q) : Real(0); }

  static Real dfdq(Real q) { return q * df_over_q(q); }

  // d2f/dq2 = (4 q^2 - 2) exp(-q^2) for q < 3, else 0.
  static Real d2fdq2(Real q) { return q < support ? (4 * q * q - 2) * std::exp(-q * q) : Real(0); }

  // sigma_d = pi^(-d/2) (of the untruncated Gaussian); docs/formulation.md §1.
  template <int Dim>
  static constexpr Real sigma() {
    static_assert(Dim >= 1 && Dim <= 3);
    constexpr Real s = std::numbers::inv_sqrtpi;
    if constexpr (Dim == 1) return s;
    else if constexpr (Dim == 2) return s * s;
    else return s * s * s;
  }
};

}  // namespace sphst
