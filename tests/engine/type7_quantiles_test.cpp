// engine/type7_quantiles: the one type-7 routine, against a sorted brute force (the definition of
// Hyndman & Fan 1996 applied to a full sort) and hand-computed values, with its rule for infinite values.
#include "engine/type7_quantiles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "engine/exact_quantiles.hpp"

namespace ergopop::engine {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Type7Point, HandComputedRanksAndFractions) {
  // n = 5, p = 0.10: h = 0.4 → ranks 0 and 1, 0.4 of the way. p = 1: h = 4 → the last rank twice.
  const Type7Point a = type7_point(5, 0.10);
  EXPECT_EQ(a.low_rank, 0U);
  EXPECT_EQ(a.high_rank, 1U);
  EXPECT_DOUBLE_EQ(a.fraction, 0.4);
  const Type7Point b = type7_point(5, 1.0);
  EXPECT_EQ(b.low_rank, 4U);
  EXPECT_EQ(b.high_rank, 4U);
  EXPECT_EQ(b.fraction, 0.0);
}

TEST(Type7Interpolate, InfiniteValuesFollowOneRule) {
  EXPECT_EQ(type7_interpolate(1.0, 3.0, 0.25), 1.5);
  EXPECT_EQ(type7_interpolate(kInf, kInf, 0.5), kInf);  // not ∞ − ∞
  EXPECT_EQ(type7_interpolate(2.0, kInf, 0.0), 2.0);    // not 0·∞
  EXPECT_EQ(type7_interpolate(2.0, kInf, 0.5), kInf);
  EXPECT_EQ(type7_interpolate(-kInf, 1.0, 0.5), -kInf);
}

TEST(Type7Selection, EqualsTheSortedBruteForce) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> values(10'001);
  for (double& v : values) v = normal(rng);
  values[17] = kInf;  // an endurance that never ends
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const ReportQuantiles q = Type7Selection(values, 0, values.size(), false, SelectOrder::value).percentiles();
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_EQ(q[i], sorted_quantile(sorted, kReportPercentiles[i]));
}

TEST(Type7Selection, DecreasingTransformOfASubsetEqualsTheTransformedSort) {
  // The population's use: of the non-negative values (they sort after the negative ones), the quantiles
  // of exp(−2x), a decreasing transform.
  std::vector<double> values;
  for (int i = 0; i < 1000; ++i) values.push_back(i % 3 == 0 ? -1.0 - i : 0.001 * i);
  const auto negative =
      static_cast<std::size_t>(std::count_if(values.begin(), values.end(), [](double v) { return v < 0; }));
  const auto transform = [](double x) { return std::exp(-2.0 * x); };
  std::vector<double> transformed;
  for (double v : values)
    if (v >= 0) transformed.push_back(transform(v));
  std::sort(transformed.begin(), transformed.end());
  const Type7Selection s(values, negative, values.size() - negative, true, SelectOrder::value);
  const ReportQuantiles q = s.percentiles(transform);
  for (std::size_t i = 0; i < q.size(); ++i)
    EXPECT_EQ(q[i], sorted_quantile(transformed, kReportPercentiles[i])) << kReportPercentiles[i];
}

TEST(Type7Selection, RefusesAnEmptySet) {
  const std::vector<double> values{1.0};
  EXPECT_THROW(Type7Selection(values, 0, 0, false, SelectOrder::value), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::engine
