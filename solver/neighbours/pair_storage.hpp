#pragma once
// How a NeighbourList stores its pairs within the support (neighbours/neighbour_list.hpp).

namespace sphst {

enum class PairStorage {
  full,     // b, its periodic image and r (16 bytes a pair), plus the flow kernel's table (16 more)
  compact,  // b and its image (4 bytes a pair); each sweep recomputes r and its kernel
};

}  // namespace sphst
