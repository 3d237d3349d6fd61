#pragma once
// Helpers shared by the interface-geometry unit tests (test_interface_*.cpp): a brute-force
// neighbour source with the CellGrid interface, per-particle kernel sums that bound the
// round-off of the geometry sums, and the printing of measured values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "neighbours/cell_grid.hpp"
#include "particles/particles.hpp"

namespace sphst::test {

constexpr Real unit_roundoff = std::numeric_limits<Real>::epsilon() / 2;

// gamma_n = n u / (1 - n u): |fl(sum of n terms) - sum| <= gamma_{n-1} sum |terms| (Higham,
// Accuracy and Stability of Numerical Algorithms, 2002, §3.1), whatever the order of the sum.
inline Real gamma(Index n) { return static_cast<Real>(n) * unit_roundoff / (1 - static_cast<Real>(n) * unit_roundoff); }

// Every pair within `radius` by brute force over all particles (for_each_neighbour_brute_force),
// in index order: the same pairs as a CellGrid, visited in another order.
template <int Dim>
struct BruteForceNeighbours {
  Domain<Dim> domain;
  Real radius = 0;
  Real support() const { return radius; }
  template <class Fn>
  void for_each_neighbour(Index a, std::span<const Vec<Dim>> positions, Fn&& fn) const {
    for_each_neighbour_brute_force<Dim>(a, positions, domain, radius, fn);
  }
};

// Per particle, with kernel K over the neighbours `neighbours` reports: the number of
// neighbours N_a, S_a = sum_b V_b W_ab and G_a = sum_b V_b |grad_a W_ab| (V_b = m_b / rho_b).
struct KernelSums {
  std::vector<Index> count;
  std::vector<Real> s, g;
  Index max_count() const { return *std::max_element(count.begin(), count.end()); }
  Real max_s() const { return *std::max_element(s.begin(), s.end()); }
  Real max_g() const { return *std::max_element(g.begin(), g.end()); }
};

template <class K, class Neighbours>
KernelSums kernel_sums(const Particles<K::dim>& p, const Neighbours& neighbours, const K& kernel) {
  KernelSums sums;
  const auto n = static_cast<std::size_t>(p.owned);
  sums.count.assign(n, 0);
  sums.s.assign(n, 0);
  sums.g.assign(n, 0);
  for (std::size_t a = 0; a < n; ++a)
    neighbours.for_each_neighbour(static_cast<Index>(a), std::span<const Vec<K::dim>>(p.position),
                                  [&](Index b, const Vec<K::dim>& r_ab, Real r2) {
                                    const auto sb = static_cast<std::size_t>(b);
                                    const Real V = p.mass[sb] / p.density[sb], r = std::sqrt(r2);
                                    if (r >= kernel.support()) return;
                                    ++sums.count[a];
                                    sums.s[a] += V * kernel.W(r);
                                    sums.g[a] += V * kernel.grad(r_ab, r).norm();
                                  });
  return sums;
}

// Prints a measured value and records it as a test property (it appears in the XML report).
inline void report(const std::string& key, Real value) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.4e", value);
  std::cout << "[ measured ] " << key << " = " << text << "\n";
  ::testing::Test::RecordProperty(key, text);
}

}  // namespace sphst::test
