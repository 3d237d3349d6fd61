#pragma once
// Wendland C2 kernel (Wendland 1995), in the support-2h scaling of docs/formulation.md §1.
// Positive definite in 2D and 3D only; there is no 1D version here.
#include <algorithm>
#include <numbers>

#include "core/types.hpp"
#include "kernels/branch_free.hpp"
#include "kernels/kernel_type.hpp"

namespace sphst {

struct WendlandC2 {
  static constexpr Real support = 2;
  static constexpr KernelType type = KernelType::wendland_c2;

  // f(q) = (1 - q/2)^4 (2q + 1), zero for q >= 2; Wendland 1995; docs/formulation.md §1.
  static Real f(Real q) {
    const Real a = positive_part(1 - Real(0.5) * q);
    const Real a2 = a * a;
    return a2 * a2 * (2 * q + 1);
  }

  // (df/dq)/q = -5 (1 - q/2)^3 (derived from f above).
  static Real df_over_q(Real q) {
    const Real a = positive_part(1 - Real(0.5) * q);
    return -5 * a * a * a;
  }

  static Real dfdq(Real q) { return q * df_over_q(q); }

  // d2f/dq2 = 5 (1 - q/2)^2 (2q - 1) (derived from f above).
  static Real d2fdq2(Real q) {
    const Real a = positive_part(1 - Real(0.5) * q);
    return 5 * a * a * (2 * q - 1);
  }

  // sigma_d: 7/(4 pi) in 2D, 21/(16 pi) in 3D; docs/formulation.md §1.
  template <int Dim>
  static constexpr Real sigma() {
    static_assert(Dim == 2 || Dim == 3, "wendland kernels are defined in 2D and 3D only");
    if constexpr (Dim == 2) return 7 / (4 * std::numbers::pi);
    else return 21 / (16 * std::numbers::pi);
  }
};

}  // namespace sphst
