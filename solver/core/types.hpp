#pragma once
// Basic types shared by the whole solver. Dimension is a compile-time parameter (2 or 3).
#include <Eigen/Core>
#include <cstdint>

namespace sphst {

// The floating-point type of every particle field and formula: double, or float in the
// single-precision build (SPHST_REAL_FLOAT; targets *_f32), chosen at build time.
#ifdef SPHST_REAL_FLOAT
using Real = float;
#else
using Real = double;
#endif
// "double" or "float": the build's Real, as summary.json and provenance.json record it.
constexpr const char* real_name() { return sizeof(Real) == sizeof(float) ? "float" : "double"; }

template <int Dim>
using Vec = Eigen::Matrix<Real, Dim, 1>;

template <int Dim>
using Mat = Eigen::Matrix<Real, Dim, Dim>;

using Index = std::int64_t;

}  // namespace sphst
