#pragma once
// Quintic B-spline kernel, Morris (1996); docs/formulation.md §1. Support 3h, C4.
#include <algorithm>
#include <numbers>

#include "core/types.hpp"
#include "kernels/branch_free.hpp"
#include "kernels/kernel_type.hpp"

namespace sphst {

struct QuinticSpline {
  static constexpr Real support = 3;
  static constexpr KernelType type = KernelType::quintic;

  // f(q) = (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5, each term only while its base is > 0; Morris 1996.
  static Real f(Real q) {
    const Real a = positive_part(3 - q), b = positive_part(2 - q),
               c = positive_part(1 - q);
    const Real a2 = a * a, b2 = b * b, c2 = c * c;
    return a2 * a2 * a - 6 * b2 * b2 * b + 15 * c2 * c2 * c;
  }

  // (df/dq)/q: -120 + 120 q^2 - 50 q^3 for q < 1, -5 [(3-q)^4 - 6 (2-q)^4] / q beyond (the
  // second term only while 2 - q > 0); derived from f above. A select, not a branch: both
  // sides are finite everywhere (the divisor is at least 1).
  static Real df_over_q(Real q) {
    const Real a = positive_part(3 - q), b = positive_part(2 - q);
    const Real a2 = a * a, b2 = b * b;
    const Real outer = -5 * (a2 * a2 - 6 * b2 * b2) / std::max(Real(1), q);
    return q < 1 ? Real(-120) + q * q * (120 - 50 * q) : outer;
  }

  static Real dfdq(Real q) { return q * df_over_q(q); }

  // d2f/dq2 = 20 (3-q)^3 - 120 (2-q)^3 + 300 (1-q)^3, each term only while its base is > 0
  // (derived from f above).
  static Real d2fdq2(Real q) {
    const Real a = positive_part(3 - q), b = positive_part(2 - q), c = positive_part(1 - q);
    return 20 * a * a * a - 120 * b * b * b + 300 * c * c * c;
  }

  // sigma_d: 1/120, 7/(478 pi), 1/(120 pi) (not the older, 0.28 % wrong 3/(359 pi));
  // Morris 1996; docs/formulation.md §1.
  template <int Dim>
  static constexpr Real sigma() {
    static_assert(Dim >= 1 && Dim <= 3);
    if constexpr (Dim == 1) return Real(1) / 120;
    else if constexpr (Dim == 2) return 7 / (478 * std::numbers::pi);
    else return 1 / (120 * std::numbers::pi);
  }
};

}  // namespace sphst
