#pragma once
// Below this many particles a data-movement loop (binning, reordering) runs on one thread: the
// start of a parallel region costs more than a few microseconds of copying saves.
#include <cstddef>

namespace sphst {

inline constexpr std::size_t parallel_copy_from = 16384;

}  // namespace sphst
