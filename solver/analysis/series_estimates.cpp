#include "analysis/series_estimates.hpp"

#include <algorithm>
#include <cmath>

namespace sphst::analysis {

namespace {

// The time at which y crosses `level` between samples i - 1 and i (linear interpolation).
double crossing_time(const std::vector<double>& t, const std::vector<double>& y, std::size_t i, double level) {
  const double a = y[i - 1] - level, b = y[i] - level;
  return t[i - 1] + (t[i] - t[i - 1]) * a / (a - b);
}

}  // namespace

std::optional<double> period_from_crossings(const std::vector<double>& t, const std::vector<double>& y) {
  if (y.size() < 3) return std::nullopt;
  double mean = 0, lo = y[0], hi = y[0];
  for (double v : y) mean += v / static_cast<double>(y.size()), lo = std::min(lo, v), hi = std::max(hi, v);
  const double band = 0.25 * 0.5 * (hi - lo);  // hysteresis: a crossing goes from beyond -band to beyond +band
  std::vector<double> crossings;
  int side = 0;  // -1 below the band, +1 above, 0 not yet known
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double v = y[i] - mean;
    const int now = v > band ? 1 : v < -band ? -1 : 0;
    if (now == 0) continue;
    if (side != 0 && now != side) {
      std::size_t j = i;  // the crossing of the mean between the last sample on the old side and this one
      while (j > 0 && (y[j - 1] - mean) * now > 0) --j;
      crossings.push_back(crossing_time(t, y, j, mean));
    }
    side = now;
  }
  if (crossings.size() < 2) return std::nullopt;
  return 2 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

std::optional<double> first_period_about(const std::vector<double>& t, const std::vector<double>& y, double level) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < y.size() && crossings.size() < 2; ++i) {
    const double a = y[i - 1] - level, b = y[i] - level;
    if ((a < 0 && b >= 0) || (a > 0 && b <= 0)) crossings.push_back(crossing_time(t, y, i, level));
  }
  if (crossings.size() < 2) return std::nullopt;
  return 2 * (crossings[1] - crossings[0]);
}

MeanEstimate batch_mean(const std::vector<double>& samples, int batches) {
  MeanEstimate e;
  if (samples.empty()) return e;
  for (double s : samples) e.mean += s / static_cast<double>(samples.size());
  const std::size_t size = samples.size() / static_cast<std::size_t>(batches);
  if (batches < 2 || size < 2) return e;
  const std::size_t first = samples.size() - size * static_cast<std::size_t>(batches);
  std::vector<double> means(static_cast<std::size_t>(batches), 0.0);
  for (std::size_t i = first; i < samples.size(); ++i) means[(i - first) / size] += samples[i] / static_cast<double>(size);
  double mean = 0, variance = 0;
  for (double m : means) mean += m / batches;
  for (double m : means) variance += (m - mean) * (m - mean) / (batches - 1);
  e.standard_error = std::sqrt(variance / batches);
  e.batches = batches;
  return e;
}

}  // namespace sphst::analysis
