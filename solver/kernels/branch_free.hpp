#pragma once
// A branch-free piece of the piecewise kernels. GCC turns std::max(0, x) followed by a power of
// it into a jump around the multiplications: on disordered particles that jump is mispredicted
// about once per pair and doubles the cost of a sweep (the density sweep of the 5000-particle
// target scene: 0.29 ms on its initial lattice, 0.60 ms once the particles have moved, 0.35 ms
// with this form). The inner/outer ?: of df_over_q stays a ?: : computing both sides costs the
// outer side's division on every pair, which measured slower than the mispredicted jump.
#include <cmath>

#include "core/types.hpp"

namespace sphst {

// max(x, 0): x + |x| is exactly 2x or 0, so half of it is exact.
inline Real positive_part(Real x) { return Real(0.5) * (x + std::abs(x)); }

}  // namespace sphst
