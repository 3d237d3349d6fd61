#include "surface_tension/phase_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sphst {

namespace {

std::string pair_name(const SurfaceTensionPair& pair) {
  return "[" + std::to_string(pair.i) + ", " + std::to_string(pair.j) + "]";
}

}  // namespace

std::vector<Real> phase_wise_sigma(int phases, std::span<const SurfaceTensionPair> pairs) {
  if (phases < 3) throw std::invalid_argument("the phase-wise decomposition needs three or more phases");
  const auto n = static_cast<std::size_t>(phases);
  std::vector<std::vector<int>> given(n, std::vector<int>(n, 0));
  for (const SurfaceTensionPair& pair : pairs) {
    if (pair.i < 0 || pair.j < 0 || pair.i >= phases || pair.j >= phases)
      throw std::invalid_argument("pair " + pair_name(pair) + ": a phase index is out of range 0.." + std::to_string(phases - 1));
    if (pair.i == pair.j) throw std::invalid_argument("pair " + pair_name(pair) + ": the two phases must differ");
    if (!(pair.sigma >= 0) || !std::isfinite(pair.sigma))
      throw std::invalid_argument("pair " + pair_name(pair) + ": sigma must be finite and >= 0");
    int& count = given[static_cast<std::size_t>(std::min(pair.i, pair.j))][static_cast<std::size_t>(std::max(pair.i, pair.j))];
    if (++count > 1) throw std::invalid_argument("pair " + pair_name(pair) + " is given more than once");
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (!given[i][j]) throw std::invalid_argument("pair [" + std::to_string(i) + ", " + std::to_string(j) + "] is missing");
  // Least squares of A x = s, one row e_i + e_j per pair: every pair present, A^T A = (N - 2) I + 1 1^T,
  // so x_k = (b_k - T / (N - 1)) / (N - 2) with b_k the sum of the pairs of phase k and T the sum
  // of all pairs (for N = 3: sigma_0 = (s01 + s02 - s12)/2 and cyclically).
  std::vector<Real> b(n, 0);
  Real total = 0, largest = 0;
  for (const SurfaceTensionPair& pair : pairs) {
    b[static_cast<std::size_t>(pair.i)] += pair.sigma;
    b[static_cast<std::size_t>(pair.j)] += pair.sigma;
    total += pair.sigma;
    largest = std::max(largest, pair.sigma);
  }
  std::vector<Real> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = (b[k] - total / static_cast<Real>(phases - 1)) / static_cast<Real>(phases - 2);
  // Round-off of these sums: a few units in the last place of the largest coefficient per phase.
  const Real round_off = 16 * static_cast<Real>(phases) * std::numeric_limits<Real>::epsilon() * largest;
  std::size_t worst = 0;
  Real worst_residual = 0;
  for (std::size_t r = 0; r < pairs.size(); ++r) {
    const Real residual = x[static_cast<std::size_t>(pairs[r].i)] + x[static_cast<std::size_t>(pairs[r].j)] - pairs[r].sigma;
    if (std::abs(residual) > std::abs(worst_residual)) worst = r, worst_residual = residual;
  }
  if (std::abs(worst_residual) > round_off)
    throw std::invalid_argument(
        "the pair coefficients cannot be split into per-phase sigma_k with sigma_k + sigma_l = sigma_kl (pair " +
        pair_name(pairs[worst]) + " misses its least-squares value by " + std::to_string(worst_residual) +
        "); the phase-wise decomposition (Hu & Adams 2006) needs a consistent set");
  std::vector<Real> sigma(n);
  for (std::size_t k = 0; k < n; ++k) {
    // Exact zeros (e.g. s_kl = s_km + ... on the boundary of the triangle inequality) may come out as -round-off.
    sigma[k] = std::abs(x[k]) <= round_off ? 0 : x[k];
    if (sigma[k] < 0)
      throw std::invalid_argument("phase " + std::to_string(k) + " gets sigma_k = " + std::to_string(sigma[k]) +
                                  " < 0: the pair coefficients break the triangle inequality (a pair with phase " +
                                  std::to_string(k) + " exceeds the sum of the other two), so no Neumann triangle "
                                  "exists and phase " + std::to_string(k) + " would spread between the others");
  }
  return sigma;
}

}  // namespace sphst
