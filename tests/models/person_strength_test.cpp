// One person's published strengths (models/person_strength.hpp): every row against the sources' own
// functions and the normal percentiles (z(95 %) = 1.6449).
#include "models/person_strength.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "models/anderson_2007_strength.hpp"
#include "models/harbo_2012_strength.hpp"
#include "models/strength_moments.hpp"

namespace ergopop::models {
namespace {

TEST(PersonStrength, RowsForEveryActionOfBothSources) {
  const Person p{Sex::female, 50.0, 1.65, 62.0};
  JointVector angle = JointVector::Zero();
  angle(joint_index("right_knee_flexion")) = 70.0 * std::numbers::pi / 180.0;
  const std::vector<PersonStrengthRow> rows = person_strengths(p, angle, JointVector::Zero());
  ASSERT_EQ(rows.size(), 6U + 18U + 1U);  // Anderson, Harbo, the harbo_2012_angle elbow flexion
  const PersonStrengthRow& knee = rows[2];
  EXPECT_EQ(knee.action, JointAction::knee_extension);
  EXPECT_EQ(knee.joint, "right_knee_flexion");
  EXPECT_NEAR(knee.angle_deg, 70.0, 1e-12);
  const Anderson2007Strength direct =
      anderson_2007_strength(JointAction::knee_extension, Sex::female, 50.0, 1.65, 62.0,
                             angle(joint_index("right_knee_flexion")), 0.0);
  EXPECT_NEAR(knee.active_mean_nm, direct.active_mean_nm, 1e-9);
  // Far from 0 and from the cap, the clamped law's mean is the normal law's (to 1e-6 N·m).
  EXPECT_NEAR(knee.mean_nm, direct.total_mean_nm(), 1e-6);
  EXPECT_NEAR(knee.p95_nm, knee.mean_nm + 1.6448536 * knee.sd_nm, 1e-5);
  EXPECT_NEAR(knee.p5_nm, std::max(0.0, knee.mean_nm - 1.6448536 * knee.sd_nm), 1e-5);
  // Harbo's isometric knee extension for this woman, by hand: −201.0 − 0.96·50 + 216·1.65 + 0.88·62 = 161.96.
  bool found = false;
  for (const PersonStrengthRow& r : rows) {
    if (r.source != PublishedStrengthSource::harbo_2012 || r.condition.find("knee 70") == std::string::npos)
      continue;
    found = true;
    EXPECT_NEAR(r.mean_nm, 161.96, 1e-5);  // 5.4 SDs above 0: the floor moves it by < 1e-5 N·m
    EXPECT_NEAR(r.sd_nm, 30.1, 1e-4);
    EXPECT_EQ(r.passive_nm, 0.0);
  }
  EXPECT_TRUE(found);
  // The composite at the posture's right elbow, here 0° (arm straight): Harbo's isometric elbow flexion for
  // this woman, 6.9 − 0.13·50 + 9·1.65 + 0.18·62 = 26.41 N·m, SD 4.99, times s(0°) =
  // exp(−(0.33² − 1.240796²)/(2·3.62155²)) = exp(0.054541) = 1.056056 (θ* = 0.33, σ = 3.62155 rad, RBDL).
  const PersonStrengthRow& composite = rows.back();
  EXPECT_EQ(composite.source, PublishedStrengthSource::harbo_2012_angle);
  EXPECT_EQ(composite.action, JointAction::elbow_flexion);
  EXPECT_EQ(composite.joint, "right_elbow_flexion");
  EXPECT_EQ(composite.angle_deg, 0.0);
  EXPECT_NEAR(composite.mean_nm, 26.41 * 1.056056, 1e-4);
  EXPECT_NEAR(composite.sd_nm, 4.99 * 1.056056, 1e-4);
}

TEST(PersonStrength, MeanSdAndPercentilesAreOfTheSameQuantity) {
  // A woman of 1.65 m and 62 kg and a man of 1.759 m and 78.9 kg at 90° of hip flexion, 120° of knee
  // flexion and 20° of dorsiflexion (strengths near 0 and at the cap): every row's mean and SD are those of
  // the law its percentiles come from, N(active + passive, active SD) clamped to [0, cap].
  JointVector angle = JointVector::Zero();
  angle(joint_index("right_hip_flexion")) = std::numbers::pi / 2.0;
  angle(joint_index("right_knee_flexion")) = 120.0 * std::numbers::pi / 180.0;
  angle(joint_index("right_ankle_dorsiflexion")) = 20.0 * std::numbers::pi / 180.0;
  for (const Person& p : {Person{Sex::female, 40.7, 1.65, 62.0}, Person{Sex::male, 25.0, 1.759, 78.9}}) {
    for (const PersonStrengthRow& r : person_strengths(p, angle, JointVector::Zero())) {
      const StrengthEstimate law{r.active_mean_nm + r.passive_nm, r.active_sd_nm, r.cap_nm};
      const StrengthMoments m = clamped_strength_moments(law);
      EXPECT_EQ(r.mean_nm, m.mean_nm) << to_string(r.action);
      EXPECT_EQ(r.sd_nm, m.sd_nm) << to_string(r.action);
      EXPECT_EQ(r.p50_nm, strength_at_percentile(law, 0.0)) << to_string(r.action);
      EXPECT_GE(r.mean_nm, 0.0) << to_string(r.action);
      EXPECT_LE(r.mean_nm, r.cap_nm) << to_string(r.action);
      EXPECT_LE(0.0, r.p5_nm);
      EXPECT_LE(r.p5_nm, r.p50_nm);
      EXPECT_LE(r.p50_nm, r.p95_nm);
      EXPECT_LE(r.p95_nm, r.cap_nm);
    }
  }
}

}  // namespace
}  // namespace ergopop::models
