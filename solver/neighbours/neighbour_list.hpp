#pragma once
// The neighbour pairs of one evaluation, swept by every stage, for a range of query particles:
// the owned fluid particles (their pairs with every particle of the grid, and of the walls' grid
// if any), or the wall particles (their pairs with the fluid's grid). A pair holds b, |r_ab| and
// the periodic image of its stencil cell (16 bytes in double; or b and the image only, 4 bytes,
// in the compact storage below); r_ab = (x_a - x_b) + s is recomputed from the positions, which
// are small and in cache, as the grid computes it, rather than streamed from the list: the
// sweeps read half the bytes.
//
// Verlet list with a skin: when the grid was built for a reach larger than the pair support
// (support + skin), build() keeps every candidate within the reach (b and its image, 4 bytes)
// and refresh() lists, from the candidates alone, the pairs within the support at the current
// positions. The candidates stay valid while no particle has moved by half the skin since the
// build (two particles approaching each other close the gap by at most the skin): the caller
// tracks that and rebuilds. With reach == support no candidates are kept, build() lists the
// pairs directly, and refresh() must not be called (a rebuild every evaluation).
//
// Either way the pairs of a are in the grid's order of the last build and every pair within the
// support is there with bitwise the grid's r_ab and r = sqrt(r2): a sum over this list is
// bitwise the same for any thread count. The walks are branch-free (every candidate is
// written, the end of the list advances only for one inside the radius: a branch the predictor
// cannot learn), and the square root is taken once per pair here instead of in every sweep.
// Each thread fills its own block of the query particles; the buffers keep their size from
// build to build, so a warm build or refresh allocates nothing.
//
// Kernel table: tabulate(kernel) stores W(r) and F(r) = W'(r)/r of one kernel at every pair
// (16 bytes a pair), so that the sweeps with that kernel read them instead of evaluating it in
// every sweep (for_each_kernel_pair, interface/gather.hpp): bitwise the values they would
// compute. A build or refresh clears it.
//
// Compact storage (PairStorage::compact): a pair is only b and its image (4 bytes, as a
// candidate) and every sweep recomputes r = sqrt(r2) from the same r_ab, bitwise the stored r,
// and evaluates its kernel (no table): a quarter of the bytes per pair and no table, for runs
// that memory limits; every sweep pays for its kernel (measured: reports/results/speed/).
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "core/types.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/pair_storage.hpp"

namespace sphst {

template <int Dim>
class NeighbourList {
 public:
  explicit NeighbourList(PairStorage storage = PairStorage::full) : storage_(storage) {}

  // The pairs of particles 0 .. owned-1 with every particle the grid holds, within `support`
  // (at most the grid's support, its default); the grid must have been built on these positions
  // (and the particles reordered by it). With `walls`, also their pairs with the particles of
  // that grid, built on positions[owned ..] (the wall particles, which follow the owned ones):
  // a's fluid neighbours come first, then its wall neighbours. The list reads `positions` again
  // in refresh() and for_each_pair: valid while the span stays valid (the positions may move).
  void build(const CellGrid<Dim>& grid, std::span<const Vec<Dim>> positions, Index owned,
             const CellGrid<Dim>* walls = nullptr, Real support = 0) {
    build_lists(grid, positions, 0, owned, support, [&](Index a, auto&& cell) {
      grid.for_each_stencil_cell(a, cell);
      if (walls)
        walls->for_each_stencil_cell_at(positions[static_cast<std::size_t>(a)],
                                        [&](Index begin, Index end, const Vec<Dim>& s) { cell(begin + owned, end + owned, s); });
    });
  }

  // The pairs of the points positions[first .. first+count-1] (the wall particles, which need
  // not be the grid's) with the particles of `grid` (positions[0 ..], the fluid's), within
  // `support` (default: the grid's).
  void build_for_points(const CellGrid<Dim>& grid, std::span<const Vec<Dim>> positions, Index first, Index count,
                        Real support = 0) {
    build_lists(grid, positions, first, count, support, [&](Index a, auto&& cell) {
      grid.for_each_stencil_cell_at(positions[static_cast<std::size_t>(a)], cell);
    });
  }

  // Makes refresh() and for_each_pair read `positions` from now on (a list whose candidates
  // were found at other positions, e.g. those of a checkpoint's last build).
  void read_positions(std::span<const Vec<Dim>> positions) { positions_ = positions; }

  // The pairs within the support at the current positions, from the candidates of the last
  // build (requires keeps_candidates()).
  void refresh() {
    if (!keeps_candidates())
      throw std::logic_error("NeighbourList::refresh: the list was built without a skin (rebuild it instead)");
    tabulated_ = false;
#pragma omp parallel for schedule(static)
    for (std::size_t t = 0; t < blocks_.size(); ++t) {
      Block& block = blocks_[t];
      if (storage_ == PairStorage::compact) refresh_block(block, block.codes, [](Real, Candidate q) { return q; });
      else refresh_block(block, block.pairs, full_pair);
      point_at_pairs(block);
    }
  }

