#pragma once
// The neighbour pairs of one evaluation, found once and swept by every stage. build() walks the
// cell grid's 3^Dim stencil for each owned particle and keeps the pairs inside the support
// (b, r_ab, r^2), in the grid's own order: a sum over this list is bitwise the sum over the
// grid, for any thread count. The grid tests about three candidates per pair; every later
// sweep then reads only the pairs. Each thread fills its own buffer (capacity kept from step to
// step: no allocation once warm) for its static block of particles.
#include <omp.h>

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
    Real r2;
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
      std::vector<Pair>& pairs = blocks_[static_cast<std::size_t>(t)].pairs;
      pairs.clear();
      const Index begin = owned * t / threads, end = owned * (t + 1) / threads;
      std::vector<std::size_t>& start = blocks_[static_cast<std::size_t>(t)].start;
      start.resize(static_cast<std::size_t>(end - begin) + 1);
      for (Index a = begin; a < end; ++a) {
        start[static_cast<std::size_t>(a - begin)] = pairs.size();
        grid.for_each_neighbour(a, positions, [&](Index b, const Vec<Dim>& r_ab, Real r2) {
          pairs.push_back(Pair{r_ab, r2, b});
        });
      }
      start.back() = pairs.size();
      for (Index a = begin; a < end; ++a) {  // pointers only once the buffer stops growing
        const std::size_t i = static_cast<std::size_t>(a - begin);
        pairs_of_[static_cast<std::size_t>(a)] = std::span<const Pair>(pairs.data() + start[i], start[i + 1] - start[i]);
      }
    }
  }

  // Calls fn(b, r_ab, r2) for every neighbour b of owned particle a (a itself included), as
  // CellGrid::for_each_neighbour does; `positions` is unused (the pairs carry r_ab).
  template <class Fn>
  void for_each_neighbour(Index a, std::span<const Vec<Dim>>, Fn&& fn) const {
    for (const Pair& q : pairs_of_[static_cast<std::size_t>(a)]) fn(q.b, q.r_ab, q.r2);
  }

  std::span<const Pair> pairs_of(Index a) const { return pairs_of_[static_cast<std::size_t>(a)]; }
  Real support() const { return support_; }
  Index size() const {
    Index n = 0;
    for (const Block& block : blocks_) n += static_cast<Index>(block.pairs.size());
    return n;
  }

 private:
  struct alignas(64) Block {  // one per thread, on its own cache lines
    std::vector<Pair> pairs;
    std::vector<std::size_t> start;
  };
  Real support_ = 0;
  std::vector<Block> blocks_;
  std::vector<std::span<const Pair>> pairs_of_;
};

}  // namespace sphst
