#pragma once
// The one neighbour sweep of the interface stages and the surface-tension models: a gather over
// the owned particles (the solver's particle loop, physics/sweep.hpp) with one kernel. Each particle a accumulates a Sum over its
// neighbours b and then stores its own result, so the loop runs in parallel without atomics
// and gives the same result for any thread count.
#include <cmath>
#include <span>
#include <type_traits>

#include "core/types.hpp"
#include "neighbours/neighbour_list.hpp"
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

// One pair (a, b) of a sweep with kernel K: r_ab, r = |r_ab| and the kernel's W and grad W
// there, read from the neighbour list's table when it holds K's (NeighbourList::tabulate),
// evaluated otherwise: bitwise the same either way.
template <class K>
struct KernelPair {
  using Values = typename NeighbourList<K::dim>::KernelValues;
  const K& kernel;
  const Vec<K::dim>& r_ab;
  Real r;
  const Values* values;  // null: evaluate

  Real W() const { return values ? values->W : kernel.W(r); }
  Real F() const { return values ? values->F : kernel.F(r); }
  Vec<K::dim> grad() const { return F() * r_ab; }
  // The kernel Hessian at r_ab applied to v (Kernel::hessian_times; d2W/dr2 is not tabulated).
  Vec<K::dim> hessian_times(const Vec<K::dim>& v) const { return kernel.hessian_times(r_ab, r, F(), v); }
};

// fn(b, KernelPair<K>) for every neighbour b of a (for_each_pair_of's pairs, in its order).
template <class Neighbours, class K, class Fn>
void for_each_kernel_pair(const Neighbours& neighbours, std::span<const Vec<K::dim>> positions, const K& kernel, Index a,
                          Fn&& fn) {
  constexpr int Dim = K::dim;
  using Values = typename KernelPair<K>::Values;
  if constexpr (std::is_same_v<Neighbours, NeighbourList<Dim>>) {
    if (neighbours.tabulated(kernel)) {
      neighbours.for_each_pair(a, [&](Index b, const Vec<Dim>& r_ab, Real r, const Values& values) {
        fn(b, KernelPair<K>{kernel, r_ab, r, &values});
      });
      return;
    }
  }
  for_each_pair_of<Dim>(neighbours, positions, a,
                        [&](Index b, const Vec<Dim>& r_ab, Real r) { fn(b, KernelPair<K>{kernel, r_ab, r, nullptr}); });
}

// For every owned particle a (in parallel): Sum sum = zero; unless active(a) is false,
// pair(sum, a, b, KernelPair<K>) for every neighbour b (for_each_kernel_pair; a itself
// included); then store(a, sum).
template <class Neighbours, class K, class Sum, class Pair, class Store, class Active>
void gather(const Neighbours& neighbours, const K& kernel, std::span<const Vec<K::dim>> positions, Index owned,
            const Sum& zero, Pair&& pair, Store&& store, Active&& active) {
  for_each_owned_particle(owned, [&](Index a) {
    Sum sum = zero;
    if (active(a))
      for_each_kernel_pair(neighbours, positions, kernel, a, [&](Index b, const KernelPair<K>& k) { pair(sum, a, b, k); });
    store(a, sum);
  });
}

// The same over every owned particle.
template <class Neighbours, class K, class Sum, class Pair, class Store>
void gather(const Neighbours& neighbours, const K& kernel, std::span<const Vec<K::dim>> positions, Index owned,
            const Sum& zero, Pair&& pair, Store&& store) {
  gather(neighbours, kernel, positions, owned, zero, pair, store, [](Index) { return true; });
}

}  // namespace sphst
