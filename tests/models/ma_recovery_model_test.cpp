// The Ma fatigue-and-recovery model in closed form (Ma et al. 2009 fatigue, Ma et al. 2010 recovery):
// hand calculations of a work-rest cycle, the recovery half-time for the cited R, the cyclic steady state,
// and agreement with the paper's model (fatigue-core's MaFatigueModel) when R = 0.
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "models/fatigue_model.hpp"
#include "models/ma_fatigue.hpp"
#include "models/ma_fatigue_model.hpp"
#include "models/ma_recovery_model.hpp"
#include "models/work_rest_cycle.hpp"

namespace ergopop::models {
namespace {

constexpr double kShoulderResistanceMin = 0.7562;  // the paper's shoulder fatigue resistance, minutes
constexpr double kShoulderDrillingLoad = 0.3047;   // docs/sources.md, "The drilling case"

TEST(MaRecoveryModel, CitedRecoveryRate) {
  EXPECT_DOUBLE_EQ(kMaRecoveryRatePerMin, 2.4);  // Ma et al. 2010, min⁻¹
  EXPECT_EQ(MaRecoveryModel(kShoulderResistanceMin).name(), "ma_recovery");
}

TEST(MaRecoveryModel, OneDrillRestCycleMatchesTheHandCalculation) {
  // Drill 30 s, rest 10 s. Hand: after the work, exp(−0.3047·30 s/(0.7562·60 s)) = exp(−0.201468) = 0.817530;
  // after the rest, 1 − (1 − 0.817530)·exp(−2.4·10/60) = 1 − 0.182470·0.670320 = 0.877687.
  const MaRecoveryModel model(kShoulderResistanceMin);
  const auto history = work_rest_cycles(30.0, kShoulderDrillingLoad, 10.0, 1);
  const std::array times{0.0, 15.0, 30.0, 40.0};
  std::array<double, 4> out{};
  model.capacity(history, times, out);
  EXPECT_DOUBLE_EQ(out[0], 1.0);
  EXPECT_NEAR(out[1], std::exp(-0.100734), 1e-6);
  EXPECT_NEAR(out[2], 0.817530, 1e-6);
  EXPECT_NEAR(out[3], 0.877687, 1e-6);
}

TEST(MaRecoveryModel, RestRecoversTowardsFreshWithTheCitedHalfTime) {
  // dc/dt = R(1 − c): the deficit halves every ln 2 / R = 0.288811 min = 17.3287 s.
  EXPECT_NEAR(ma_recovery::capacity_after_rest(0.5, 17.3287, kMaRecoveryRatePerMin), 0.75, 1e-6);
  const MaRecoveryModel model(kShoulderResistanceMin);
  const std::array history{LoadSegment{120.0, 0.5}, LoadSegment{600.0, 0.0}};
  const std::array times{120.0, 180.0, 720.0};
  std::array<double, 3> out{};
  model.capacity(history, times, out);
  EXPECT_LT(out[0], out[1]);
  EXPECT_NEAR(1.0 - out[1], (1.0 - out[0]) * std::exp(-2.4), 1e-12);  // one minute of rest: e^{−R·1 min}
  EXPECT_NEAR(out[2], 1.0, 1e-9);                                     // ten minutes: fresh again
}

TEST(MaRecoveryModel, ManyCyclesSettleOnTheAnalyticFixedPoint) {
  // c* = (1 − b)/(1 − a b) with a = 0.817530, b = 0.670320: 0.329680/0.451996 = 0.729391 (hand).
  constexpr double kWorkS = 30.0;
  constexpr double kRestS = 10.0;
  const double fixed_point = ma_recovery::cyclic_work_start_capacity(
      kShoulderDrillingLoad, kWorkS, kRestS, kShoulderResistanceMin, kMaRecoveryRatePerMin);
  EXPECT_NEAR(fixed_point, 0.729391, 1e-6);
  const MaRecoveryModel model(kShoulderResistanceMin);
  constexpr std::size_t kCycles = 200;
  const auto history = work_rest_cycles(kWorkS, kShoulderDrillingLoad, kRestS, kCycles);
  const std::array times{(kCycles - 1) * (kWorkS + kRestS), (kCycles - 1) * (kWorkS + kRestS) + kWorkS};
  std::array<double, 2> out{};
  model.capacity(history, times, out);
  EXPECT_NEAR(out[0], fixed_point, 1e-9);
  EXPECT_NEAR(out[1], fixed_point * 0.817530, 1e-6);
  // Its low point 0.5963 stays above the load: with 10 s rests the drilling never exhausts.
  EXPECT_EQ(model.endurance_s(history), kNeverExhausted);
}

TEST(MaRecoveryModel, EnduranceAcrossARestMatchesTheHandCalculation) {
  const MaRecoveryModel model(kShoulderResistanceMin);
  // Sustained: the paper's MET, −ln f/f·m = 176.97 s (eq. 3, models/ma_fatigue.hpp).
  const std::array sustained{LoadSegment{1000.0, kShoulderDrillingLoad}};
  EXPECT_NEAR(model.endurance_s(sustained), ma::met_s(kShoulderDrillingLoad, kShoulderResistanceMin), 1e-9);
  // 150 s work, 10 s rest, work again. Hand: after 150 s, exp(−0.3047·150/45.372) = 0.365189; rest:
  // 1 − 0.634811·0.670320 = 0.574474; then τ = 45.372·ln(0.574474/0.3047)/0.3047 = 94.426 s, ET = 254.426 s.
  const std::array cycled{LoadSegment{150.0, kShoulderDrillingLoad}, LoadSegment{10.0, 0.0},
                          LoadSegment{1000.0, kShoulderDrillingLoad}};
  EXPECT_NEAR(model.endurance_s(cycled), 254.426, 1e-3);
  const std::array too_heavy{LoadSegment{10.0, 1.2}};
  EXPECT_EQ(model.endurance_s(too_heavy), 0.0);
}

TEST(MaRecoveryModel, WithoutRecoveryItIsThePapersModel) {
  // Second implementation: fatigue-core's MaFatigueModel (no recovery: rest keeps the capacity).
  const MaRecoveryModel no_recovery(kShoulderResistanceMin, 0.0);
  const MaFatigueModel ma(kShoulderResistanceMin);
  const std::array history{LoadSegment{40.0, 0.3}, LoadSegment{20.0, 0.0}, LoadSegment{60.0, 0.5},
                           LoadSegment{0.0, 0.9}, LoadSegment{30.0, 0.1}};
  std::vector<double> times;
  for (double t = 0.0; t <= 200.0; t += 7.5) times.push_back(t);
  std::vector<double> expected(times.size());
  std::vector<double> actual(times.size());
  ma.capacity(history, times, expected);
  no_recovery.capacity(history, times, actual);
  for (std::size_t i = 0; i < times.size(); ++i)
    EXPECT_NEAR(actual[i], expected[i], 1e-14) << "t = " << times[i];
  EXPECT_DOUBLE_EQ(no_recovery.endurance_s(history), ma.endurance_s(history));
}

TEST(MaRecoveryModel, BadInputIsRejected) {
  EXPECT_THROW(MaRecoveryModel(0.0), std::invalid_argument);
  EXPECT_THROW(MaRecoveryModel(kShoulderResistanceMin, -1.0), std::invalid_argument);
  EXPECT_THROW(MaRecoveryModel(kShoulderResistanceMin, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  const MaRecoveryModel model(kShoulderResistanceMin);
  const std::array bad{LoadSegment{std::numeric_limits<double>::quiet_NaN(), 0.3}};
  const std::array times{0.0};
  std::array<double, 1> out{};
  EXPECT_THROW(model.capacity(bad, times, out), std::invalid_argument);
  EXPECT_THROW((void)model.endurance_s(bad), std::invalid_argument);
  std::array<double, 2> wrong_size{};
  const std::array good{LoadSegment{1.0, 0.3}};
  EXPECT_THROW(model.capacity(good, times, wrong_size), std::invalid_argument);
  EXPECT_THROW((void)work_rest_cycles(-1.0, 0.3, 10.0, 2), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
