#pragma once
// The one particle loop every stage uses: fn(a) for each owned particle, in parallel. fn
// writes only particle a's outputs (a gather), so results do not depend on the thread count
// and need no atomics; halo particles (domain decomposition) are read, never written.
#include "core/types.hpp"

namespace sphst {

template <class Fn>
void for_each_owned_particle(Index owned, Fn&& fn) {
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < owned; ++a) fn(a);
}

}  // namespace sphst
