// The eight-lane Φ⁻¹ (vector and portable routes) against the function it must equal bit for bit,
// the scalar AS 241 of distributions/inverse_normal_cdf.hpp, on batches that mix the central branch
// with both tails, the extreme uniforms WorkerStream can produce, and NaN.
#include "distributions/inverse_normal_cdf_lanes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "distributions/inverse_normal_cdf.hpp"

namespace ergopop::distributions {
namespace {

using LanesFunction = void (*)(std::span<const double>, std::span<double>) noexcept;

// Probabilities spread over (0, 1) with extra weight in the tails, in an order that puts central and
// tail values in the same batch.
std::vector<double> probe_probabilities() {
  std::vector<double> p;
  const double smallest = std::ldexp(1.0, -33);  // WorkerStream's extreme uniforms are 2^-33, 1 - 2^-33
  for (double x : {smallest, 1.0 - smallest, 0.075, 0.925, 0.0749999999, 0.9250000001, 0.5, 1e-300,
                   std::exp(-25.0), std::exp(-25.0001), 0.02425, 0.97575})
    p.push_back(x);
  for (int i = 1; i < 4000; ++i) {
    const double u = static_cast<double>(i) / 4000.0;
    p.push_back(u);
    p.push_back(std::pow(u, 9.0));
    p.push_back(1.0 - std::pow(u, 7.0));
  }
  return p;
}

void expect_equals_scalar(LanesFunction lanes_function) {
  const std::vector<double> p = probe_probabilities();
  // Whole, in calls of every length from 1 to 70 (partial registers, several passes of 64 values).
  std::vector<std::size_t> lengths{p.size()};
  for (std::size_t n = 1; n <= 70; ++n) lengths.push_back(n);
  for (std::size_t length : lengths) {
    std::vector<double> z(p.size());
    for (std::size_t first = 0; first < p.size(); first += length) {
      const std::size_t n = std::min(length, p.size() - first);
      lanes_function(std::span<const double>(&p[first], n), std::span<double>(&z[first], n));
    }
    for (std::size_t i = 0; i < p.size(); ++i)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(z[i]), std::bit_cast<std::uint64_t>(inverse_normal_cdf(p[i])))
          << "p = " << p[i] << ", calls of " << length;
  }
}

TEST(InverseNormalCdfLanes, EqualsScalarBitForBit) {
  expect_equals_scalar(inverse_normal_cdf_lanes);
  expect_equals_scalar(inverse_normal_cdf_lanes_portable);
}

TEST(InverseNormalCdfLanes, KnownQuantilesAndNaN) {
  // Φ⁻¹(0.975) = 1.959963984540054 and Φ⁻¹(0.5) = 0 (standard tables); 0.975 is in the tail branch,
  // 0.6 in the central one next to it: Φ⁻¹(0.6) = 0.2533471031357997.
  const std::vector<double> in{0.975, 0.6, 0.5, std::numeric_limits<double>::quiet_NaN(),
                               0.025, 0.4, 0.9, 0.1};
  std::vector<double> out(in.size());
  inverse_normal_cdf_lanes(in, out);
  EXPECT_NEAR(out[0], 1.959963984540054, 1e-15);
  EXPECT_NEAR(out[1], 0.2533471031357997, 1e-15);
  EXPECT_EQ(out[2], 0.0);
  EXPECT_TRUE(std::isnan(out[3]));
  EXPECT_NEAR(out[4], -1.959963984540054, 1e-15);
  EXPECT_NEAR(out[5], -0.2533471031357997, 1e-15);
}

}  // namespace
}  // namespace ergopop::distributions