  // W and F = W'(r)/r of the tabulated kernel at one pair.
  struct KernelValues {
    Real W, F;
  };

  // Calls fn(b, r_ab, r) for every neighbour b of query particle a (a itself included, r = 0,
  // when it is one of the grid's), in CellGrid::for_each_neighbour's order at the last build
  // and with its r_ab, bitwise; fn(b, r_ab, r, values) when fn takes the pair's KernelValues
  // too (requires a table: tabulated()).
  template <class Fn>
  void for_each_pair(Index a, Fn&& fn) const {
    const auto i = static_cast<std::size_t>(a - first_);
    const Vec<Dim> xa = positions_[static_cast<std::size_t>(a)];
    constexpr bool with_values = std::is_invocable_v<Fn&, Index, const Vec<Dim>&, Real, const KernelValues&>;
    if constexpr (with_values) {
      const std::span<const Pair> pairs = pairs_of_[i];
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        const Pair& q = pairs[k];
        fn(static_cast<Index>(q.b), Vec<Dim>((xa - positions_[q.b]) + shift_[q.image]), q.r, values_of_[i][k]);
      }
    } else {
      // One call site for both storages: fn, usually a sweep's whole pair term, is inlined once.
      const bool compact = storage_ == PairStorage::compact;
      const std::size_t n = compact ? codes_of_[i].size() : pairs_of_[i].size();
      const Pair* pairs = compact ? nullptr : pairs_of_[i].data();
      const Candidate* codes = compact ? codes_of_[i].data() : nullptr;
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t b = compact ? codes[k].b() : pairs[k].b, image = compact ? codes[k].image() : pairs[k].image;
        const Vec<Dim> r_ab = (xa - positions_[b]) + shift_[image];
        fn(static_cast<Index>(b), r_ab, compact ? std::sqrt(r_ab.squaredNorm()) : pairs[k].r);
      }
    }
  }

  // Stores W and F of `kernel` at every pair's r (see the header comment).
  // A compact list keeps no table: tabulated() stays false.
  template <class K>
  void tabulate(const K& kernel) {
    if (storage_ == PairStorage::compact) return;
    values_of_.resize(pairs_of_.size());
#pragma omp parallel for schedule(static)
    for (std::size_t t = 0; t < blocks_.size(); ++t) {
      Block& block = blocks_[t];
      grow_to(block.values, block.count);
      for (std::size_t k = 0; k < block.count; ++k) {
        const Real r = block.pairs[k].r;
        block.values[k] = KernelValues{kernel.W(r), kernel.F(r)};
      }
      for (Index a = block.begin; a < block.end; ++a)
        values_of_[static_cast<std::size_t>(a - first_)] = block.values.data() + block.start[static_cast<std::size_t>(a - block.begin)];
    }
    table_shape_ = shape_tag<typename K::shape_type>();
    table_h_ = kernel.h();
    tabulated_ = true;
  }

  // True when the table holds `kernel`'s values (its shape and h).
  template <class K>
  bool tabulated(const K& kernel) const {
    return tabulated_ && table_shape_ == shape_tag<typename K::shape_type>() && table_h_ == kernel.h();
  }

  PairStorage storage() const { return storage_; }
  Real support() const { return support_; }
  // The radius the candidates were found within: support() plus the skin.
  Real reach() const { return reach_; }
  bool keeps_candidates() const { return reach_ > support_; }
  // The pairs within the support.
  Index size() const {
    Index n = 0;
    for (const Block& block : blocks_) n += static_cast<Index>(block.count);
    return n;
  }
  // The candidates of the last build (0 without a skin).
  Index candidates() const {
    Index n = 0;
    for (const Block& block : blocks_) n += static_cast<Index>(block.candidate_start.empty() ? 0 : block.candidate_start.back());
    return n;
  }
  // The bytes the list holds, for the memory report: its buffers' sizes (a buffer's capacity
  // beyond its size is never written, so never resident).
  std::size_t bytes() const {
    std::size_t n = pairs_of_.size() * sizeof(std::span<const Pair>) + codes_of_.size() * sizeof(std::span<const Candidate>) +
                    values_of_.size() * sizeof(KernelValues*);
    for (const Block& block : blocks_)
      n += block.pairs.size() * sizeof(Pair) + (block.candidates.size() + block.codes.size()) * sizeof(Candidate) +
           block.values.size() * sizeof(KernelValues) + (block.start.size() + block.candidate_start.size()) * sizeof(std::size_t);
    return n;
  }

 private:
  static constexpr int images = Dim == 2 ? 9 : 27;  // per axis: no shift, +L, -L

  // One address per kernel shape: what tabulated() compares (a pointer, not a type name).
  template <class Shape>
  static const void* shape_tag() {
    static const char tag = 0;
    return &tag;
  }

  struct Pair {
    Real r;               // |r_ab|
    std::uint32_t b;      // the neighbour's index
    std::uint32_t image;  // its stencil cell's periodic shift: shift_[image]
  };
  // A candidate: b in the low 27 bits, its image in the high 5 (27 images < 32).
  struct Candidate {
    static constexpr std::uint32_t b_bits = 27, b_mask = (1u << b_bits) - 1;
    std::uint32_t code;
    std::uint32_t b() const { return code & b_mask; }
    std::uint32_t image() const { return code >> b_bits; }
  };

  struct alignas(64) Block {  // one per thread, on its own cache lines
    Index begin = 0, end = 0;      // its query particles
    std::vector<Pair> pairs;       // full storage: pairs[0 .. count-1] are the block's; the rest is room
    std::vector<Candidate> codes;  // compact storage: the same, as b and image only
    std::size_t count = 0;
    std::vector<std::size_t> start;  // a's pairs are pairs[start[a - begin] ..]
    std::vector<Candidate> candidates;
    std::vector<std::size_t> candidate_start;
    std::vector<KernelValues> values;  // values[k]: the kernel table at pairs[k]
  };

  // The image code of a stencil cell's shift s: digit k is 0, 1 or 2 for s_k = 0, +L_k, -L_k.
  static std::uint32_t image_of(const Vec<Dim>& s) {
    std::uint32_t code = 0;
    for (int k = Dim - 1; k >= 0; --k) code = 3 * code + (s[k] == 0 ? 0u : s[k] > 0 ? 1u : 2u);
    return code;
  }

  // stencils(a, cell) calls cell(begin, end, s) for each stencil cell of query a: the
  // particles begin .. end-1 are candidates with pair vector (x_a - x_b) + s.
  template <class Stencils>
  void build_lists(const CellGrid<Dim>& grid, std::span<const Vec<Dim>> positions, Index first, Index count,
                   Real support, Stencils&& stencils) {
    if (positions.size() > Candidate::b_mask)
      throw std::length_error("NeighbourList: more than 2^27 - 1 particles in one list (split the domain)");
    reach_ = grid.support();
    support_ = support > 0 ? support : reach_;
    if (support_ > reach_) throw std::invalid_argument("NeighbourList: the pair support exceeds the grid's cell reach");
    positions_ = positions;
    first_ = first;
    tabulated_ = false;
    for (int image = 0; image < images; ++image)
      for (int k = 0, code = image; k < Dim; ++k, code /= 3) {
        const Real L = grid.domain().length(k);
        shift_[static_cast<std::size_t>(image)][k] = code % 3 == 0 ? Real(0) : code % 3 == 1 ? L : -L;
      }
    if (storage_ == PairStorage::compact) codes_of_.resize(static_cast<std::size_t>(count));
    else pairs_of_.resize(static_cast<std::size_t>(count));
#pragma omp parallel
    {
      const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
      if (blocks_.size() != static_cast<std::size_t>(threads)) blocks_.resize(static_cast<std::size_t>(threads));
      Block& block = blocks_[static_cast<std::size_t>(t)];
      block.begin = first + count * t / threads;
      block.end = first + count * (t + 1) / threads;
      block.start.resize(static_cast<std::size_t>(block.end - block.begin) + 1);
      if (keeps_candidates()) {
        block.candidate_start.resize(block.start.size());
        std::size_t n = 0;
        for (Index a = block.begin; a < block.end; ++a) {
          block.candidate_start[static_cast<std::size_t>(a - block.begin)] = n;
          n = append_within(a, reach_, block.candidates, n, stencils, [](Real, Candidate q) { return q; });
        }
        block.candidate_start.back() = n;
      } else {
        block.candidates.clear();
        block.candidate_start.clear();
        if (storage_ == PairStorage::compact)
          list_block(block, block.codes, stencils, [](Real, Candidate q) { return q; });
        else
          list_block(block, block.pairs, stencils, full_pair);
        point_at_pairs(block);  // pointers only once the buffer stops growing
      }
    }
    if (keeps_candidates()) refresh();
  }

  // Writes make(r2, candidate) for every candidate b of query a within `radius` from out[count]
  // on (growing the buffer when a cell's candidates might not fit) and returns the new end.
  template <class Out, class Stencils, class Make>
  std::size_t append_within(Index a, Real radius, std::vector<Out>& out, std::size_t count, Stencils& stencils,
                            Make&& make) const {
    const Vec<Dim> xa = positions_[static_cast<std::size_t>(a)];
    const Real r2_max = radius * radius;
    stencils(a, [&](Index begin, Index end, const Vec<Dim>& s) {
      grow_to(out, count + static_cast<std::size_t>(end - begin));
      const std::uint32_t image = image_of(s) << Candidate::b_bits;
      Out* next = out.data() + count;
      for (Index b = begin; b < end; ++b) {
        const Vec<Dim> r_ab = (xa - positions_[static_cast<std::size_t>(b)]) + s;
        const Real r2 = r_ab.squaredNorm();
        *next = make(r2, Candidate{static_cast<std::uint32_t>(b) | image});
        next += r2 < r2_max;
      }
      count = static_cast<std::size_t>(next - out.data());
    });
    return count;
  }

  // Without a skin: the pairs of each query of the block, straight from the grid's cells.
  template <class Out, class Stencils, class Make>
  void list_block(Block& block, std::vector<Out>& out, Stencils& stencils, Make&& make) const {
    std::size_t n = 0;
    for (Index a = block.begin; a < block.end; ++a) {
      block.start[static_cast<std::size_t>(a - block.begin)] = n;
      const std::size_t kept = append_within(a, reach_, out, n, stencils, make);
      n = finish_pairs(out, n, kept);
    }
    block.start.back() = block.count = n;
  }

  // With a skin: the pairs of each query of the block within the support, from its candidates.
  template <class Out, class Make>
  void refresh_block(Block& block, std::vector<Out>& out, Make&& make) const {
    const Real s2 = support_ * support_;
    std::size_t count = 0;
    for (Index a = block.begin; a < block.end; ++a) {
      const std::size_t i = static_cast<std::size_t>(a - block.begin);
      block.start[i] = count;
      const Vec<Dim> xa = positions_[static_cast<std::size_t>(a)];
      grow_to(out, count + (block.candidate_start[i + 1] - block.candidate_start[i]));  // room for every candidate of a
      Out* next = out.data() + count;
      for (std::size_t c = block.candidate_start[i]; c < block.candidate_start[i + 1]; ++c) {
        const Candidate q = block.candidates[c];
        const Vec<Dim> r_ab = (xa - positions_[q.b()]) + shift_[q.image()];
        const Real r2 = r_ab.squaredNorm();
        *next = make(r2, q);
        next += r2 < s2;
      }
      count = finish_pairs(out, count, static_cast<std::size_t>(next - out.data()));
    }
    block.start.back() = block.count = count;
  }

  // A full-storage pair (r2 in place of r until finish_pairs).
  static Pair full_pair(Real r2, Candidate q) { return Pair{r2, q.b(), q.image()}; }

  // Grows a buffer to at least n entries, with an eighth to spare: the lists grow a little as
  // particles move, so a warm build or refresh rarely allocates, and the spare room is what
  // the list holds beyond its entries.
  template <class T>
  static void grow_to(std::vector<T>& buffer, std::size_t n) {
    if (buffer.size() < n) buffer.resize(n + n / 8);
  }

  // The pairs [first, end) of full storage hold r2 in place of r: takes the roots and returns
  // end (compact storage holds no r).
  template <class Out>
  static std::size_t finish_pairs(std::vector<Out>& pairs, std::size_t first, std::size_t end) {
    if constexpr (std::is_same_v<Out, Pair>)
      for (std::size_t i = first; i < end; ++i) pairs[i].r = std::sqrt(pairs[i].r);
    return end;
  }

  void point_at_pairs(const Block& block) {
    for (Index a = block.begin; a < block.end; ++a) {
      const std::size_t i = static_cast<std::size_t>(a - block.begin), q = static_cast<std::size_t>(a - first_);
      const std::size_t begin = block.start[i], size = block.start[i + 1] - block.start[i];
      if (storage_ == PairStorage::compact) codes_of_[q] = std::span<const Candidate>(block.codes.data() + begin, size);
      else pairs_of_[q] = std::span<const Pair>(block.pairs.data() + begin, size);
    }
  }

  Real support_ = 0, reach_ = 0;
  Index first_ = 0;
  std::span<const Vec<Dim>> positions_;
  std::array<Vec<Dim>, images> shift_{};
  std::vector<Block> blocks_;
  PairStorage storage_;
  std::vector<std::span<const Pair>> pairs_of_;          // full storage: the pairs of each query
  std::vector<std::span<const Candidate>> codes_of_;     // compact storage: the same
  std::vector<const KernelValues*> values_of_;
  bool tabulated_ = false;
  const void* table_shape_ = nullptr;
  Real table_h_ = 0;
};

}  // namespace sphst
