// The per-study reduction of the published strengths (models/published_strength_law.hpp) gives, for every
// worker, what the sources' own functions give (a second route: models/anderson_2007_strength.hpp and
// models/harbo_2012_strength.hpp evaluated directly).
#include "models/published_strength_law.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>
#include <string_view>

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

}  // namespace
}  // namespace ergopop::models
