// Anderson, Madigan & Nussbaum 2007 lower-limb strength (models/anderson_2007_strength.hpp): Table 3 entries
// as RBDL prints them, the model's identities (peak c1·m·g·h at c3, v(c4) = 0.75, v(c5) = 0.5), and hand
// calculations.
#include "models/anderson_2007_strength.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ergopop::models {
namespace {

using Group = Anderson2007AgeGroup;

TEST(Anderson2007Table3, CarriesTheValuesRbdlPrints) {
  // Millard2016TorqueMuscle.cc, Anderson2007Table3Mean row {0,0,0,0,...}: hip extension, male, 18-25.
  const Anderson2007Parameters hip =
      *anderson_2007_mean(JointAction::hip_extension, Sex::male, Group::young_18_to_25);
  EXPECT_EQ(hip.c1, 0.161);
  EXPECT_EQ(hip.c2, 0.958);
  EXPECT_EQ(hip.c3_rad, 0.932);
  EXPECT_EQ(hip.c4_rad_s, 1.578);
  EXPECT_EQ(hip.c5_rad_s, 3.19);
  EXPECT_EQ(hip.c6, 0.242);
  EXPECT_EQ(hip.b1_nm, -1.21);
  EXPECT_EQ(hip.k1_per_rad, -6.351);
  EXPECT_EQ(hip.b2_nm, 0.476);
  EXPECT_EQ(hip.k2_per_rad, 5.91);
  // Row {1,0,0,1,...}: knee extension, male, 55-65, b2 = -12.83.
  EXPECT_EQ(anderson_2007_mean(JointAction::knee_extension, Sex::male, Group::middle_55_to_65)->b2_nm,
            -12.83);
  // Last row {2,1,1,2,...}: ankle flexion (dorsiflexion), female, over 65, c1 = 0.022.
  EXPECT_EQ(anderson_2007_mean(JointAction::ankle_dorsiflexion, Sex::female, Group::senior_over_65)->c1,
            0.022);
  // Anderson2007Table3Std rows {0,0,1,2,...} (c1 SD 0.003) and {2,0,0,0,...} (ankle extension, c4 SD 0.595).
  EXPECT_EQ(anderson_2007_sd(JointAction::hip_extension, Sex::female, Group::senior_over_65)->c1, 0.003);
  EXPECT_EQ(anderson_2007_sd(JointAction::ankle_plantarflexion, Sex::male, Group::young_18_to_25)->c4_rad_s,
            0.595);
  EXPECT_FALSE(anderson_2007_mean(JointAction::elbow_flexion, Sex::male, Group::young_18_to_25).has_value());
  EXPECT_FALSE(anderson_2007_has(JointAction::shoulder_flexion));
}

TEST(Anderson2007Table3, PeakAnglesFollowTheFlexionPositiveConvention) {
  // The reading of the angle zero and sign (header): extensors of hip and knee peak in flexion, the hip
  // flexors in extension, the plantarflexors in dorsiflexion, the dorsiflexors in plantarflexion.
  for (Sex sex : {Sex::male, Sex::female}) {
    for (Group g : {Group::young_18_to_25, Group::middle_55_to_65, Group::senior_over_65}) {
      EXPECT_GT(anderson_2007_mean(JointAction::hip_extension, sex, g)->c3_rad, 0.5);
      EXPECT_LT(anderson_2007_mean(JointAction::hip_flexion, sex, g)->c3_rad, 0.0);
      EXPECT_GT(anderson_2007_mean(JointAction::knee_extension, sex, g)->c3_rad, 0.8);
      EXPECT_GT(anderson_2007_mean(JointAction::ankle_plantarflexion, sex, g)->c3_rad, 0.0);
      EXPECT_LT(anderson_2007_mean(JointAction::ankle_dorsiflexion, sex, g)->c3_rad, 0.0);
    }
  }
}

TEST(Anderson2007Strength, PeakIsometricTorqueIsC1TimesWeightTimesStature) {
  // Hand calculation: 0.161 × 80 kg × 9.81 m/s² × 1.80 m = 227.435 N·m, SD 0.049 × 1412.64 = 69.219 N·m.
  const double c3 = 0.932;
  const Anderson2007Strength s =
      anderson_2007_strength(JointAction::hip_extension, Sex::male, 21.5, 1.80, 80.0, c3, 0.0);
  EXPECT_NEAR(s.active_mean_nm, 227.435, 1e-3);
  EXPECT_NEAR(s.active_sd_nm, 69.219, 1e-3);
  // Passive, the assisting term only (b2 = 0.476 > 0; b1 = −1.21 resists and is dropped, header):
  // 0.476·e^(5.91·0.932) = 117.42 N·m.
  EXPECT_NEAR(s.passive_nm, 0.476 * std::exp(5.91 * c3), 1e-12);
  EXPECT_NEAR(s.passive_nm, 117.42, 0.01);
}

TEST(Anderson2007Strength, AngleFactorIsTheClampedCosine) {
  const Anderson2007Parameters knee =
      *anderson_2007_mean(JointAction::knee_extension, Sex::male, Group::young_18_to_25);
  // cos(π/3) = 0.5 at θ = c3 ± π/(3·c2); zero beyond π/(2·c2).
  EXPECT_NEAR(anderson_2007_angle_factor(knee, knee.c3_rad + std::numbers::pi / (3.0 * knee.c2)), 0.5, 1e-12);
  EXPECT_NEAR(anderson_2007_angle_factor(knee, knee.c3_rad - std::numbers::pi / (3.0 * knee.c2)), 0.5, 1e-12);
  EXPECT_EQ(anderson_2007_angle_factor(knee, knee.c3_rad + 1.01 * std::numbers::pi / (2.0 * knee.c2)), 0.0);
  EXPECT_EQ(anderson_2007_angle_factor(knee, knee.c3_rad + 3.0 * std::numbers::pi / knee.c2), 0.0);
}

TEST(Anderson2007Strength, VelocityFactorIsThreeQuartersAtC4AndHalfAtC5) {
  for (JointAction action : kAnderson2007Actions) {
    const Anderson2007Parameters p = *anderson_2007_mean(action, Sex::female, Group::middle_55_to_65);
    EXPECT_NEAR(anderson_2007_velocity_factor(p, p.c4_rad_s), 0.75, 1e-12) << to_string(action);
    EXPECT_NEAR(anderson_2007_velocity_factor(p, p.c5_rad_s), 0.5, 1e-12) << to_string(action);
    EXPECT_EQ(anderson_2007_velocity_factor(p, 0.0), 1.0);
    EXPECT_EQ(anderson_2007_velocity_factor(p, -1.0), 1.0);  // eccentric: isometric (header)
  }
  // Hip extension, male, 18-25: the factor reaches 0 at ω_max = 2·c4·c5/(3·c4 − c5) = 10.0676/1.544 = 6.5205
  // rad/s.
  const Anderson2007Parameters hip =
      *anderson_2007_mean(JointAction::hip_extension, Sex::male, Group::young_18_to_25);
  const double omega_max = 2.0 * 1.578 * 3.19 / (3.0 * 1.578 - 3.19);
  EXPECT_NEAR(omega_max, 6.5205, 1e-4);
  EXPECT_NEAR(anderson_2007_velocity_factor(hip, 0.999 * omega_max), 0.0, 1e-3);
  EXPECT_EQ(anderson_2007_velocity_factor(hip, 1.01 * omega_max), 0.0);
}

TEST(Anderson2007Strength, PassiveTermIsOneSided) {
  // Knee extension, male, 18-25: b1 = k1 = 0, b2 = −6.25 N·m: the term resists the action, so no passive
  // torque is added; knee flexion (b2 = +6.25) is assisted by 6.25 N·m at full extension.
  EXPECT_EQ(anderson_2007_strength(JointAction::knee_extension, Sex::male, 20, 1.8, 80, 0.0, 0.0).passive_nm,
            0.0);
  EXPECT_NEAR(anderson_2007_strength(JointAction::knee_flexion, Sex::male, 20, 1.8, 80, 0.0, 0.0).passive_nm,
              6.25, 1e-12);
  // Every action, group and angle from −60° to 150°: the passive part never subtracts.
  for (JointAction action : kAnderson2007Actions)
    for (Sex sex : {Sex::male, Sex::female})
      for (double deg = -60.0; deg <= 150.0; deg += 5.0)
        EXPECT_GE(anderson_2007_strength(action, sex, 65.0, 1.7, 70.0, deg * std::numbers::pi / 180.0, 0.0)
                      .passive_nm,
                  0.0)
            << to_string(action) << " " << deg;
}

TEST(Anderson2007Strength, AgeGroupsAreMixedLinearlyBetweenMidAges) {
  // Midway between 21.5 and 60 years: c1 (0.161 + 0.171)/2 = 0.166, SD (0.049 + 0.043)/2 = 0.046.
  const Anderson2007Level mid = anderson_2007_level(JointAction::hip_extension, Sex::male, 40.75);
  EXPECT_NEAR(mid.mean, 0.166, 1e-12);
  EXPECT_NEAR(mid.sd, 0.046, 1e-12);
  // Held outside the mid-ages.
  EXPECT_EQ(anderson_2007_level(JointAction::hip_extension, Sex::male, 18.0).mean, 0.161);
  EXPECT_EQ(anderson_2007_level(JointAction::hip_extension, Sex::male, 90.0).mean, 0.144);
  // 65 years: halfway between 60 (0.171) and 70 (0.144).
  EXPECT_NEAR(anderson_2007_level(JointAction::hip_extension, Sex::male, 65.0).mean, 0.1575, 1e-12);
  const Anderson2007AgeBlend at_40 = anderson_2007_age_blend(40.0);
  EXPECT_EQ(at_40.lower, 0u);
  EXPECT_EQ(at_40.upper, 1u);
  EXPECT_NEAR(at_40.upper_weight, 18.5 / 38.5, 1e-15);
  EXPECT_EQ(anderson_2007_age_blend(80.0).lower, 2u);
  EXPECT_EQ(anderson_2007_age_blend(80.0).upper_weight, 0.0);
  // The whole strength mixes with the same weight: a woman of 1.65 m and 62 kg at 90° of hip flexion, hip
  // extension, 40.75 years (halfway): the mean of the two groups' strengths at that angle (each computed from
  // its own row: c1, c2, c3 and b2, k2 of 18-25 and of 55-65).
  const double theta = std::numbers::pi / 2.0;
  const double body = 62.0 * 9.81 * 1.65;
  const double young = 0.181 * body * std::cos(0.697 * (theta - 1.242)) + 0.239 * std::exp(3.872 * theta);
  const double middle = 0.14 * body * std::cos(0.83 * (theta - 1.241)) + 0.013 * std::exp(6.479 * theta);
  EXPECT_NEAR(anderson_2007_strength(JointAction::hip_extension, Sex::female, 40.75, 1.65, 62.0, theta, 0.0)
                  .total_mean_nm(),
              0.5 * (young + middle), 1e-9);
}

TEST(Anderson2007Strength, RejectsActionsAndBodiesItHasNoDataFor) {
  EXPECT_THROW(anderson_2007_strength(JointAction::elbow_flexion, Sex::male, 30, 1.8, 80, 0, 0),
               std::invalid_argument);
  EXPECT_THROW(anderson_2007_strength(JointAction::knee_flexion, Sex::male, 30, 0.0, 80, 0, 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
