#pragma once
// Dense cell grid for neighbour search (cell size >= support radius, 3^Dim stencil).
// Periodic axes span the domain and wrap; open axes follow the particles' extent.
// build() returns the cell-sorted order; after the caller reorders the particles with it,
// for_each_neighbour sweeps neighbours of one particle with minimum-image pair vectors.
#include <algorithm>
#include <array>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/parallel.hpp"
#include "core/types.hpp"
#include "neighbours/domain.hpp"

namespace sphst {

template <int Dim>
class CellGrid {
 public:
  CellGrid(const Domain<Dim>& domain, Real support) : domain_(domain), support_(support) {
    if (!(support > 0)) throw std::invalid_argument("CellGrid: support radius must be > 0");
    for (int k = 0; k < Dim; ++k)
      if (domain.periodic[k] && domain.length(k) < 2 * support)
        throw std::invalid_argument("periodic axis " + std::to_string(k) + " has length " +
                                    std::to_string(domain.length(k)) +
                                    ", less than twice the support radius " + std::to_string(support));
  }

  // Bins the positions (already wrapped into the periodic domain) into cells and returns the
  // stable counting-sort order: order[i] is the old index of the particle that goes to slot i.
  std::span<const Index> build(std::span<const Vec<Dim>> positions) {
    size_grid(positions);
    const std::size_t n = positions.size();
    cell_of_.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallel_copy_from)
    for (std::size_t i = 0; i < n; ++i) cell_of_[i] = cell_index(positions[i]);
    cell_start_.assign(static_cast<std::size_t>(num_cells_) + 1, 0);
    for (Index c : cell_of_) ++cell_start_[static_cast<std::size_t>(c) + 1];
    for (std::size_t c = 0; c < static_cast<std::size_t>(num_cells_); ++c) cell_start_[c + 1] += cell_start_[c];
    order_.resize(n);
    cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[static_cast<std::size_t>(cursor_[static_cast<std::size_t>(cell_of_[i])]++)] = static_cast<Index>(i);
    for (std::size_t c = 0; c < static_cast<std::size_t>(num_cells_); ++c)  // the cell of each slot in sorted order
      std::fill(cell_of_.begin() + cell_start_[c], cell_of_.begin() + cell_start_[c + 1], static_cast<Index>(c));
    return order_;
  }

  // Calls fn(b, r_ab, r2) for every particle b (including a itself) with |r_ab|^2 < support^2,
  // r_ab = minimum image of x_a - x_b. Valid after build() and reordering by its order.
  // The periodic image is known from the stencil cell, so the pair vector is (x_a - x_b) + s
  // with s = 0 or +-L: bitwise the same as Domain::minimum_image, without a division per pair.
  template <class Fn>
  void for_each_neighbour(Index a, std::span<const Vec<Dim>> positions, Fn&& fn) const {
    const Vec<Dim> x = positions[static_cast<std::size_t>(a)];
    const Real s2 = support_ * support_;
    for_each_stencil_cell(a, [&](Index begin, Index end, const Vec<Dim>& s) {
      for (Index b = begin; b < end; ++b) {
        const Vec<Dim> r_ab = (x - positions[static_cast<std::size_t>(b)]) + s;
        const Real r2 = r_ab.squaredNorm();
        if (r2 < s2) fn(b, r_ab, r2);
      }
    });
  }

  // Calls fn(begin, end, s) for each cell of a's 3^Dim stencil, in the order for_each_neighbour
  // visits them: the particles begin .. end-1 of the cell are candidates, their pair vector with
  // a is (x_a - x_b) + s.
  template <class Fn>
  void for_each_stencil_cell(Index a, Fn&& fn) const {
    for_each_stencil_cell_of(coords_of(cell_of_[static_cast<std::size_t>(a)]), fn);
  }

  // The same for a point x that need not be one of the grid's particles (a wall particle
  // looking for fluid neighbours in the fluid's grid, or the reverse): x wrapped into the
  // domain on periodic axes; on an open axis it may lie outside the particles' extent, and only
  // the grid's cells within one cell of it are visited (none when it is farther).
  template <class Fn>
  void for_each_stencil_cell_at(const Vec<Dim>& x, Fn&& fn) const {
    std::array<Index, Dim> c{};
    for (int k = 0; k < Dim; ++k) {
      const Real cell = std::floor((x[k] - origin_[k]) / cell_size_[k]);
      c[k] = domain_.periodic[k] ? std::clamp<Index>(static_cast<Index>(cell), 0, cells_[k] - 1)
                                 : static_cast<Index>(std::clamp<Real>(cell, -2, static_cast<Real>(cells_[k]) + 1));
    }
    for_each_stencil_cell_of(c, fn);
  }

  Real support() const { return support_; }
  const Domain<Dim>& domain() const { return domain_; }
  Index num_cells() const { return num_cells_; }
  const std::array<Index, Dim>& cells_per_axis() const { return cells_; }

