// The radix sort against std::sort (a second algorithm) on data that exercises every key digit: mixed
// signs, zeros of both signs, infinities, subnormals, ties, one magnitude only (skipped passes), and
// the sizes the quantile sketch uses.
#include "engine/radix_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "distributions/normal.hpp"
#include "distributions/worker_stream.hpp"

namespace ergopop::engine {
namespace {

std::vector<double> normal_values(std::size_t n, double mean, double sd, std::uint64_t seed) {
  const distributions::Normal law(mean, sd);
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) {
    distributions::WorkerStream stream(seed, i, 0);
    v.push_back(law.sample(stream));
  }
  return v;
}

void expect_sorted_like_std_sort(std::vector<double> values) {
  std::vector<double> expected = values;
  std::sort(expected.begin(), expected.end());
  std::vector<std::uint64_t> scratch;
  radix_sort(values, scratch);
  ASSERT_EQ(values.size(), expected.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    // Equal as numbers; −0.0 and +0.0 may trade places in std::sort, never in the radix sort.
    ASSERT_EQ(values[i], expected[i]) << i;
    if (i > 0 && values[i] == 0.0 && values[i - 1] == 0.0) {
      EXPECT_FALSE(std::signbit(values[i]) && !std::signbit(values[i - 1])) << "+0.0 before -0.0 at " << i;
    }
  }
}

TEST(RadixSort, MatchesStdSortOnMixedSigns) {
  expect_sorted_like_std_sort(normal_values(8192, 0.0, 1.0, 1));
  expect_sorted_like_std_sort(normal_values(100'003, -3.0, 50.0, 2));
}

TEST(RadixSort, MatchesStdSortOnOneMagnitude) {
  // All in [1, 2): the sign and exponent digits are shared and their passes skipped.
  std::vector<double> v;
  for (int i = 0; i < 5000; ++i) v.push_back(1.0 + std::fmod(i * 0.618033988749895, 1.0));
  expect_sorted_like_std_sort(v);
}

TEST(RadixSort, MatchesStdSortOnSpecialValuesAndTies) {
  std::vector<double> v{0.0,
                        -0.0,
                        HUGE_VAL,
                        -HUGE_VAL,
                        std::numeric_limits<double>::denorm_min(),
                        -std::numeric_limits<double>::denorm_min(),
                        std::numeric_limits<double>::max(),
                        -std::numeric_limits<double>::max(),
                        1.0,
                        1.0,
                        1.0,
                        -1.0,
                        3.5,
                        3.5};
  for (int i = 0; i < 50; ++i) v.push_back(static_cast<double>(i % 7) - 3.0);
  expect_sorted_like_std_sort(v);
  std::vector<double> zeros{0.0, -0.0, 0.0, -0.0};
  std::vector<std::uint64_t> scratch;
  radix_sort(zeros, scratch);
  EXPECT_TRUE(std::signbit(zeros[0]) && std::signbit(zeros[1]));  // −0.0 first
  EXPECT_FALSE(std::signbit(zeros[2]) || std::signbit(zeros[3]));
}

TEST(RadixSort, EmptyAndSingleAreUntouched) {
  std::vector<std::uint64_t> scratch;
  std::vector<double> empty;
  radix_sort(empty, scratch);
  EXPECT_TRUE(empty.empty());
  std::vector<double> one{42.0};
  radix_sort(one, scratch);
  EXPECT_EQ(one[0], 42.0);
}

}  // namespace
}  // namespace ergopop::engine
