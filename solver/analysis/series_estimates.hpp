#pragma once
// Estimates from a sampled time series: oscillation periods from crossings, and a mean with its
// standard error by batch means (the samples of a run are correlated: the spread of the means of
// contiguous batches, not of the samples, measures the uncertainty of their mean).
#include <optional>
#include <vector>

namespace sphst::analysis {

// Oscillation period of a sampled signal: twice the mean spacing of its crossings of its mean,
// each located by linear interpolation; a crossing counts only when the signal passes from
// beyond -b to beyond +b (b a quarter of its half-range), so quantisation noise (the x
// semi-axis moves in particle steps) makes no spurious crossings. Empty below two crossings.
std::optional<double> period_from_crossings(const std::vector<double>& t, const std::vector<double>& y);

// The first period of a sampled signal that oscillates about `level`: twice the time between its
// first two crossings of it (linearly interpolated). Empty below two crossings.
std::optional<double> first_period_about(const std::vector<double>& t, const std::vector<double>& y, double level);

// The mean of the samples and its standard error by batch means: the samples cut into `batches`
// contiguous batches of equal size (the first samples left out when they do not divide), the
// standard error the standard deviation of the batch means over sqrt(batches). The error is
// empty below two samples per batch.
struct MeanEstimate {
  double mean = 0;
  std::optional<double> standard_error;
  int batches = 0;
};
MeanEstimate batch_mean(const std::vector<double>& samples, int batches = 5);

}  // namespace sphst::analysis
