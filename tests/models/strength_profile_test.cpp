// The calibrated strength profile: study-supplied mean and CV per joint action and sex.
#include "models/strength_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "models/drilling_calibration.hpp"

namespace ergopop::models {
namespace {

constexpr StrengthPosture kDrillingPosture{30.0, 0.0, 90.0, 0.0, 0.0};

TEST(CalibratedStrengthProfile, ReturnsMeanAndCvTimesMean) {
  CalibratedStrengthProfile profile;
  profile.set(JointAction::elbow_flexion, Sex::male, {75.0, 0.2458});
  const StrengthEstimate elbow = profile.strength(JointAction::elbow_flexion, kDrillingPosture, Sex::male);
  EXPECT_DOUBLE_EQ(elbow.mean_nm, 75.0);
  EXPECT_NEAR(elbow.sd_nm, 18.435, 1e-12);  // 0.2458 × 75
}

TEST(CalibratedStrengthProfile, IsPostureIndependent) {
  CalibratedStrengthProfile profile;
  profile.set_both_sexes(JointAction::shoulder_flexion, {40.0, 0.2311});
  const StrengthPosture other{90.0, 20.0, 10.0, 30.0, 45.0};
  const StrengthEstimate a = profile.strength(JointAction::shoulder_flexion, kDrillingPosture, Sex::female);
  const StrengthEstimate b = profile.strength(JointAction::shoulder_flexion, other, Sex::female);
  EXPECT_EQ(a.mean_nm, b.mean_nm);
  EXPECT_EQ(a.sd_nm, b.sd_nm);
}

TEST(CalibratedStrengthProfile, EntriesAreKeptPerActionAndSex) {
  CalibratedStrengthProfile profile;
  profile.set(JointAction::shoulder_flexion, Sex::male, {40.0, 0.2});
  profile.set(JointAction::shoulder_flexion, Sex::female, {25.0, 0.3});
  EXPECT_TRUE(profile.has(JointAction::shoulder_flexion, Sex::male));
  EXPECT_FALSE(profile.has(JointAction::shoulder_extension, Sex::male));
  EXPECT_DOUBLE_EQ(profile.strength(JointAction::shoulder_flexion, kDrillingPosture, Sex::female).mean_nm,
                   25.0);
  EXPECT_DOUBLE_EQ(profile.strength(JointAction::shoulder_flexion, kDrillingPosture, Sex::male).mean_nm,
                   40.0);
}

TEST(CalibratedStrengthProfile, MissingEntryThrowsNamingActionAndSex) {
  CalibratedStrengthProfile profile;
  profile.set(JointAction::elbow_flexion, Sex::male, {75.0, 0.2458});
  try {
    (void)profile.strength(JointAction::elbow_flexion, kDrillingPosture, Sex::female);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("elbow_flexion"), std::string::npos) << message;
    EXPECT_NE(message.find("female"), std::string::npos) << message;
  }
}

TEST(CalibratedStrengthProfile, RejectsNonPositiveMeanAndNegativeCv) {
  CalibratedStrengthProfile profile;
  EXPECT_THROW(profile.set(JointAction::torso_flexion, Sex::male, {0.0, 0.2}), std::invalid_argument);
  EXPECT_THROW(profile.set(JointAction::torso_flexion, Sex::male, {-5.0, 0.2}), std::invalid_argument);
  EXPECT_THROW(profile.set(JointAction::torso_flexion, Sex::male, {100.0, -0.1}), std::invalid_argument);
  EXPECT_THROW(profile.set(JointAction::torso_flexion, Sex::male, {std::nan(""), 0.2}),
               std::invalid_argument);
  EXPECT_FALSE(profile.has(JointAction::torso_flexion, Sex::male));  // a rejected entry is not stored
}

TEST(CalibratedStrengthProfile, NameAndProvenanceSayWhatItIs) {
  const CalibratedStrengthProfile profile;
  EXPECT_EQ(profile.name(), "calibrated");
  EXPECT_NE(profile.provenance().find("calibrated"), std::string_view::npos);
  EXPECT_NE(profile.provenance().find("could not be confirmed"), std::string_view::npos);
}

// Hand calculation with the drilling elbow torque from the load alone (7.45 N·m; docs/sources.md,
// "The body") and the paper-implied drilling load f = 0.0984: S = 7.45 / 0.0984 = 75.711 N·m. The
// sign of the torque does not matter (an extension moment is still a load).
TEST(CalibratedMean, IsTorqueOverTargetLoad) {
  EXPECT_NEAR(calibrated_mean_nm(7.45, drilling::kElbow.relative_load), 75.7114, 1e-4);
  EXPECT_NEAR(calibrated_mean_nm(-7.45, drilling::kElbow.relative_load), 75.7114, 1e-4);
}

// Round trip through the profile: the mean worker's relative load |τ|/S at the task torque is
// the target again, and the S+σ worker's is f/(1 + CV) (paper's S+σ column: 0.3047/1.2311 = 0.2475).
TEST(CalibratedMean, MeanWorkerCarriesTheTargetLoad) {
  const double shoulder_torque_nm = 18.92;
  CalibratedStrengthProfile profile;
  profile.set(JointAction::shoulder_flexion, Sex::male,
              {calibrated_mean_nm(shoulder_torque_nm, drilling::kShoulder.relative_load),
               drilling::kShoulder.strength_cv});
  const StrengthEstimate s = profile.strength(JointAction::shoulder_flexion, kDrillingPosture, Sex::male);
  EXPECT_NEAR(shoulder_torque_nm / strength_at_percentile(s, 0.0), 0.3047, 1e-12);
  EXPECT_NEAR(shoulder_torque_nm / strength_at_percentile(s, 1.0), 0.2475, 5e-5);
}

TEST(CalibratedMean, RejectsZeroTorqueAndLoadsOutsideZeroToOne) {
  EXPECT_THROW((void)calibrated_mean_nm(0.0, 0.3), std::invalid_argument);
  EXPECT_THROW((void)calibrated_mean_nm(10.0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)calibrated_mean_nm(10.0, 1.5), std::invalid_argument);
  EXPECT_THROW((void)calibrated_mean_nm(std::nan(""), 0.3), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
