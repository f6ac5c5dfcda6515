// held_capacity_percentiles (studies/runs/held_capacity_percentiles.hpp) against a second algorithm: at each
// reporting time, sort every worker's HS(t) = exp(−|rate|·t) with the exhausted (MET < t) placed below all
// of them, and read the type-7 percentile off the sorted array (NaN where its lower rank is exhausted).
#include "studies/runs/held_capacity_percentiles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "engine/type7_quantiles.hpp"

namespace ergopop::studies {
namespace {

std::vector<engine::ReportQuantiles> by_full_sort(const std::vector<double>& met,
                                                  const std::vector<double>& rate,
                                                  const std::vector<double>& times) {
  std::vector<engine::ReportQuantiles> out(times.size());
  const std::size_t n = met.size();
  for (std::size_t c = 0; c < times.size(); ++c) {
    std::vector<double> hs;  // −∞ marks an exhausted worker: below every capacity
    for (std::size_t k = 0; k < n; ++k)
      hs.push_back(met[k] < times[c] ? -std::numeric_limits<double>::infinity()
                                     : std::exp(-std::abs(rate[k]) * times[c]));
    std::sort(hs.begin(), hs.end());
    for (std::size_t i = 0; i < engine::kReportPercentiles.size(); ++i) {
      const engine::Type7Point p = engine::type7_point(n, engine::kReportPercentiles[i]);
      out[c][i] = std::isinf(hs[p.low_rank])
                      ? std::numeric_limits<double>::quiet_NaN()
                      : engine::type7_interpolate(hs[p.low_rank], hs[p.high_rank], p.fraction);
    }
  }
  return out;
}

void expect_same(const std::vector<engine::ReportQuantiles>& got,
                 const std::vector<engine::ReportQuantiles>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t c = 0; c < got.size(); ++c)
    for (std::size_t i = 0; i < got[c].size(); ++i) {
      if (std::isnan(want[c][i])) {
        EXPECT_TRUE(std::isnan(got[c][i])) << "time " << c << " percentile " << i;
      } else {
        EXPECT_EQ(got[c][i], want[c][i])
            << "time " << c << " percentile " << i;  // the same arithmetic: bitwise
      }
    }
}

// A Ma-like population: f in (0, 1), m lognormal; MET = −m ln f / f, rate f/m (signs mark nothing here but
// are allowed, so half are negative), with ties in rate and MET exactly at a reporting time.
TEST(HeldCapacityPercentiles, EqualsAFullSortAtEveryTime) {
  std::mt19937_64 random(20261219);
  std::uniform_real_distribution<double> load(0.05, 0.95);
  std::lognormal_distribution<double> resistance(std::log(1.0), 0.5);
  for (const std::size_t n : {1U, 2U, 7U, 100U, 5001U}) {
    std::vector<double> met(n);
    std::vector<double> rate(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double f = load(random);
      const double m = 60.0 * resistance(random);
      met[k] = -m * std::log(f) / f;
      rate[k] = (k % 2 == 0 ? 1.0 : -1.0) * f / m;
    }
    if (n > 10) {
      rate[3] = rate[4];  // a tie in rate
      met[5] = 60.0;      // exhausted exactly at a reporting time: MET < t is false there, so not yet
    }
    const std::vector<double> times = {0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0, 1e4};
    expect_same(held_capacity_percentiles(met, rate, times), by_full_sort(met, rate, times));
  }
}

TEST(HeldCapacityPercentiles, EveryoneExhaustedIsNaNEverywhereAfter) {
  const std::vector<double> met = {10.0, 20.0, 30.0};
  const std::vector<double> rate = {0.01, 0.02, 0.03};
  const std::vector<double> times = {0.0, 25.0, 40.0, 50.0};
  const auto got = held_capacity_percentiles(met, rate, times);
  expect_same(got, by_full_sort(met, rate, times));
  // At t = 0 nobody is exhausted and HS = 1 for everyone; after 30 s everybody is.
  EXPECT_EQ(got[0][4], 1.0);
  for (const double v : got[2]) EXPECT_TRUE(std::isnan(v));
  for (const double v : got[3]) EXPECT_TRUE(std::isnan(v));
}

}  // namespace
}  // namespace ergopop::studies