 private:
  template <class Fn>
  void for_each_stencil_cell_of(const std::array<Index, Dim>& ca, Fn&& fn) const {
    std::array<std::array<Index, 3>, Dim> nbr{};
    std::array<std::array<Real, 3>, Dim> shift{};
    std::array<int, Dim> count{};
    for (int k = 0; k < Dim; ++k) {
      count[k] = stencil_axis(k, ca[k], nbr[k], shift[k]);
      if (count[k] == 0) return;  // a point beyond an open axis's cells
    }
    std::array<int, Dim> i{};
    while (true) {
      Index cell = 0;
      Vec<Dim> s;
      for (int k = Dim - 1; k >= 0; --k) {
        cell = cell * cells_[k] + nbr[k][i[k]];
        s[k] = shift[k][i[k]];
      }
      fn(cell_start_[static_cast<std::size_t>(cell)], cell_start_[static_cast<std::size_t>(cell) + 1], s);
      int k = 0;
      while (k < Dim && ++i[k] == count[k]) i[k++] = 0;
      if (k == Dim) break;
    }
  }

  // Periodic axes: floor(L / support) cells over the domain. Open axes: cells of size
  // support from the particles' minimum, enough to cover their maximum.
  void size_grid(std::span<const Vec<Dim>> positions) {
    bool diverged = false;
    for (const auto& x : positions) diverged = diverged || !x.allFinite();
    Real total_cells = 1;
    for (int k = 0; k < Dim; ++k) {
      if (domain_.periodic[k]) {
        origin_[k] = domain_.min[k];
        cells_[k] = static_cast<Index>(std::floor(domain_.length(k) / support_));
        cell_size_[k] = domain_.length(k) / static_cast<Real>(cells_[k]);
      } else {
        Real lo = 0, hi = 0;
        if (!positions.empty()) {
          lo = hi = positions[0][k];
          for (const auto& x : positions) { lo = std::min(lo, x[k]); hi = std::max(hi, x[k]); }
        }
        origin_[k] = lo;
        cell_size_[k] = support_;
        const Real span_cells = std::floor((hi - lo) / support_) + 1;
        if (!(span_cells < 1e12)) diverged = true;
        cells_[k] = diverged ? 1 : static_cast<Index>(span_cells);
      }
      total_cells *= static_cast<Real>(cells_[k]);
    }
    // A dense grid over a cloud that has flown apart (or holds a NaN) would exhaust memory:
    // refuse clearly instead. The run's blow-up detector normally fires long before this.
    const Index limit = std::max<Index>(Index{1} << 22, 64 * static_cast<Index>(positions.size()));
    if (diverged || total_cells > static_cast<Real>(limit))
      throw std::runtime_error("CellGrid: particle positions diverged (non-finite, or spread over more than " +
                               std::to_string(limit) + " cells)");
    num_cells_ = static_cast<Index>(total_cells);
  }

  Index cell_index(const Vec<Dim>& x) const {
    Index cell = 0;
    for (int k = Dim - 1; k >= 0; --k) {
      Index c = static_cast<Index>(std::floor((x[k] - origin_[k]) / cell_size_[k]));
      c = std::clamp<Index>(c, 0, cells_[k] - 1);  // a particle exactly on the far edge
      cell = cell * cells_[k] + c;
    }
    return cell;
  }

  std::array<Index, Dim> coords_of(Index cell) const {
    std::array<Index, Dim> c{};
    for (int k = 0; k < Dim; ++k) { c[k] = cell % cells_[k]; cell /= cells_[k]; }
    return c;
  }

  // The cells next to coordinate c on axis k with the pair-vector shift of each: an open axis
  // clips at its ends; a periodic axis wraps, and a neighbour across the wrap holds images
  // displaced by one box length. With 2 cells on a periodic axis the other cell is visited
  // twice, once per image, and at most one image of a particle is within the support.
  int stencil_axis(int k, Index c, std::array<Index, 3>& cell, std::array<Real, 3>& shift) const {
    int count = 0;
    for (Index d = -1; d <= 1; ++d) {
      const Index n = c + d;
      if (!domain_.periodic[k]) {
        if (n < 0 || n >= cells_[k]) continue;
        cell[count] = n;
        shift[count++] = 0;
      } else if (n < 0) {
        cell[count] = n + cells_[k];
        shift[count++] = domain_.length(k);
      } else if (n >= cells_[k]) {
        cell[count] = n - cells_[k];
        shift[count++] = -domain_.length(k);
      } else {
        cell[count] = n;
        shift[count++] = 0;
      }
    }
    return count;
  }

  Domain<Dim> domain_;
  Real support_;
  std::array<Index, Dim> cells_{};
  Vec<Dim> origin_ = Vec<Dim>::Zero();
  Vec<Dim> cell_size_ = Vec<Dim>::Zero();
  Index num_cells_ = 0;
  std::vector<Index> cell_of_, cell_start_, cursor_, order_;
};

// Reference neighbour search by brute force over all particles, with the same pair vector
// and the same cut-off test as CellGrid: the tests compare the two.
template <int Dim, class Fn>
void for_each_neighbour_brute_force(Index a, std::span<const Vec<Dim>> positions, const Domain<Dim>& domain,
                                    Real support, Fn&& fn) {
  const Real s2 = support * support;
  for (std::size_t b = 0; b < positions.size(); ++b) {
    const Vec<Dim> r_ab = domain.minimum_image(positions[static_cast<std::size_t>(a)] - positions[b]);
    const Real r2 = r_ab.squaredNorm();
    if (r2 < s2) fn(static_cast<Index>(b), r_ab, r2);
  }
}

}  // namespace sphst
