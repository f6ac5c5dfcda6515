// CVODE on the Ma model against the closed forms: piecewise-constant work-rest histories against
// MaRecoveryModel, a smooth load against exp(−∫f/m) (models/ma_fatigue.hpp), and the endurances.
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "models/fatigue_model.hpp"
#include "models/ma_fatigue.hpp"
#include "models/ma_ode_model.hpp"
#include "models/ma_recovery_model.hpp"
#include "models/work_rest_cycle.hpp"

#include "tests/support/counting_operator_new.hpp"

namespace ergopop::models {
namespace {

constexpr double kShoulderResistanceMin = 0.7562;  // the paper's shoulder fatigue resistance, minutes
constexpr double kShoulderDrillingLoad = 0.3047;   // docs/sources.md, "The drilling case"
constexpr CvodeTolerances kTight{1e-10, 1e-13};

std::vector<double> time_grid(double end_s, double step_s) {
  std::vector<double> times;
  for (double t = 0.0; t <= end_s + 1e-9; t += step_s) times.push_back(t);
  return times;
}

// f(t) = 0.3 + 0.2 sin(2πt/60): smooth, always working; ∫_0^t f = 0.3t + 0.2·(60/2π)(1 − cos(2πt/60)).
class SinusoidalLoad final : public TimeVaryingLoad {
 public:
  static constexpr double kMean = 0.3;
  static constexpr double kAmplitude = 0.2;
  static constexpr double kPeriodS = 60.0;
  [[nodiscard]] double relative_load(double t_s) const override {
    return kMean + kAmplitude * std::sin(2.0 * std::numbers::pi * t_s / kPeriodS);
  }
  [[nodiscard]] static double integral(double t_s) {
    const double omega = 2.0 * std::numbers::pi / kPeriodS;
    return kMean * t_s + kAmplitude / omega * (1.0 - std::cos(omega * t_s));
  }
};

class ConstantLoad final : public TimeVaryingLoad {
 public:
  explicit ConstantLoad(double f) : f_(f) {}
  [[nodiscard]] double relative_load(double /*t_s*/) const override { return f_; }

 private:
  double f_;
};

TEST(MaOdeModel, WorkRestCyclesMatchTheRecoveryClosedForm) {
  const auto history = work_rest_cycles(30.0, kShoulderDrillingLoad, 10.0, 8);
  const auto times = time_grid(400.0, 0.5);  // runs 80 s past the history: its last (rest) segment continues
  std::vector<double> closed(times.size());
  std::vector<double> integrated(times.size());
  MaRecoveryModel(kShoulderResistanceMin).capacity(history, times, closed);
  MaOdeModel(kShoulderResistanceMin, kMaRecoveryRatePerMin, kTight).capacity(history, times, integrated);
  for (std::size_t i = 0; i < times.size(); ++i) {
    ASSERT_NEAR(integrated[i], closed[i], 1e-8) << "t = " << times[i];
  }
}

TEST(MaOdeModel, WithoutRecoveryPiecewiseLoadsMatchThePapersClosedForm) {
  // R = 0: c(t) = exp(−∫f/m) (ma::capacity_after) for any history, rest included.
  const std::array history{LoadSegment{45.0, 0.2}, LoadSegment{15.0, 0.0}, LoadSegment{30.0, 0.7},
                           LoadSegment{60.0, 0.05}};
  const std::array times{0.0, 45.0, 52.0, 60.0, 75.0, 90.0, 150.0};
  const std::array integrals{0.0, 9.0, 9.0, 9.0, 19.5, 30.0, 33.0};  // ∫f dt by hand, s
  std::array<double, times.size()> out{};
  MaOdeModel(kShoulderResistanceMin, 0.0, kTight).capacity(history, times, out);
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_NEAR(out[i], ma::capacity_after(integrals[i], kShoulderResistanceMin), 1e-9) << "t = " << times[i];
  }
}

TEST(MaOdeModel, SmoothLoadMatchesExpOfMinusTheLoadIntegral) {
  const SinusoidalLoad load;
  const auto times = time_grid(300.0, 2.5);
  std::vector<double> out(times.size());
  MaOdeModel(kShoulderResistanceMin, kMaRecoveryRatePerMin, kTight).capacity(load, times, out);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double expected = ma::capacity_after(SinusoidalLoad::integral(times[i]), kShoulderResistanceMin);
    ASSERT_NEAR(out[i], expected, 1e-7 * expected) << "t = " << times[i];  // global error of rtol 1e-10
  }
}

