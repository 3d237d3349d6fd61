#pragma once
// Wendland C4 kernel (Wendland 1995), in the support-2h scaling of docs/formulation.md §1.
// Positive definite in 2D and 3D only; there is no 1D version here.
#include <algorithm>
#include <numbers>

#include "core/types.hpp"
#include "kernels/branch_free.hpp"
#include "kernels/kernel_type.hpp"

namespace sphst {

struct WendlandC4 {
  static constexpr Real support = 2;
  static constexpr KernelType type = KernelType::wendland_c4;

  // f(q) = (1 - q/2)^6 (35/12 q^2 + 3q + 1), zero for q >= 2; Wendland 1995; docs/formulation.md §1.
  static Real f(Real q) {
    const Real a = positive_part(1 - Real(0.5) * q);
    const Real a3 = a * a * a;
    return a3 * a3 * ((Real(35) / 12 * q + 3) * q + 1);
  }

  // (df/dq)/q = -14/3 (1 - q/2)^5 (1 + 5/2 q) (derived from f above).
  static Real df_over_q(Real q) {
    const Real a = positive_part(1 - Real(0.5) * q);
    const Real a2 = a * a;
    return Real(-14) / 3 * a2 * a2 * a * (1 + Real(2.5) * q);
  }

  static Real dfdq(Real q) { return q * df_over_q(q); }

  // d2f/dq2 = -14/3 (1 - q/2)^4 (1 + 2q - 35/4 q^2) (derived from f above).
  static Real d2fdq2(Real q) {
    const Real a = positive_part(1 - Real(0.5) * q);
    const Real a2 = a * a;
    return Real(-14) / 3 * a2 * a2 * (1 + (2 - Real(35) / 4 * q) * q);
  }

  // sigma_d: 9/(4 pi) in 2D, 495/(256 pi) in 3D; docs/formulation.md §1.
  template <int Dim>
  static constexpr Real sigma() {
    static_assert(Dim == 2 || Dim == 3, "wendland kernels are defined in 2D and 3D only");
    if constexpr (Dim == 2) return 9 / (4 * std::numbers::pi);
    else return 495 / (256 * std::numbers::pi);
  }
};

}  // namespace sphst
