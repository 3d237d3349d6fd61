#pragma once
// Cubic B-spline kernel, Monaghan (1992); docs/formulation.md §1. Support 2h, C2.
#include <algorithm>
#include <numbers>

#include "core/types.hpp"
#include "kernels/branch_free.hpp"
#include "kernels/kernel_type.hpp"

namespace sphst {

struct CubicSpline {
  static constexpr Real support = 2;
  static constexpr KernelType type = KernelType::cubic;

  // f(q) = 1/4 (2-q)^3 - (1-q)^3, each term only while its base is > 0; Monaghan 1992.
  static Real f(Real q) {
    const Real a = positive_part(2 - q), b = positive_part(1 - q);
    return Real(0.25) * a * a * a - b * b * b;
  }

  // (df/dq)/q: -3 + 9/4 q for q < 1, -3/4 (2-q)^2 / q for 1 <= q < 2 (derived from f above).
  // A select, not a branch: both sides are finite everywhere (the divisor is at least 1).
  static Real df_over_q(Real q) {
    const Real a = positive_part(2 - q);
    const Real outer = Real(-0.75) * a * a / std::max(Real(1), q);
    return q < 1 ? Real(-3) + Real(2.25) * q : outer;
  }

  static Real dfdq(Real q) { return q * df_over_q(q); }

  // d2f/dq2 = 3/2 (2-q) - 6 (1-q), each term only while its base is > 0 (derived from f above).
  static Real d2fdq2(Real q) { return Real(1.5) * positive_part(2 - q) - 6 * positive_part(1 - q); }

  // sigma_d: 2/3, 10/(7 pi), 1/pi; Monaghan 1992; docs/formulation.md §1.
  template <int Dim>
  static constexpr Real sigma() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return Real(2) / 3;
    else if constexpr (Dim == 2) return 10 / (7 * std::numbers::pi);
    else return 1 / std::numbers::pi;
  }
};

}  // namespace sphst