TEST(MaOdeModel, EndurancesMatchTheClosedForms) {
  const MaOdeModel model(kShoulderResistanceMin, kMaRecoveryRatePerMin, kTight);
  // Sustained: the paper's MET, eq. 3 (176.97 s).
  const double met = ma::met_s(kShoulderDrillingLoad, kShoulderResistanceMin);
  const std::array sustained{LoadSegment{1000.0, kShoulderDrillingLoad}};
  EXPECT_NEAR(model.endurance_s(sustained), met, 1e-6);
  EXPECT_NEAR(model.endurance_s(ConstantLoad(kShoulderDrillingLoad), 1000.0), met, 1e-6);
  // Across a rest: the hand-calculated 254.426 s of the recovery closed form (ma_recovery_model_test).
  const std::array cycled{LoadSegment{150.0, kShoulderDrillingLoad}, LoadSegment{10.0, 0.0},
                          LoadSegment{1000.0, kShoulderDrillingLoad}};
  EXPECT_NEAR(model.endurance_s(cycled), MaRecoveryModel(kShoulderResistanceMin).endurance_s(cycled), 1e-6);
  EXPECT_EQ(model.endurance_s(ConstantLoad(0.05), 60.0), kNeverExhausted);
}

TEST(MaOdeModel, SmoothLoadEnduranceMatchesBisectionOnTheClosedForm) {
  // Second algorithm: bisection for exp(−∫f/m) = f(t) on the closed form, first crossing after 100 s.
  const SinusoidalLoad load;
  const auto gap = [&](double t) {
    return ma::capacity_after(SinusoidalLoad::integral(t), kShoulderResistanceMin) - load.relative_load(t);
  };
  double lo = 0.0;  // scan for the first sign change, then bisect
  while (gap(lo + 1.0) > 0.0) lo += 1.0;
  double hi = lo + 1.0;
  for (int i = 0; i < 60; ++i) (gap(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
  const double endurance =
      MaOdeModel(kShoulderResistanceMin, kMaRecoveryRatePerMin, kTight).endurance_s(load, 1000.0);
  EXPECT_NEAR(endurance, lo, 1e-5);
  EXPECT_GT(endurance, 100.0);
}

TEST(MaOdeModel, CapacityAllocatesNothingWhateverTheHistoryLength) {
  const MaOdeModel model(kShoulderResistanceMin);
  const auto ten_minutes = work_rest_cycles(30.0, kShoulderDrillingLoad, 10.0, 15);
  const auto ten_hours = work_rest_cycles(30.0, kShoulderDrillingLoad, 10.0, 900);
  const std::array times_short{0.0, 300.0, 600.0};
  const std::array times_long{0.0, 18000.0, 36000.0};
  std::array<double, 3> out{};
  model.capacity(ten_minutes, times_short, out);  // warm up
  long before = g_allocations.load();
  model.capacity(ten_minutes, times_short, out);
  EXPECT_EQ(g_allocations.load() - before, 0);
  before = g_allocations.load();
  model.capacity(ten_hours, times_long, out);
  EXPECT_EQ(g_allocations.load() - before, 0);
  // With 10 s rests the shoulder settles on the cyclic fixed point (ma_recovery_model_test): 0.5963 to
  // 0.7294.
  EXPECT_GT(out[2], 0.59);
}

TEST(MaOdeModel, BadInputIsRejected) {
  EXPECT_THROW(MaOdeModel(-1.0), std::invalid_argument);
  const MaOdeModel model(kShoulderResistanceMin);
  EXPECT_EQ(model.name(), "ma_ode");
  const ConstantLoad negative(-0.2);
  const std::array times{0.0, 10.0};
  std::array<double, 2> out{};
  // The load's own error comes through CVODE unchanged.
  EXPECT_THROW(model.capacity(negative, times, out), std::invalid_argument);
  EXPECT_THROW((void)model.endurance_s(ConstantLoad(0.3), -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
