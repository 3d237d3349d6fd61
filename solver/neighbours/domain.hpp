#pragma once
// The simulation box: per axis either periodic (wrap by minimum image) or open (unbounded).
#include <array>
#include <cmath>

#include "core/types.hpp"

namespace sphst {

template <int Dim>
struct Domain {
  Vec<Dim> min = Vec<Dim>::Zero();
  Vec<Dim> max = Vec<Dim>::Zero();
  std::array<bool, Dim> periodic{};

  Real length(int axis) const { return max[axis] - min[axis]; }

  // Minimum-image pair vector: the shortest periodic copy of d on every periodic axis.
  // Exact for pairs closer than half a box length, which the cell grid guarantees by
  // requiring every periodic length to be at least twice the support radius.
  Vec<Dim> minimum_image(Vec<Dim> d) const {
    for (int k = 0; k < Dim; ++k)
      if (periodic[k]) d[k] -= length(k) * std::nearbyint(d[k] / length(k));
    return d;
  }

  // Maps a position into [min, max) on every periodic axis; open axes are left alone.
  Vec<Dim> wrap(Vec<Dim> x) const {
    for (int k = 0; k < Dim; ++k) {
      if (!periodic[k]) continue;
      const Real L = length(k);
      x[k] -= L * std::floor((x[k] - min[k]) / L);
      if (x[k] >= max[k]) x[k] = min[k];  // rounding can land exactly on max
    }
    return x;
  }
};

}  // namespace sphst
