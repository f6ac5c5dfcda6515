// The three-compartment controller model (Xia & Frey-Law 2008) with Frey-Law et al. 2012's F and R and
// Looft et al. 2018's rest multiplier: closed-form endurance against the CVODE integration, the invariants
// (sum 1, no overshoot, none negative), recovery during rest, and fixed memory whatever the history length.
#include <malloc.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "models/fatigue_model.hpp"
#include "models/three_compartment_model.hpp"
#include "models/three_compartment_parameters.hpp"
#include "models/work_rest_cycle.hpp"

#include "tests/support/counting_operator_new.hpp"

namespace ergopop::models {
namespace {

// The drilling loads derived from the paper's MET table (mean-strength worker; docs/sources.md, "The
// drilling case").
constexpr double kShoulderDrillingLoad = 0.3047;
constexpr double kElbowDrillingLoad = 0.0984;

// Tight integration for the comparisons with exact solutions.
constexpr CvodeTolerances kTight{1e-9, 1e-12};
// A compartment decaying to 0 may dip below it by about the absolute tolerance (CvodeTolerances).
constexpr double kNegativeFloor = -10 * CvodeTolerances{}.absolute;

ThreeCompartmentParameters shoulder() {
  return three_compartment_parameters(ThreeCompartmentRegion::shoulder);
}
ThreeCompartmentParameters elbow() { return three_compartment_parameters(ThreeCompartmentRegion::elbow); }

std::vector<double> time_grid(double end_s, double step_s) {
  std::vector<double> times;
  for (double t = 0.0; t <= end_s + 1e-9; t += step_s) times.push_back(t);
  return times;
}

TEST(ThreeCompartmentParameters, TableHoldsThePublishedValues) {
  // Frey-Law, Looft & Heitsman 2012, Table 1 (s⁻¹).
  EXPECT_DOUBLE_EQ(shoulder().fatigue_rate_per_s, 0.01820);
  EXPECT_DOUBLE_EQ(shoulder().recovery_rate_per_s, 0.00168);
  EXPECT_DOUBLE_EQ(elbow().fatigue_rate_per_s, 0.00912);
  EXPECT_DOUBLE_EQ(elbow().recovery_rate_per_s, 0.00094);
  const auto ankle = three_compartment_parameters(ThreeCompartmentRegion::ankle);
  EXPECT_DOUBLE_EQ(ankle.fatigue_rate_per_s, 0.00589);
  EXPECT_DOUBLE_EQ(ankle.recovery_rate_per_s, 0.00058);
  // Looft, Herkert & Frey-Law 2018: r = 15, hand/grip 30.
  EXPECT_DOUBLE_EQ(shoulder().rest_recovery_multiplier, 15.0);
  EXPECT_DOUBLE_EQ(three_compartment_parameters(ThreeCompartmentRegion::hand_grip).rest_recovery_multiplier,
                   30.0);
  EXPECT_EQ(three_compartment_region("trunk"), ThreeCompartmentRegion::trunk);
  EXPECT_THROW((void)three_compartment_region("wrist"), std::invalid_argument);
}

TEST(ThreeCompartmentClosedForm, DrillingLoadsGiveTheDerivedEndurances) {
  // Hand calculation, shoulder: x = R(1−TL)/(F·TL) = 0.00168·0.6953/(0.0182·0.3047) = 0.210638,
  // ET = −ln(1 − x)/R = 0.236530/0.00168 = 140.79 s (docs/sources.md, "Three-compartment model": 140.8 s).
  EXPECT_NEAR(three_compartment_sustained_endurance_s(shoulder(), kShoulderDrillingLoad), 140.79, 0.01);
  // Elbow: x = 0.00094·0.9016/(0.00912·0.0984) = 0.944391, ET = 2.88943/0.00094 = 3073.8 s
  // (docs/sources.md: 3074 s).
  EXPECT_NEAR(three_compartment_sustained_endurance_s(elbow(), kElbowDrillingLoad), 3073.8, 0.1);
  // Threshold R/(F+R) = 0.00094/0.01006 = 0.093439 for the elbow: below it the load is sustainable.
  EXPECT_EQ(three_compartment_sustained_endurance_s(elbow(), 0.0934), kNeverExhausted);
  EXPECT_LT(three_compartment_sustained_endurance_s(elbow(), 0.0935), kNeverExhausted);
  EXPECT_EQ(three_compartment_sustained_endurance_s(elbow(), 1.0), 0.0);
}

TEST(ThreeCompartmentModel, CvodeEnduranceMatchesTheExactFiniteGainClosedForm) {
  // The finite-gain form is exact for the 3CC equations until failure (derivation in the header), so the
  // integration must agree to its tolerance: 1e-6 relative.
  for (const auto& [parameters, load] :
       {std::pair{shoulder(), kShoulderDrillingLoad}, std::pair{elbow(), kElbowDrillingLoad},
        std::pair{shoulder(), 0.6}, std::pair{elbow(), 0.3}}) {
    const ThreeCompartmentModel model(parameters, ThreeCompartmentModel::Variant::original, kTight);
    const std::array history{LoadSegment{20000.0, load}};
    const double expected = three_compartment_sustained_endurance_finite_gain_s(parameters, load);
    EXPECT_NEAR(model.endurance_s(history), expected, 1e-6 * expected) << "load " << load;
  }
}

TEST(ThreeCompartmentModel, CvodeEnduranceApproachesThePaperClosedForm) {
  // With L_D = L_R = 10 s⁻¹ the integration lags the ideal-gain closed form by ~F/L_D: shoulder 141.18 s vs
  // 140.79 s (0.3 %), elbow 3090.5 s vs 3073.8 s (0.5 %, near its threshold the sensitivity is high).
  const std::array shoulder_task{LoadSegment{1000.0, kShoulderDrillingLoad}};
  const std::array elbow_task{LoadSegment{10000.0, kElbowDrillingLoad}};
  EXPECT_NEAR(ThreeCompartmentModel(shoulder()).endurance_s(shoulder_task), 140.79, 0.005 * 140.79);
  EXPECT_NEAR(ThreeCompartmentModel(elbow()).endurance_s(elbow_task), 3073.8, 0.01 * 3073.8);
  // Second route: with gains 1000 s⁻¹ the controller is nearly ideal and the closed form holds to 1e-4.
  ThreeCompartmentParameters stiff = shoulder();
  stiff.development_gain_per_s = stiff.relaxation_gain_per_s = 1000.0;
  const double ideal = three_compartment_sustained_endurance_s(stiff, kShoulderDrillingLoad);
  EXPECT_NEAR(ThreeCompartmentModel(stiff).endurance_s(shoulder_task), ideal, 1e-4 * ideal);
}

TEST(ThreeCompartmentModel, LoadBelowThresholdIsNeverExhaustedInTenHours) {
  const std::array history{LoadSegment{36000.0, 0.09}};  // elbow threshold 0.0934
  EXPECT_EQ(ThreeCompartmentModel(elbow()).endurance_s(history), kNeverExhausted);
}

TEST(ThreeCompartmentModel, CompartmentsSumToOneAndNeverOvershootAcrossWorkRestCycles) {
  // Drill 30 s at the shoulder load, rest 10 s, for 10 minutes, 3CC-r; outputs every 0.05 s.
  constexpr double kWorkS = 30.0;
  constexpr double kCycleS = 40.0;
  const auto history = work_rest_cycles(kWorkS, kShoulderDrillingLoad, kCycleS - kWorkS, 15);
  const auto times = time_grid(600.0, 0.05);
  std::vector<CompartmentState> states(times.size());
  const ThreeCompartmentModel model(shoulder(), ThreeCompartmentModel::Variant::rest_multiplier);
  model.compartments(history, times, states);
  double previous_active = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const CompartmentState& s = states[i];
    // Exact Newton corrections keep the sum to round-off, whatever the tolerance.
    ASSERT_NEAR(s.active + s.resting + s.fatigued, 1.0, 1e-12) << "t = " << times[i];
    ASSERT_GE(s.active, kNegativeFloor) << "t = " << times[i];
    ASSERT_GE(s.resting, kNegativeFloor) << "t = " << times[i];
    ASSERT_GE(s.fatigued, kNegativeFloor) << "t = " << times[i];
    const double phase_s = std::fmod(times[i], kCycleS);
    const bool working = phase_s > 0.0 && phase_s < kWorkS;
    if (working) {
      ASSERT_LE(s.active, kShoulderDrillingLoad + 1e-6) << "overshoot at t = " << times[i];
    } else if (phase_s > kWorkS) {
      // Rest: M_A relaxes monotonically from the target towards 0 (no ringing).
      ASSERT_LE(s.active, previous_active + CvodeTolerances{}.absolute) << "t = " << times[i];
    }
    previous_active = s.active;
  }
  // The task is sustained here: M_A tracks the target at the end of the last work phase.
  const std::size_t end_of_work = static_cast<std::size_t>(std::lround((560.0 + kWorkS - 0.05) / 0.05));
  EXPECT_NEAR(states[end_of_work].active, kShoulderDrillingLoad, 0.002);
}

TEST(ThreeCompartmentModel, RestRecoversAtRTimesRAsTheExactRestSolutionSays) {
  // After 60 s of work, 60 s of rest (TL = 0). In rest M_A ≥ TL, so C = −L_R·M_A and exactly
  //   M_A = A0·e^{−bt}, b = L_R + F;   M_F = M_F0·e^{−R't} + F·A0·(e^{−R't} − e^{−bt})/(b − R'),
  // with R' = R·r for 3CC-r and R for 3CC. Hand numbers: R·r·60 = 1.512 (e^{−1.512} = 0.2205), R·60 = 0.1008.
  const std::array history{LoadSegment{60.0, 0.5}, LoadSegment{60.0, 0.0}};
  const std::array times{60.0, 120.0};
  for (const auto variant :
       {ThreeCompartmentModel::Variant::original, ThreeCompartmentModel::Variant::rest_multiplier}) {
    const ThreeCompartmentModel model(shoulder(), variant, kTight);
    std::array<CompartmentState, 2> states{};
    model.compartments(history, times, states);
    const double f = shoulder().fatigue_rate_per_s;
    const double r_eff = shoulder().recovery_rate_per_s *
                         (variant == ThreeCompartmentModel::Variant::rest_multiplier ? 15.0 : 1.0);
    const double b = shoulder().relaxation_gain_per_s + f;
    constexpr double kRestS = 60.0;
    const double a0 = states[0].active;
    const double expected_fatigued =
        states[0].fatigued * std::exp(-r_eff * kRestS) +
        f * a0 * (std::exp(-r_eff * kRestS) - std::exp(-b * kRestS)) / (b - r_eff);
    EXPECT_NEAR(states[1].fatigued, expected_fatigued, 1e-7);
    EXPECT_NEAR(states[1].active, a0 * std::exp(-b * kRestS), 1e-9);
  }
  // And 3CC-r recovers more: capacity after the rest is higher.
  std::array<double, 2> plain{};
  std::array<double, 2> with_r{};
  ThreeCompartmentModel(shoulder()).capacity(history, times, plain);
  ThreeCompartmentModel(shoulder(), ThreeCompartmentModel::Variant::rest_multiplier)
      .capacity(history, times, with_r);
  EXPECT_DOUBLE_EQ(plain[0], with_r[0]);  // identical until the rest starts
  EXPECT_GT(with_r[1], plain[1] + 0.05);
}

TEST(ThreeCompartmentModel, JacobianMatchesFiniteDifferencesInEveryControllerBranch) {
  ThreeCompartmentDynamics dynamics(shoulder(), false);
  dynamics.set_target_load(0.4);
  // Branch 1 (M_A < TL, enough resting), branch 2 (M_A < TL, too few resting), branch 3 (M_A > TL).
  for (const std::array<double, 3> y :
       {std::array{0.2, 0.7, 0.1}, std::array{0.2, 0.1, 0.7}, std::array{0.5, 0.3, 0.2}}) {
    std::array<double, 9> jacobian{};
    dynamics.jacobian(0.0, y, jacobian);
    constexpr double kH = 1e-7;
    for (std::size_t col = 0; col < 3; ++col) {
      std::array<double, 3> plus = y;
      std::array<double, 3> minus = y;
      plus[col] += kH;
      minus[col] -= kH;
      std::array<double, 3> f_plus{};
      std::array<double, 3> f_minus{};
      dynamics.rhs(0.0, plus, f_plus);
      dynamics.rhs(0.0, minus, f_minus);
      for (std::size_t row = 0; row < 3; ++row) {
        EXPECT_NEAR(jacobian[col * 3 + row], (f_plus[row] - f_minus[row]) / (2 * kH), 1e-6)
            << "row " << row << " col " << col;
      }
    }
  }
}

TEST(ThreeCompartmentModel, MemoryIsFixedWhateverTheHistoryLength) {
  const ThreeCompartmentModel model(shoulder(), ThreeCompartmentModel::Variant::rest_multiplier);
  EXPECT_EQ(ThreeCompartmentModel::kStateSize, 3u);
  const auto ten_minutes = work_rest_cycles(30.0, kShoulderDrillingLoad, 10.0, 15);
  const auto ten_hours = work_rest_cycles(30.0, kShoulderDrillingLoad, 10.0, 900);
  const std::array times_short{0.0, 300.0, 600.0};
  const std::array times_long{0.0, 18000.0, 36000.0};
  std::array<double, 3> out{};
  model.capacity(ten_minutes, times_short, out);  // warm up: anything CVODE sets up lazily
  for (const auto& [history, times] :
       {std::pair{std::span<const LoadSegment>(ten_minutes), std::span<const double>(times_short)},
        std::pair{std::span<const LoadSegment>(ten_hours), std::span<const double>(times_long)}}) {
    const long allocations_before = g_allocations.load();
    const std::size_t heap_before = mallinfo2().uordblks;
    model.capacity(history, times, out);
    EXPECT_EQ(g_allocations.load() - allocations_before, 0) << "operator new during capacity()";
    EXPECT_EQ(mallinfo2().uordblks, heap_before) << "malloc'd bytes changed during capacity()";
    EXPECT_GT(out[2], 0.0);
  }
}

TEST(ThreeCompartmentModel, EdgeCasesAndBadInput) {
  const ThreeCompartmentModel model(shoulder());
  EXPECT_EQ(model.name(), "three_compartment");
  EXPECT_EQ(ThreeCompartmentModel(shoulder(), ThreeCompartmentModel::Variant::rest_multiplier).name(),
            "three_compartment_r");
  const std::array full_load{LoadSegment{10.0, 1.0}};
  EXPECT_EQ(model.endurance_s(full_load), 0.0);  // TL ≥ 1 cannot be held, as MET(f ≥ 1) = 0
  std::array<double, 2> out{};
  const std::array times{0.0, 50.0};
  model.capacity({}, times, out);
  EXPECT_EQ(out[1], 1.0);  // no load: fresh
  const std::array negative{LoadSegment{10.0, -0.1}};
  EXPECT_THROW(model.capacity(negative, times, out), std::invalid_argument);
  const std::array descending{50.0, 0.0};
  EXPECT_THROW(model.capacity(full_load, descending, out), std::invalid_argument);
  ThreeCompartmentParameters bad = shoulder();
  bad.fatigue_rate_per_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ThreeCompartmentModel{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
