// The per-study reduction of the published strengths (models/published_strength_law.hpp) gives, for every
// worker, what the sources' own functions give (a second route: models/anderson_2007_strength.hpp and
// models/harbo_2012_strength.hpp evaluated directly).
#include "models/published_strength_law.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

#include "models/anderson_2007_domain.hpp"
#include "models/harbo_2012_strength.hpp"

namespace ergopop::models {
namespace {

TEST(PublishedStrengthLaw, Anderson2007AgreesWithTheDirectEvaluationAtEveryAge) {
  for (JointAction action : kAnderson2007Actions) {
    for (Sex sex : {Sex::male, Sex::female}) {
      const double angle_rad = 0.4;
      const PublishedStrengthLaw law = anderson_2007_law(action, sex, angle_rad, 0.0);
      for (double age : {18.0, 21.5, 30.0, 40.75, 41.0, 59.0, 64.0, 66.0, 70.0, 85.0}) {
        const Anderson2007Strength direct =
            anderson_2007_strength(action, sex, age, 1.72, 71.0, angle_rad, 0.0);
        const PublishedStrengthParts parts = law.parts(age, 1.72, 71.0);
        EXPECT_NEAR(parts.active_mean_nm, direct.active_mean_nm, 1e-9) << to_string(action) << " " << age;
        EXPECT_NEAR(parts.active_sd_nm, direct.active_sd_nm, 1e-9) << to_string(action) << " " << age;
        EXPECT_NEAR(parts.passive_nm, direct.passive_nm, 1e-12) << to_string(action) << " " << age;
      }
    }
  }
}

TEST(PublishedStrengthLaw, Anderson2007IsBoundedByHarbosPredictionPlusThreeResidualSds) {
  // Hand calculation, hip extension of a man of 25 years, 1.759 m, 78.9 kg: Harbo's isokinetic equation
  // −49.8 − 0.97·25 + 103·1.759 + 1.14·78.9 = 197.073 N·m, + 3·41.0 = 320.073 N·m.
  const PublishedStrengthLaw law =
      anderson_2007_law(JointAction::hip_extension, Sex::male, 80.0 * std::numbers::pi / 180.0, 0.0);
  EXPECT_NEAR(law.cap_at(25.0, 1.759, 78.9), 320.073, 1e-9);
  const PublishedStrengthParts parts = law.parts(25.0, 1.759, 78.9);
  EXPECT_NEAR(parts.cap_nm, 320.073, 1e-9);
  // At 80° the law is evaluated at the measured range's edge, 1.3 rad (models/anderson_2007_domain.hpp),
  // where the unbounded sum is still far above (the passive term alone about 943 N·m, the direct evaluation
  // at 1.3 rad; at 80° it was 1822 N·m): every percentile is the cap.
  EXPECT_NEAR(
      parts.passive_nm,
      anderson_2007_strength(JointAction::hip_extension, Sex::male, 25.0, 1.759, 78.9, 1.3, 0.0).passive_nm,
      1e-9);
  EXPECT_LT(parts.passive_nm, 1100.0);
  EXPECT_GT(parts.active_mean_nm + parts.passive_nm, 1000.0);
  EXPECT_EQ(strength_at_percentile(parts.total(), 0.0), parts.cap_nm);
  EXPECT_EQ(strength_at_percentile(parts.total(), -1.645), parts.cap_nm);
  // Every action has a bound, and Harbo's laws none (they are the measurement).
  for (JointAction action : kAnderson2007Actions)
    EXPECT_TRUE(anderson_2007_law(action, Sex::female, 0.3, 0.0).has_cap) << to_string(action);
  EXPECT_FALSE(
      std::isfinite(harbo_2012_law(JointAction::elbow_flexion, Sex::male).parts(40, 1.8, 80).cap_nm));
}

TEST(PublishedStrengthLaw, Anderson2007HasNoJumpInAgeForAnyAction) {
  // Every action, both sexes, 18 to 90 years in 0.1-year steps, at six angles of its joint and three
  // percentiles, a person of 1.65 m and 62 kg: the strength a worker gets (bounded, floored,
  // models::strength_at_percentile). Mixing two groups linearly between mid-ages makes the unbounded strength
  // piecewise linear in age, and the floor and the cap (whose own slope is Harbo's per-year coefficient) do
  // not steepen it, so no 0.1-year step exceeds 0.1·(the steepest slope between adjacent groups' strengths
  // + |Harbo's per-year coefficient|). Stated bound for every case: 15 N·m per 0.1 year; the nearest-group
  // rule it replaces jumped by 235 N·m at 40.75 years (women, hip extension at 90°: 261.6 → 496.9 N·m).
  constexpr double kBoundNm = 15.0;
  const auto& mid = kAnderson2007GroupMidAgeYears;
  for (JointAction action : kAnderson2007Actions)
    for (Sex sex : {Sex::male, Sex::female})
      for (double deg : {-20.0, 0.0, 30.0, 60.0, 80.0, 90.0}) {
        const PublishedStrengthLaw law = anderson_2007_law(action, sex, deg * std::numbers::pi / 180.0, 0.0);
        for (double z : {-1.645, 0.0, 1.645}) {
          const auto unbounded = [&](double age) {
            const PublishedStrengthParts p = law.parts(age, 1.65, 62.0);
            return p.active_mean_nm + z * p.active_sd_nm + p.passive_nm;
          };
          double steepest = std::abs(law.cap_per_year_nm);
          for (std::size_t g = 0; g + 1 < mid.size(); ++g)
            steepest = std::max(
                steepest, std::abs(law.cap_per_year_nm) +
                              std::abs(unbounded(mid[g + 1]) - unbounded(mid[g])) / (mid[g + 1] - mid[g]));
          double previous = strength_at_percentile(law.at(18.0, 1.65, 62.0), z);
          double worst = 0.0;
          for (int step = 1; step <= 720; ++step) {
            const double now = strength_at_percentile(law.at(18.0 + 0.1 * step, 1.65, 62.0), z);
            worst = std::max(worst, std::abs(now - previous));
            previous = now;
          }
          const std::string what =
              std::string(to_string(action)) + " " + std::string(to_string(sex)) + " " + std::to_string(deg);
          EXPECT_LE(worst, 0.1 * steepest + 1e-9) << what << " deg, z " << z;
          EXPECT_LE(worst, kBoundNm) << what << " deg, z " << z;
        }
      }
}

TEST(PublishedStrengthLaw, ExtendingTheKneeIsConcentricForTheExtensors) {
  // An anatomical knee rate of −1 rad/s (extending) shortens the extensors at 1 rad/s: the direct model at
  // +1 rad/s; the flexors lengthen (eccentric: the isometric value, models/anderson_2007_strength.hpp).
  const double angle_rad = 1.0;
  const PublishedStrengthLaw ext = anderson_2007_law(JointAction::knee_extension, Sex::male, angle_rad, -1.0);
  EXPECT_NEAR(ext.parts(21.5, 1.8, 80).active_mean_nm,
              anderson_2007_strength(JointAction::knee_extension, Sex::male, 21.5, 1.8, 80, angle_rad, 1.0)
                  .active_mean_nm,
              1e-9);
  const PublishedStrengthLaw flex = anderson_2007_law(JointAction::knee_flexion, Sex::male, angle_rad, -1.0);
  EXPECT_NEAR(flex.parts(21.5, 1.8, 80).active_mean_nm,
              anderson_2007_strength(JointAction::knee_flexion, Sex::male, 21.5, 1.8, 80, angle_rad, 0.0)
                  .active_mean_nm,
              1e-9);
}

TEST(PublishedStrengthLaw, Harbo2012IsTheRegressionWithItsResidualSd) {
  // Knee extension, isometric at 70°, a man of 40 years, 1.80 m, 80 kg, by hand:
  // −107.9 − 1.40·40 + 158·1.80 + 1.75·80 = 260.5 N·m, residual SD 46.7 N·m (Tables 1, 3).
  const StrengthEstimate s = harbo_2012_law(JointAction::knee_extension, Sex::male).at(40, 1.80, 80);
  EXPECT_NEAR(s.mean_nm, 260.5, 1e-9);
  EXPECT_EQ(s.sd_nm, 46.7);
}

TEST(PublishedStrengthLaw, NamesAndUnknownActions) {
  EXPECT_EQ(parse_published_strength_source("anderson_2007"), PublishedStrengthSource::anderson_2007);
  EXPECT_EQ(to_string(PublishedStrengthSource::harbo_2012), "harbo_2012");
  EXPECT_THROW(parse_published_strength_source("chaffin_1999"), std::invalid_argument);
  EXPECT_THROW(anderson_2007_law(JointAction::shoulder_flexion, Sex::male, 0, 0), std::invalid_argument);
  EXPECT_THROW(harbo_2012_law(JointAction::shoulder_flexion, Sex::male), std::invalid_argument);
  EXPECT_EQ(action_direction(JointAction::knee_extension), -1.0);
  EXPECT_EQ(action_direction(JointAction::ankle_dorsiflexion), 1.0);
}

TEST(PublishedStrengthLaw, Harbo2012AngleEqualsHarbo2012AtHarbosTestAngle) {
  // Elbow flexion, Harbo's isometric test at 90° of elbow flexion: s(90°) = 1, the composite is the plain
  // regression for every body.
  const double harbo_rad = 90.0 * std::numbers::pi / 180.0;
  for (Sex sex : {Sex::male, Sex::female}) {
    const PublishedStrengthLaw plain = harbo_2012_law(JointAction::elbow_flexion, sex);
    const PublishedStrengthLaw composite = harbo_2012_angle_law(JointAction::elbow_flexion, sex, harbo_rad);
    EXPECT_EQ(composite.source, PublishedStrengthSource::harbo_2012_angle);
    for (double age : {20.0, 42.5, 65.0}) {
      const StrengthEstimate a = plain.at(age, 1.76, 79.0);
      const StrengthEstimate b = composite.at(age, 1.76, 79.0);
      EXPECT_NEAR(b.mean_nm, a.mean_nm, 1e-12);
      EXPECT_NEAR(b.sd_nm, a.sd_nm, 1e-12);
    }
  }
}

TEST(PublishedStrengthLaw, Harbo2012AngleScalesLevelAndSpreadByTheShape) {
  // A man of 40 years, 1.80 m, 80 kg, elbow flexion (Harbo Table 1): −23.8 − 0.13·40 + 22·1.80 + 0.51·80
  // = 51.4 N·m, residual SD 12.3 N·m; at 45° the shape is 1.052098 (by hand,
  // tests/models/single_subject_torque_angle_test.cpp): 54.0778 N·m, SD 12.9408 N·m.
  const PublishedStrengthLaw law =
      harbo_2012_angle_law(JointAction::elbow_flexion, Sex::male, 45.0 * std::numbers::pi / 180.0);
  const StrengthEstimate s = law.at(40, 1.80, 80);
  EXPECT_NEAR(law.shape_factor, 1.052098, 2e-6);
  EXPECT_NEAR(s.mean_nm, 51.4 * 1.052098, 1e-4);
  EXPECT_NEAR(s.sd_nm, 12.3 * 1.052098, 1e-4);
}

TEST(PublishedStrengthLaw, Harbo2012AngleNamesItsSingleSubjectShapeAndRefusesUncoveredActions) {
  EXPECT_EQ(parse_published_strength_source("harbo_2012_angle"), PublishedStrengthSource::harbo_2012_angle);
  EXPECT_EQ(to_string(PublishedStrengthSource::harbo_2012_angle), "harbo_2012_angle");
  EXPECT_NE(published_strength_provenance(PublishedStrengthSource::harbo_2012_angle)
                .find("single-subject shape (Jackson 2010 / Kentel 2011)"),
            std::string_view::npos);
  EXPECT_EQ(harbo_2012_angle_joint(JointAction::elbow_flexion), "right_elbow_flexion");
  for (JointAction action :
       {JointAction::elbow_extension, JointAction::shoulder_abduction, JointAction::shoulder_adduction,
        JointAction::wrist_flexion, JointAction::knee_extension})
    EXPECT_THROW(harbo_2012_angle_law(action, Sex::male, 0.5), std::invalid_argument) << to_string(action);
}

// The measured domains (models/anderson_2007_domain.hpp, models/harbo_2012_domain.hpp): outside its
// angles an Anderson law is the law at the range's edge (hip 1.3 rad, knee 0 and 1.8 rad, ankle −0.6 and
// 0.5 rad, the article's ranges as quoted), inside it follows the angle; Harbo's age term stops at 15 and 83.
TEST(PublishedStrengthLaw, AndersonIsEvaluatedInsideItsMeasuredAngles) {
  const auto total = [](JointAction action, double angle_rad) {
    const PublishedStrengthParts p =
        anderson_2007_law(action, Sex::male, angle_rad, 0.0).parts(25.0, 1.76, 79.0);
    return p.active_mean_nm + p.passive_nm;
  };
  EXPECT_EQ(total(JointAction::hip_extension, 1.396), total(JointAction::hip_extension, 1.3));  // 80° → 74.5°
  EXPECT_EQ(total(JointAction::hip_flexion, -0.9), total(JointAction::hip_flexion, -0.5));
  EXPECT_EQ(total(JointAction::knee_extension, 2.2), total(JointAction::knee_extension, 1.8));
  EXPECT_EQ(total(JointAction::knee_flexion, -0.1), total(JointAction::knee_flexion, 0.0));
  EXPECT_EQ(total(JointAction::ankle_plantarflexion, 0.7), total(JointAction::ankle_plantarflexion, 0.5));
  EXPECT_EQ(total(JointAction::ankle_dorsiflexion, -0.8), total(JointAction::ankle_dorsiflexion, -0.6));
  // Inside, the angle still moves the strength.
  EXPECT_GT(std::abs(total(JointAction::hip_extension, 1.2) - total(JointAction::hip_extension, 1.3)), 0.1);
  EXPECT_GT(std::abs(total(JointAction::knee_extension, 1.7) - total(JointAction::knee_extension, 1.8)), 0.1);
  EXPECT_THROW(anderson_2007_angle_range(JointAction::elbow_flexion), std::invalid_argument);
}

TEST(PublishedStrengthLaw, HarboAgeTermStopsAtItsSubjectsAges) {
  const PublishedStrengthLaw law = harbo_2012_law(JointAction::knee_extension, Sex::male);
  const auto mean = [&](double age) { return law.parts(age, 1.80, 80.0).active_mean_nm; };
  EXPECT_EQ(mean(90.0), mean(83.0));
  EXPECT_EQ(mean(12.0), mean(15.0));
  // Inside, the equation's own age slope (the worked example's man of 40: 198 N·m, harbo_2012_strength_test).
  EXPECT_NEAR(mean(50.0) - mean(40.0), 10.0 * law.per_year_nm, 1e-9);
  EXPECT_NE(law.per_year_nm, 0.0);
  // The bound on Anderson's strength uses the same clamped age.
  const PublishedStrengthLaw anderson = anderson_2007_law(JointAction::knee_extension, Sex::male, 1.0, 0.0);
  EXPECT_EQ(anderson.cap_at(95.0, 1.8, 80.0), anderson.cap_at(83.0, 1.8, 80.0));
}

}  // namespace
}  // namespace ergopop::models
