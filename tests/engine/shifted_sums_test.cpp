// ShiftedSums against a hand calculation and against a two-pass computation on data far from zero
// (where unshifted Σx² − n·mean² loses every digit), and its hand-over to RunningStats.
#include "engine/shifted_sums.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ergopop::engine {
namespace {

TEST(ShiftedSums, HandCalculatedDataSet) {
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, Σ(x − 5)² = 32, sample variance 32/7 (shift 2: Σd = 24, Σd² = 104,
  // M2 = 104 − 24²/8 = 32).
  ShiftedSums sums;
  for (double x : {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0}) sums.add(x);
  const RunningStats stats = sums.to_running_stats();
  EXPECT_EQ(stats.count(), 8U);
  EXPECT_EQ(stats.mean(), 5.0);
  EXPECT_EQ(stats.variance(), 32.0 / 7.0);
  EXPECT_EQ(stats.min(), 2.0);
  EXPECT_EQ(stats.max(), 9.0);
}

TEST(ShiftedSums, EmptyGivesEmptyStats) {
  const RunningStats stats = ShiftedSums{}.to_running_stats();
  EXPECT_EQ(stats.count(), 0U);
  EXPECT_TRUE(std::isnan(stats.mean()));
}

TEST(ShiftedSums, AgreesWithTwoPassFarFromZero) {
  // 1e8 + 3·sin(i): the shift (the first value) sits within the spread, so M2 keeps its digits.
  std::vector<double> values;
  for (int i = 0; i < 100000; ++i) values.push_back(1e8 + 3.0 * std::sin(0.37 * i));
  ShiftedSums sums;
  for (double x : values) sums.add(x);
  // Two passes on x − 1e8 (exact subtractions, Sterbenz), the mean shifted back at the end.
  double offset_sum = 0.0;
  for (double x : values) offset_sum += x - 1e8;
  const double offset_mean = offset_sum / static_cast<double>(values.size());
  double m2 = 0.0;
  for (double x : values) m2 += (x - 1e8 - offset_mean) * (x - 1e8 - offset_mean);
  const double mean = 1e8 + offset_mean;
  const RunningStats stats = sums.to_running_stats();
  EXPECT_NEAR(stats.mean(), mean, 1e-7);
  EXPECT_NEAR(stats.variance(), m2 / static_cast<double>(values.size() - 1), 1e-9);
  // Welford's route on the same values agrees with it.
  RunningStats welford;
  for (double x : values) welford.add(x);
  EXPECT_NEAR(stats.variance(), welford.variance(), 1e-7);
}

TEST(ShiftedSums, MergesLikeWelfordBlocks) {
  RunningStats from_sums;
  RunningStats welford;
  for (int block = 0; block < 5; ++block) {
    ShiftedSums sums;
    for (int i = 0; i < 997; ++i) {
      const double x = 100.0 * block + std::cos(i);
      sums.add(x);
      welford.add(x);
    }
    from_sums.merge(sums.to_running_stats());
  }
  EXPECT_EQ(from_sums.count(), welford.count());
  EXPECT_NEAR(from_sums.mean(), welford.mean(), 1e-12);
  EXPECT_NEAR(from_sums.variance(), welford.variance(), 1e-9);
}

}  // namespace
}  // namespace ergopop::engine
