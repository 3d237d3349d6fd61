// The estimates of analysis/series_estimates.hpp on series with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/series_estimates.hpp"

namespace sphst::analysis {
namespace {

TEST(BatchMean, IsTheMeanWithTheSpreadOfTheBatchMeansOverTheirCount) {
  const std::vector<double> samples = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};  // batches of 2: means 1.5, 3.5, ..., 9.5
  const MeanEstimate e = batch_mean(samples, 5);
  EXPECT_DOUBLE_EQ(e.mean, 5.5);
  ASSERT_TRUE(e.standard_error.has_value());
  EXPECT_NEAR(*e.standard_error, std::sqrt(10.0 / 5), 1e-15);  // variance of the batch means (16+4+0+4+16)/4 = 10
  EXPECT_EQ(e.batches, 5);
}

TEST(BatchMean, LeavesOutTheFirstSamplesThatDoNotFillABatch) {
  const MeanEstimate e = batch_mean({100, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 5);  // the 100 is in the mean, not the batches
  EXPECT_DOUBLE_EQ(e.mean, 155.0 / 11);
  EXPECT_NEAR(*e.standard_error, std::sqrt(2.0), 1e-15);
}

TEST(BatchMean, HasNoErrorBelowTwoSamplesPerBatch) {
  EXPECT_FALSE(batch_mean({1, 2, 3, 4, 5, 6, 7, 8, 9}, 5).standard_error.has_value());
  EXPECT_FALSE(batch_mean({}, 5).standard_error.has_value());
}

// Three whole periods: the samples' mean, the level crossed, is 0 to round-off. (Over a fraction of a period more
// the mean moves off 0 and the crossings with it: 3.33 periods give +0.9 %, a bias of this estimator.)
TEST(PeriodFromCrossings, IsThePeriodOfASampledSineOverWholePeriods) {
  std::vector<double> t, y;
  for (int i = 0; i <= 900; ++i) t.push_back(i * 1e-3), y.push_back(std::sin(2 * M_PI * t.back() / 0.3));
  const auto period = period_from_crossings(t, y);
  ASSERT_TRUE(period.has_value());
  EXPECT_NEAR(*period, 0.3, 1e-5);  // linear interpolation of crossings 1e-3 apart: error O(dt^2 / T)
}

}  // namespace
}  // namespace sphst::analysis
