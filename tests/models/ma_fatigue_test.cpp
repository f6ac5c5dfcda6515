// Closed forms of the Ma model (models/ma_fatigue.hpp): eq. 2-3 of Ma, Chablat, Bennis et al.,
// their edge cases, and their agreement with one another.
#include "models/ma_fatigue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ergopop::models::ma {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(MaMet, HandCalculationAtHalfLoad) {
  // Hand calculation: f = 0.5, m = 1 min → MET = -ln(0.5)/0.5 min = 1.386294 min = 83.1777 s.
  EXPECT_NEAR(met_s(0.5, 1.0), 83.1777, 1e-4);
}

TEST(MaMet, ScalesLinearlyWithFatigueResistance) {
  // Analytic identity: MET ∝ m at fixed f (eq. 3, k = 1/m).
  EXPECT_NEAR(met_s(0.3, 2.5) / met_s(0.3, 1.0), 2.5, 1e-12);
}

TEST(MaMet, LoadAtOrAboveMvcCannotBeHeld) {
  EXPECT_EQ(met_s(1.0, 0.7562), 0.0);
  EXPECT_EQ(met_s(1.7, 0.7562), 0.0);
}

TEST(MaMet, VanishingLoadGivesInfinityNotNan) {
  EXPECT_EQ(met_s(0.0, 0.7562), kInf);
  // -ln(f)/f overflows double for f below ~1e-306: still +inf, never NaN.
  EXPECT_EQ(met_s(std::numeric_limits<double>::denorm_min(), 0.7562), kInf);
  EXPECT_EQ(met_s(1e-308, 0.7562), kInf);
  // A small but representable MET stays finite and grows as f shrinks.
  const double small = met_s(1e-300, 0.7562);
  EXPECT_TRUE(std::isfinite(small));
  EXPECT_GT(small, met_s(1e-200, 0.7562));
}

TEST(MaMet, RejectsNonFiniteOrNegativeInput) {
  EXPECT_THROW((void)met_s(kNan, 1.0), std::invalid_argument);
  EXPECT_THROW((void)met_s(-0.1, 1.0), std::invalid_argument);
  EXPECT_THROW((void)met_s(0.3, kNan), std::invalid_argument);
  EXPECT_THROW((void)met_s(0.3, 0.0), std::invalid_argument);
  EXPECT_THROW((void)met_s(0.3, -1.0), std::invalid_argument);
}

TEST(MaCapacity, AtMetCapacityEqualsLoad) {
  // Eq. 2 = eq. 3: holding f for MET leaves exactly F_cem = F_load.
  for (const double f : {0.05, 0.3047, 0.6, 0.95}) {
    const double met = met_s(f, 0.8609);
    EXPECT_NEAR(capacity_after(f * met, 0.8609), f, 1e-12) << "f = " << f;
  }
}

TEST(MaCapacity, ReductionIsOneMinusCapacity) {
  EXPECT_NEAR(reduction_after(0.3047, 180.0, 0.7562), 1.0 - capacity_after(0.3047 * 180.0, 0.7562), 1e-15);
  EXPECT_EQ(reduction_after(0.0, 1e6, 0.7562), 0.0);
}

// f = +∞ is a worker whose strength percentile is floored at 0 (models/joint_strength.hpp): like any f ≥ 1
// the load cannot be held (MET 0, eq. 3's f ≥ 1 branch) and the capacity is gone at once, even at t = 0,
// where f·t would be ∞·0 = NaN.
TEST(MaCapacity, NoStrengthCannotHoldTheLoad) {
  EXPECT_EQ(met_s(kInf, 1.0), 0.0);
  EXPECT_EQ(reduction_after(kInf, 180.0, 0.7562), 1.0);
  EXPECT_EQ(reduction_after(kInf, 0.0, 0.7562), 1.0);
}

TEST(MaCapacity, RejectsBadInput) {
  EXPECT_THROW((void)capacity_after(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW((void)capacity_after(kNan, 1.0), std::invalid_argument);
  EXPECT_THROW((void)capacity_after(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)reduction_after(0.3, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW((void)reduction_after(kNan, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW((void)reduction_after(0.3, kInf, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models::ma
