#pragma once
// Basic types shared by the whole solver. Dimension is a compile-time parameter (2 or 3).
#include <Eigen/Core>
#include <cstdint>

namespace sphst {

using Real = double;

template <int Dim>
using Vec = Eigen::Matrix<Real, Dim, 1>;

template <int Dim>
using Mat = Eigen::Matrix<Real, Dim, Dim>;

using Index = std::int64_t;

}  // namespace sphst
