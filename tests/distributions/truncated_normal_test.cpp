// TruncatedNormal against the analytic moments of the truncated normal law,
//   mean = μ + σ(φ(α) − φ(β))/Z,  var = σ²[1 + (αφ(α) − βφ(β))/Z − ((φ(α) − φ(β))/Z)²],
// Z = Φ(β) − Φ(α) (e.g. Johnson, Kotz & Balakrishnan, Continuous Univariate Distributions, vol. 1,
// ch. 13), with Boost.Math for φ and Φ, and a KS test against its CDF.
#include "distributions/truncated_normal.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <boost/math/distributions/normal.hpp>

namespace ergopop::distributions {
namespace {

const boost::math::normal_distribution<double> kStandardNormal;

double pdf(double z) { return std::isfinite(z) ? boost::math::pdf(kStandardNormal, z) : 0.0; }
double cdf(double z) { return std::isfinite(z) ? boost::math::cdf(kStandardNormal, z) : (z > 0 ? 1.0 : 0.0); }
// Upper tail Q(z) = 1 − Φ(z), computed directly (Boost's complement) so far-tail masses keep precision.
double upper_tail(double z) {
  return std::isfinite(z) ? boost::math::cdf(boost::math::complement(kStandardNormal, z))
                          : (z > 0 ? 0.0 : 1.0);
}
// Probability of [alpha, z] under N(0, 1), by whichever tail keeps precision.
double interval_probability(double alpha, double z) {
  return alpha > 0.0 ? upper_tail(alpha) - upper_tail(z) : cdf(z) - cdf(alpha);
}
double z_phi(double z) { return std::isfinite(z) ? z * pdf(z) : 0.0; }  // zφ(z) → 0 at ±∞

struct Moments {
  double mean;
  double variance;
};

Moments analytic_moments(double mu, double sigma, double lower, double upper) {
  const double alpha = (lower - mu) / sigma, beta = (upper - mu) / sigma;
  const double mass = interval_probability(alpha, beta);
  const double ratio = (pdf(alpha) - pdf(beta)) / mass;
  return {mu + sigma * ratio, sigma * sigma * (1.0 + (z_phi(alpha) - z_phi(beta)) / mass - ratio * ratio)};
}

// Samples `count` workers' first draws; checks range, moments (5 SE) and KS at the 0.1 % level.
void expect_matches_law(const TruncatedNormal& law, int count) {
  const Moments expected = analytic_moments(law.mean(), law.sd(), law.lower(), law.upper());
  std::vector<double> x(static_cast<std::size_t>(count));
  double sum = 0.0;
  for (int i = 0; i < count; ++i) {
    WorkerStream stream(77, static_cast<std::uint64_t>(i), 2);
    x[static_cast<std::size_t>(i)] = law.sample(stream);
    sum += x[static_cast<std::size_t>(i)];
    ASSERT_GE(x[static_cast<std::size_t>(i)], law.lower());
    ASSERT_LE(x[static_cast<std::size_t>(i)], law.upper());
  }
  const double n = count, mean = sum / n;
  double squares = 0.0;
  for (double v : x) squares += (v - mean) * (v - mean);
  EXPECT_NEAR(mean, expected.mean, 5.0 * std::sqrt(expected.variance / n));
  // SE of the variance, bounded using the fourth moment of the parent normal scaled to the law (3σ⁴).
  EXPECT_NEAR(squares / (n - 1.0), expected.variance, 5.0 * expected.variance * std::sqrt(2.0 / n) * 2.0);

  std::sort(x.begin(), x.end());
  const double alpha = (law.lower() - law.mean()) / law.sd();
  double distance = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = interval_probability(alpha, (x[i] - law.mean()) / law.sd()) / law.mass();
    distance = std::max({distance, (i + 1.0) / n - f, f - i / n});
  }
  EXPECT_LT(distance, 1.949 / std::sqrt(n));  // Kolmogorov 0.1 % critical value
}

TEST(TruncatedNormal, HipBackFatigueResistanceStaysPositive) {
  // Paper, hip/back group: m = 1.9701 ± 1.1476 min, which an untruncated normal puts 4 % below zero:
  // Φ(−1.9701/1.1476) = Φ(−1.71671) = 0.0430 (normal table).
  const TruncatedNormal law(1.9701, 1.1476, 0.0, TruncatedNormal::kUnbounded);
  EXPECT_NEAR(1.0 - law.mass(), 0.0430, 0.0001);
  expect_matches_law(law, 400'000);
}

TEST(TruncatedNormal, TwoSidedInterval) { expect_matches_law(TruncatedNormal(0.0, 1.0, -1.0, 2.0), 400'000); }

TEST(TruncatedNormal, FarUpperTailUsesTheMirroredInterval) {
  // [3, 5] and [8, ∞) of N(0, 1): Z = 1.35e-3 and 6.2e-16, the latter lost entirely if computed as
  // Φ(∞) − Φ(8) in double precision.
  expect_matches_law(TruncatedNormal(0.0, 1.0, 3.0, 5.0), 200'000);
  const TruncatedNormal far(0.0, 1.0, 8.0, TruncatedNormal::kUnbounded);
  EXPECT_NEAR(far.mass(), 6.22096057427178e-16, 1e-26);  // Φ(−8), normal table
  expect_matches_law(far, 200'000);
}

TEST(TruncatedNormal, QuantileEndsAreTheBoundsAndMedianSplitsTheMass) {
  const TruncatedNormal law(1.9701, 1.1476, 0.0, 5.0);
  EXPECT_NEAR(law.quantile(1e-12), 0.0, 1e-9);
  EXPECT_NEAR(law.quantile(1.0 - 1e-12), 5.0, 1e-9);
  const double alpha = -1.9701 / 1.1476, beta = (5.0 - 1.9701) / 1.1476;
  const double median_cdf = 0.5 * (cdf(alpha) + cdf(beta));
  EXPECT_NEAR(cdf((law.quantile(0.5) - 1.9701) / 1.1476), median_cdf, 1e-14);
}

TEST(TruncatedNormal, RejectsInvalidParameters) {
  EXPECT_THROW(TruncatedNormal(0.0, 1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(TruncatedNormal(0.0, 1.0, 2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(TruncatedNormal(0.0, 0.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(TruncatedNormal(0.0, 1.0, std::nan(""), 1.0), std::invalid_argument);
  // Φ(−40) ≈ 3.7e-350 underflows: no mass to sample from.
  EXPECT_THROW(TruncatedNormal(0.0, 1.0, 40.0, TruncatedNormal::kUnbounded), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::distributions
