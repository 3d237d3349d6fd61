#pragma once
// The one neighbour sweep of the interface stages: a gather over the owned particles (the
// solver's particle loop, physics/sweep.hpp). Each particle a accumulates a Sum over its
// neighbours b and then stores its own result, so the loop runs in parallel without atomics
// and gives the same result for any thread count.
#include <cmath>
#include <span>

#include "core/types.hpp"
#include "physics/sweep.hpp"

namespace sphst {

// fn(b, r_ab, |r_ab|) for every neighbour b of a: a NeighbourList's pairs with their stored
// distance, or the neighbours of a CellGrid (after its build() order was applied to the
// particles) or of anything else with for_each_neighbour(a, positions, fn(b, r_ab, r2)).
template <int Dim, class Neighbours, class Fn>
void for_each_pair_of(const Neighbours& neighbours, std::span<const Vec<Dim>> positions, Index a, Fn&& fn) {
  if constexpr (requires { neighbours.for_each_pair(a, fn); })
    neighbours.for_each_pair(a, fn);
  else
    neighbours.for_each_neighbour(a, positions,
                                  [&](Index b, const Vec<Dim>& r_ab, Real r2) { fn(b, r_ab, std::sqrt(r2)); });
}

// For every owned particle a (in parallel): Sum sum = zero; unless active(a) is false,
// pair(sum, a, b, r_ab, |r_ab|) for every neighbour b (for_each_pair_of; a itself included);
// then store(a, sum).
template <int Dim, class Neighbours, class Sum, class Pair, class Store, class Active>
void gather(const Neighbours& neighbours, std::span<const Vec<Dim>> positions, Index owned, const Sum& zero,
            Pair&& pair, Store&& store, Active&& active) {
  for_each_owned_particle(owned, [&](Index a) {
    Sum sum = zero;
    if (active(a))
      for_each_pair_of<Dim>(neighbours, positions, a,
                            [&](Index b, const Vec<Dim>& r_ab, Real r) { pair(sum, a, b, r_ab, r); });
    store(a, sum);
  });
}

// The same over every owned particle.
template <int Dim, class Neighbours, class Sum, class Pair, class Store>
void gather(const Neighbours& neighbours, std::span<const Vec<Dim>> positions, Index owned, const Sum& zero,
            Pair&& pair, Store&& store) {
  gather<Dim>(neighbours, positions, owned, zero, pair, store, [](Index) { return true; });
}

}  // namespace sphst
