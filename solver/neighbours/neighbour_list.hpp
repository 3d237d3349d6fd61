#pragma once
// The neighbour pairs of one evaluation, found once and swept by every stage. build() walks the
// cell grid's 3^Dim stencil for each owned particle and keeps the pairs inside the support, in
// the grid's own order: a sum over this list is bitwise the sum over the grid, for any thread
// count. A pair holds b, |r_ab| and the periodic image of its stencil cell (16 bytes in double);
// r_ab = (x_a - x_b) + s is recomputed from the positions, which are small and in cache, as the
// grid computes it, rather than streamed from the list: the sweeps read half the bytes. The walk
// is branch-free (every candidate is written, the end of the list advances only for a pair
// inside the support: about two thirds of the candidates are outside, a branch the predictor
// cannot learn), and the square root is taken once per pair here instead of in every sweep.
// Each thread fills its own buffer for its static block of particles; the buffers keep their
// size from step to step, so a warm build allocates nothing.
#include <omp.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "core/types.hpp"
#include "neighbours/cell_grid.hpp"

namespace sphst {

template <int Dim>
class NeighbourList {
 public:
  // The pairs of particles 0 .. owned-1 with every particle the grid holds; the grid must have
  // been built on these positions (and the particles reordered by it). With `walls`, also their
  // pairs with the particles of that grid, built on positions[owned ..] (the wall particles,
  // which follow the owned ones): a's fluid neighbours come first, then its wall neighbours. The
  // list reads `positions` again in for_each_pair: valid until they move.
  void build(const CellGrid<Dim>& grid, std::span<const Vec<Dim>> positions, Index owned,
             const CellGrid<Dim>* walls = nullptr) {
    if (positions.size() > UINT32_MAX)
      throw std::length_error("NeighbourList: more than 2^32 - 1 particles in one list (split the domain)");
    support_ = grid.support();
    positions_ = positions;
    for (int image = 0; image < images; ++image)
      for (int k = 0, code = image; k < Dim; ++k, code /= 3) {
        const Real L = grid.domain().length(k);
        shift_[static_cast<std::size_t>(image)][k] = code % 3 == 0 ? Real(0) : code % 3 == 1 ? L : -L;
      }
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
        count = append_pairs(a, 0, block.pairs, count, [&](auto&& fn) { grid.for_each_stencil_cell(a, fn); });
        if (walls)
          count = append_pairs(a, owned, block.pairs, count,
                               [&](auto&& fn) { walls->for_each_stencil_cell_at(positions[static_cast<std::size_t>(a)], fn); });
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
  // in CellGrid::for_each_neighbour's order and with its r_ab, bitwise.
  template <class Fn>
  void for_each_pair(Index a, Fn&& fn) const {
    const Vec<Dim> xa = positions_[static_cast<std::size_t>(a)];
    for (const Pair& q : pairs_of_[static_cast<std::size_t>(a)]) {
      const Vec<Dim> r_ab = (xa - positions_[q.b]) + shift_[q.image];
      fn(static_cast<Index>(q.b), r_ab, q.r);
    }
  }

  Real support() const { return support_; }
  Index size() const {
    Index n = 0;
    for (const Block& block : blocks_) n += static_cast<Index>(block.count);
    return n;
  }

 private:
  static constexpr int images = Dim == 2 ? 9 : 27;  // per axis: no shift, +L, -L

  struct Pair {
    Real r;               // |r_ab|
    std::uint32_t b;      // the neighbour's index
    std::uint32_t image;  // its stencil cell's periodic shift: shift_[image]
  };

  struct alignas(64) Block {  // one per thread, on its own cache lines
    std::vector<Pair> pairs;  // pairs[0 .. count-1] are the block's; the rest is room
    std::size_t count = 0;
    std::vector<std::size_t> start;
  };

  // The image code of a stencil cell's shift s: digit k is 0, 1 or 2 for s_k = 0, +L_k, -L_k.
  static std::uint32_t image_of(const Vec<Dim>& s) {
    std::uint32_t code = 0;
    for (int k = Dim - 1; k >= 0; --k) code = 3 * code + (s[k] == 0 ? 0u : s[k] > 0 ? 1u : 2u);
    return code;
  }

  // Writes a's pairs with the particles of the stencil cells `stencil` visits (a grid's cells
  // [begin, end) hold particles offset + begin .. offset + end - 1) from pairs[count] on (growing
  // the buffer when a cell's candidates might not fit) and returns the new end.
  template <class Stencil>
  std::size_t append_pairs(Index a, Index offset, std::vector<Pair>& pairs, std::size_t count,
                           Stencil&& stencil) const {
    const Vec<Dim> xa = positions_[static_cast<std::size_t>(a)];
    const Real s2 = support_ * support_;
    const std::size_t first = count;
    stencil([&](Index cell_begin, Index cell_end, const Vec<Dim>& s) {
      const Index begin = cell_begin + offset, end = cell_end + offset;
      if (pairs.size() < count + static_cast<std::size_t>(end - begin))
        pairs.resize(2 * (count + static_cast<std::size_t>(end - begin)));
      const std::uint32_t image = image_of(s);
      Pair* out = pairs.data() + count;
      for (Index b = begin; b < end; ++b) {
        const Vec<Dim> r_ab = (xa - positions_[static_cast<std::size_t>(b)]) + s;
        const Real r2 = r_ab.squaredNorm();
        *out = Pair{r2, static_cast<std::uint32_t>(b), image};  // r2 for now: its root below, kept pairs only
        out += r2 < s2;
      }
      count = static_cast<std::size_t>(out - pairs.data());
    });
    for (std::size_t i = first; i < count; ++i) pairs[i].r = std::sqrt(pairs[i].r);
    return count;
  }

  Real support_ = 0;
  std::span<const Vec<Dim>> positions_;
  std::array<Vec<Dim>, images> shift_{};
  std::vector<Block> blocks_;
  std::vector<std::span<const Pair>> pairs_of_;
};

}  // namespace sphst
