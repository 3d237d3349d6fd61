// Cell-grid neighbour search against brute force: the same pairs with bitwise the same pair
// vectors, on random and lattice sets, periodic and open, 2D and 3D, with particles exactly
// on cell and domain boundaries; and the neighbour list against the grid: the same pairs in the
// same order with bitwise the same r_ab and r = sqrt(r2), on 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include <omp.h>

#include "neighbours/cell_grid.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"

namespace sphst {
namespace {

template <int Dim>
using Pair = std::tuple<Index, std::array<Real, Dim>, Real>;  // (original b, r_ab, r2)

template <int Dim>
std::array<Real, Dim> as_array(const Vec<Dim>& v) {
  std::array<Real, Dim> a{};
  for (int k = 0; k < Dim; ++k) a[k] = v[k];
  return a;
}

// Checks that the neighbour list holds the grid's pairs of every particle, in the grid's order,
// bitwise, whatever the thread count.
template <int Dim>
void expect_list_matches_grid(const CellGrid<Dim>& grid, const std::vector<Vec<Dim>>& sorted, Index total_pairs) {
  const std::span<const Vec<Dim>> x(sorted);
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    NeighbourList<Dim> list;
    list.build(grid, x, static_cast<Index>(sorted.size()));
    ASSERT_EQ(list.size(), total_pairs) << threads << " threads";
    for (Index a = 0; a < static_cast<Index>(sorted.size()); ++a) {
      std::vector<Pair<Dim>> from_grid, from_list;
      grid.for_each_neighbour(a, x, [&](Index b, const Vec<Dim>& r_ab, Real r2) {
        from_grid.emplace_back(b, as_array<Dim>(r_ab), std::sqrt(r2));
      });
      list.for_each_pair(a, [&](Index b, const Vec<Dim>& r_ab, Real r) { from_list.emplace_back(b, as_array<Dim>(r_ab), r); });
      ASSERT_TRUE(from_grid == from_list) << "particle " << a << ", " << threads << " threads";  // unsorted: same order
    }
  }
  omp_set_num_threads(1);
}

// Checks, for every particle, that the grid finds exactly the brute-force neighbour set.
template <int Dim>
void expect_grid_matches_brute_force(std::vector<Vec<Dim>> positions, const Domain<Dim>& domain, Real support) {
  for (auto& x : positions) x = domain.wrap(x);
  const std::vector<Vec<Dim>> original = positions;

  CellGrid<Dim> grid(domain, support);
  const auto order_span = grid.build(positions);
  const std::vector<Index> order(order_span.begin(), order_span.end());
  std::vector<Vec<Dim>> sorted(positions.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = original[static_cast<std::size_t>(order[i])];

  // order is a permutation
  std::vector<Index> check = order;
  std::sort(check.begin(), check.end());
  for (std::size_t i = 0; i < check.size(); ++i) ASSERT_EQ(check[i], static_cast<Index>(i));

  Index total_pairs = 0;
  for (std::size_t slot = 0; slot < sorted.size(); ++slot) {
    const Index a_original = order[slot];
    std::vector<Pair<Dim>> from_grid, from_brute;
    grid.for_each_neighbour(static_cast<Index>(slot), std::span<const Vec<Dim>>(sorted),
                            [&](Index b, const Vec<Dim>& r_ab, Real r2) {
                              from_grid.emplace_back(order[static_cast<std::size_t>(b)], as_array<Dim>(r_ab), r2);
                            });
    for_each_neighbour_brute_force<Dim>(a_original, std::span<const Vec<Dim>>(original), domain, support,
                                        [&](Index b, const Vec<Dim>& r_ab, Real r2) {
                                          from_brute.emplace_back(b, as_array<Dim>(r_ab), r2);
                                        });
    std::sort(from_grid.begin(), from_grid.end());
    std::sort(from_brute.begin(), from_brute.end());
    ASSERT_EQ(from_grid.size(), from_brute.size()) << "particle " << a_original;
    ASSERT_TRUE(from_grid == from_brute) << "particle " << a_original;  // bitwise identical pairs
    total_pairs += static_cast<Index>(from_grid.size());
  }
  EXPECT_GT(total_pairs, static_cast<Index>(positions.size()));  // the sets were not trivially empty
  expect_list_matches_grid<Dim>(grid, sorted, total_pairs);
}

template <int Dim>
Domain<Dim> unit_box(std::array<bool, Dim> periodic) {
  Domain<Dim> d;
  d.min = Vec<Dim>::Constant(-0.5);
  d.max = Vec<Dim>::Constant(0.5);
  d.max[0] = 0.7;  // unequal lengths
  d.periodic = periodic;
  return d;
}

template <int Dim>
std::vector<Vec<Dim>> random_points(int n, const Domain<Dim>& d, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(0, 1);
  std::vector<Vec<Dim>> x(static_cast<std::size_t>(n));
  for (auto& p : x)
    for (int k = 0; k < Dim; ++k) p[k] = d.min[k] + u(rng) * d.length(k);
  return x;
}

// Cell-centred lattice plus points exactly on lattice lines, cell edges and the domain faces.
template <int Dim>
std::vector<Vec<Dim>> lattice_points(Real dx, const Domain<Dim>& d) {
  std::vector<Vec<Dim>> x;
  std::array<int, Dim> n{};
  for (int k = 0; k < Dim; ++k) n[k] = static_cast<int>(std::round(d.length(k) / dx));
  std::array<int, Dim> i{};
  while (true) {
    Vec<Dim> p, q;
    for (int k = 0; k < Dim; ++k) {
      p[k] = d.min[k] + (i[k] + 0.5) * dx;
      q[k] = d.min[k] + i[k] * dx;  // on a grid line: includes the domain's min face
    }
    x.push_back(p);
    if ((i[0] + i[Dim - 1]) % 3 == 0) x.push_back(q);
    int k = 0;
    while (k < Dim && ++i[k] == n[k]) i[k++] = 0;
    if (k == Dim) break;
  }
  Vec<Dim> far = d.max;  // exactly on the max corner: wraps to min on periodic axes
  x.push_back(far);
  return x;
}

template <int Dim>
void run_all_cases(Real support) {
  const std::array<std::array<bool, Dim>, 3> periodicities = [] {
    std::array<std::array<bool, Dim>, 3> p{};
    p[0].fill(false);
    p[1].fill(true);
    p[2].fill(false);
    p[2][0] = true;  // mixed
    return p;
  }();
  for (const auto& periodic : periodicities) {
    const Domain<Dim> d = unit_box<Dim>(periodic);
    SCOPED_TRACE(testing::Message() << "periodic x:" << periodic[0] << " last:" << periodic[Dim - 1]
                                    << " support " << support);
    expect_grid_matches_brute_force<Dim>(random_points<Dim>(Dim == 2 ? 1500 : 2500, d, 7), d, support);
    // lattice spacing commensurate with the cell size: many points exactly on cell edges
    expect_grid_matches_brute_force<Dim>(lattice_points<Dim>(support / 2, d), d, support);
    expect_grid_matches_brute_force<Dim>(lattice_points<Dim>(support / 3.7, d), d, support);
  }
}

TEST(CellGrid, MatchesBruteForce2D) {
  run_all_cases<2>(0.1);
  run_all_cases<2>(0.35);  // periodic axes of only 2 cells: stencil cells must not repeat
}

TEST(CellGrid, MatchesBruteForce3D) {
  run_all_cases<3>(0.2);
  run_all_cases<3>(0.5);  // 2 cells per periodic axis, exactly L = 2 support on y and z
}

TEST(CellGrid, OpenCloudFarFromOrigin) {
  Domain<2> d;  // all axes open: the grid follows the particles wherever they are
  d.min = Vec<2>(0, 0);
  d.max = Vec<2>(1, 1);
  std::vector<Vec<2>> x = random_points<2>(800, d, 3);
  for (auto& p : x) p += Vec<2>(1.0e3, -250.0);
  expect_grid_matches_brute_force<2>(x, d, 0.08);
}

TEST(CellGrid, RejectsPeriodicBoxShorterThanTwoSupports) {
  Domain<2> d = unit_box<2>({true, true});
  EXPECT_THROW(CellGrid<2>(d, 0.51), std::invalid_argument);
}

TEST(CellGrid, RejectsDivergedPositions) {
  Domain<2> d = unit_box<2>({false, false});
  CellGrid<2> grid(d, 0.1);
  std::vector<Vec<2>> x = {Vec<2>(0, 0), Vec<2>(1e15, 0)};
  EXPECT_THROW(grid.build(x), std::runtime_error);
  x[1] = Vec<2>(std::nan(""), 0);
  EXPECT_THROW(grid.build(x), std::runtime_error);
}

TEST(Domain, WrapAndMinimumImage) {
  Domain<2> d = unit_box<2>({true, false});
  const Vec<2> w = d.wrap(Vec<2>(0.7, 3.0));  // exactly on max: goes to min; open axis untouched
  EXPECT_EQ(w[0], -0.5);
  EXPECT_EQ(w[1], 3.0);
  const Vec<2> r = d.minimum_image(Vec<2>(1.1, 0.9));  // L_x = 1.2
  EXPECT_NEAR(r[0], -0.1, 1e-15);
  EXPECT_EQ(r[1], 0.9);
}

TEST(Particles, ReorderMovesEveryArrayTogether) {
  Particles<2> p;
  p.resize(4);
  for (Index i = 0; i < 4; ++i) {
    const auto s = static_cast<std::size_t>(i);
    p.id[s] = i;
    p.position[s] = Vec<2>(i, -i);
    p.velocity[s] = Vec<2>(10 * i, 0);
    p.mass[s] = 1.0 + i;
    p.density[s] = 2.0 + i;
    p.pressure[s] = 3.0 + i;
    p.color[s] = 4.0 + i;
    p.phase[s] = static_cast<std::int32_t>(i % 2);
  }
  ParticleReorderer<2> reorder;
  const std::vector<Index> order = {2, 0, 3, 1};
  reorder.apply(p, order);
  reorder.apply(p, order);  // twice: the scratch buffers are reused
  const std::vector<Index> twice = {3, 2, 1, 0};
  for (std::size_t i = 0; i < 4; ++i) {
    const Real j = static_cast<Real>(twice[i]);
    EXPECT_EQ(p.id[i], twice[i]);
    EXPECT_EQ(p.position[i], Vec<2>(j, -j));
    EXPECT_EQ(p.velocity[i][0], 10 * j);
    EXPECT_EQ(p.mass[i], 1.0 + j);
    EXPECT_EQ(p.density[i], 2.0 + j);
    EXPECT_EQ(p.pressure[i], 3.0 + j);
    EXPECT_EQ(p.color[i], 4.0 + j);
    EXPECT_EQ(p.phase[i], twice[i] % 2);
  }
}

}  // namespace
}  // namespace sphst
