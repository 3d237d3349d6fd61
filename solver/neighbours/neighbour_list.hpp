#pragma once
// The neighbour pairs of one evaluation, found once and swept by every stage. build() walks the
// cell grid's 3^Dim stencil for each owned particle and keeps the pairs inside the support
// (b, r_ab, r = |r_ab|), in the grid's own order: a sum over this list is bitwise the sum over
// the grid, for any thread count. The walk is branch-free (every candidate is written, the end
// of the list advances only for a pair inside the support: about two thirds of the candidates
// are outside, a branch the predictor cannot learn), and r is taken once per pair here instead
// of once per pair in every sweep. Each thread fills its own buffer for its static block of
// particles; the buffers keep their size from step to step, so a warm build allocates nothing.
#include <omp.h>

#include <cmath>
#include <span>
#include <vector>

#include "core/types.hpp"
#include "neighbours/cell_grid.hpp"

namespace sphst {

template <int Dim>
class NeighbourList {
 public:
  struct Pair {
    Vec<Dim> r_ab;  // minimum image of x_a - x_b
    Real r;         // |r_ab|
    Index b;
  };

  // The pairs of particles 0 .. owned-1 with every particle the grid holds; the grid must have
  // been built on these positions (and the particles reordered by it).
  void build(const CellGrid<Dim>& grid, std::span<const Vec<Dim>> positions, Index owned) {
    support_ = grid.support();
    pairs_of_.resize(static_cast<std::size_t>(owned));
#pragma omp parallel
    {
      const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
      if (blocks_.size() != static_cast<std::size_t>(threads)) blocks_.resize(static_cast<std::size_t>(threads));
      Block& block = blocks_[static_cast<std::size_t>(t)];
      const Index begin = owned * t / threads, end = owned * (t + 1) / threads;
      block.start.resize(static_cast<std::size_t>(end - begin) + 1);
      std::size_t count = 0;
      for (Index a = begin; a < end; ++a) {
        block.start[static_cast<std::size_t>(a - begin)] = count;
        count = append_pairs(grid, positions, a, block.pairs, count);
      }
      block.start.back() = block.count = count;
      for (Index a = begin; a < end; ++a) {  // pointers only once the buffer stops growing
        const std::size_t i = static_cast<std::size_t>(a - begin);
        pairs_of_[static_cast<std::size_t>(a)] =
            std::span<const Pair>(block.pairs.data() + block.start[i], block.start[i + 1] - block.start[i]);
      }
    }
  }

  // Calls fn(b, r_ab, r) for every neighbour b of owned particle a (a itself included, r = 0),
  // in CellGrid::for_each_neighbour's order.
  template <class Fn>
  void for_each_pair(Index a, Fn&& fn) const {
    for (const Pair& q : pairs_of_[static_cast<std::size_t>(a)]) fn(q.b, q.r_ab, q.r);
  }

  std::span<const Pair> pairs_of(Index a) const { return pairs_of_[static_cast<std::size_t>(a)]; }
  Real support() const { return support_; }
  Index size() const {
    Index n = 0;
    for (const Block& block : blocks_) n += static_cast<Index>(block.count);
    return n;
  }

 private:
  struct alignas(64) Block {  // one per thread, on its own cache lines
    std::vector<Pair> pairs;  // pairs[0 .. count-1] are the block's; the rest is room
    std::size_t count = 0;
    std::vector<std::size_t> start;
  };

  // Writes a's pairs from pairs[count] on (growing the buffer when a cell's candidates might not
  // fit) and returns the new end.
  static std::size_t append_pairs(const CellGrid<Dim>& grid, std::span<const Vec<Dim>> positions, Index a,
                                  std::vector<Pair>& pairs, std::size_t count) {
    const Vec<Dim> xa = positions[static_cast<std::size_t>(a)];
    const Real s2 = grid.support() * grid.support();
    const std::size_t first = count;
    grid.for_each_stencil_cell(a, [&](Index begin, Index end, const Vec<Dim>& s) {
      if (pairs.size() < count + static_cast<std::size_t>(end - begin))
        pairs.resize(2 * (count + static_cast<std::size_t>(end - begin)));
      Pair* out = pairs.data() + count;
      for (Index b = begin; b < end; ++b) {
        const Vec<Dim> r_ab = (xa - positions[static_cast<std::size_t>(b)]) + s;
        const Real r2 = r_ab.squaredNorm();
        *out = Pair{r_ab, r2, b};  // r2 for now; its square root below, for the kept pairs only
        out += r2 < s2;
      }
      count = static_cast<std::size_t>(out - pairs.data());
    });
    for (std::size_t i = first; i < count; ++i) pairs[i].r = std::sqrt(pairs[i].r);
    return count;
  }

  Real support_ = 0;
  std::vector<Block> blocks_;
  std::vector<std::span<const Pair>> pairs_of_;
};

}  // namespace sphst
