// Mean and SD of the clamped strength law (models/strength_moments.hpp), against a second route: Simpson's
// rule over the normal density of the clamped variable, and hand values.
#include "models/strength_moments.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ergopop::models {
namespace {

// E[Y] and E[Y²] of Y = min(cap, max(0, X)), X ~ N(mu, sigma), by Simpson's rule over ±12 σ.
StrengthMoments by_quadrature(double mu, double sigma, double cap) {
  constexpr int kIntervals = 200000;
  const double lo = mu - 12.0 * sigma;
  const double h = 24.0 * sigma / kIntervals;
  double m1 = 0.0;
  double m2 = 0.0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double x = lo + i * h;
    const double weight = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double density = std::exp(-0.5 * ((x - mu) / sigma) * ((x - mu) / sigma)) /
                           (sigma * std::sqrt(2.0 * std::numbers::pi));
    const double y = std::min(cap, std::max(0.0, x));
    m1 += weight * density * y;
    m2 += weight * density * y * y;
  }
  m1 *= h / 3.0;
  m2 *= h / 3.0;
  return {m1, std::sqrt(m2 - m1 * m1)};
}

TEST(ClampedStrengthMoments, AgreeWithQuadrature) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (const StrengthEstimate& e :
       {StrengthEstimate{100.0, 20.0, kInf}, StrengthEstimate{10.0, 20.0, kInf},
        StrengthEstimate{-328.98, 150.0, kInf}, StrengthEstimate{300.0, 60.0, 320.0},
        StrengthEstimate{400.0, 60.0, 320.0}, StrengthEstimate{5.0, 40.0, 30.0}}) {
    const StrengthMoments closed = clamped_strength_moments(e);
    const double cap = std::isfinite(e.cap_nm) ? e.cap_nm : 1e300;
    const StrengthMoments numeric = by_quadrature(e.mean_nm, e.sd_nm, cap);
    EXPECT_NEAR(closed.mean_nm, numeric.mean_nm, 1e-7 * (1.0 + numeric.mean_nm)) << e.mean_nm;
    EXPECT_NEAR(closed.sd_nm, numeric.sd_nm, 1e-6 * (1.0 + numeric.sd_nm)) << e.mean_nm;
  }
}

TEST(ClampedStrengthMoments, HandValues) {
  // Floored only, μ = 0: E[max(0, X)] = σ·φ(0) = σ/√(2π); E[Y²] = σ²/2, so SD = σ·√(1/2 − 1/(2π)).
  const StrengthMoments half = clamped_strength_moments({0.0, 10.0});
  EXPECT_NEAR(half.mean_nm, 10.0 / std::sqrt(2.0 * std::numbers::pi), 1e-12);
  EXPECT_NEAR(half.sd_nm, 10.0 * std::sqrt(0.5 - 0.5 / std::numbers::pi), 1e-12);
  // Far inside the bounds: the normal law's own mean and SD.
  const StrengthMoments inside = clamped_strength_moments({200.0, 20.0, 1000.0});
  EXPECT_NEAR(inside.mean_nm, 200.0, 1e-9);
  EXPECT_NEAR(inside.sd_nm, 20.0, 1e-9);
  // Far above the cap: the cap, SD 0; no spread: the clamped point.
  const StrengthMoments above = clamped_strength_moments({2000.0, 20.0, 320.0});
  EXPECT_NEAR(above.mean_nm, 320.0, 1e-9);
  EXPECT_NEAR(above.sd_nm, 0.0, 1e-6);
  EXPECT_EQ(clamped_strength_moments({-5.0, 0.0}).mean_nm, 0.0);
  EXPECT_EQ(clamped_strength_moments({500.0, 0.0, 320.0}).mean_nm, 320.0);
}

}  // namespace
}  // namespace ergopop::models
