// The single-subject torque-angle shape (models/single_subject_torque_angle.hpp) against the source's own
// parameters: RBDL addons/muscle/Millard2016TorqueMuscle.cc, GymnastWholeBody, elbow flexion row
// {4,1,0,0,...}: peak angle θ* = 0.33 rad, angular standard deviation σ = 3.62155 rad; the curve is 1 at θ*
// and e^(-1/2) at θ* ± σ (TorqueMuscleFunctionFactory.h, createGaussianShapedActiveTorqueAngleCurve).
#include "models/single_subject_torque_angle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ergopop::models {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

TEST(SingleSubjectTorqueAngle, ElbowFlexionPeaksAtTheSourcesAngleAndFallsToEMinusHalfAtOneSd) {
  const TorqueAngleShape shape = *single_subject_shape_for(JointAction::elbow_flexion);
  EXPECT_EQ(shape.peak_angle_rad, 0.33);
  EXPECT_EQ(shape.angular_sd_rad, 3.62155);
  EXPECT_EQ(shape.body_joint, "right_elbow_flexion");
  EXPECT_EQ(torque_angle_factor(shape, 0.33), 1.0);
  EXPECT_NEAR(torque_angle_factor(shape, 0.33 + 3.62155), std::exp(-0.5), 1e-15);
  EXPECT_NEAR(torque_angle_factor(shape, 0.33 - 3.62155), std::exp(-0.5), 1e-15);
}

TEST(SingleSubjectTorqueAngle, NormalisedToOneAtHarbosNinetyDegrees) {
  const TorqueAngleShape shape = *single_subject_shape_for(JointAction::elbow_flexion);
  const double harbo_rad = 90.0 * kRadPerDeg;
  EXPECT_EQ(normalised_torque_angle_factor(shape, harbo_rad, harbo_rad), 1.0);
  // By hand from θ* = 0.33, σ = 3.62155 (2σ² = 26.231249):
  //  45°: (0.785398 − 0.33)² = 0.207387, (1.570796 − 0.33)² = 1.539575,
  //       s = exp(−(0.207387 − 1.539575) / 26.231249) = exp(0.050787) = 1.052098;
  // 150°: (2.617994 − 0.33)² = 5.234916, s = exp(−(5.234916 − 1.539575) / 26.231249) = 0.868597.
  EXPECT_NEAR(normalised_torque_angle_factor(shape, 45.0 * kRadPerDeg, harbo_rad), 1.052098, 2e-6);
  EXPECT_NEAR(normalised_torque_angle_factor(shape, 150.0 * kRadPerDeg, harbo_rad), 0.868597, 2e-6);
  // The ratio of the unnormalised factors, a second route.
  EXPECT_NEAR(normalised_torque_angle_factor(shape, 0.2, harbo_rad),
              torque_angle_factor(shape, 0.2) / torque_angle_factor(shape, harbo_rad), 1e-14);
}

TEST(SingleSubjectTorqueAngle, NoShapeWhereTheSourceOrTheBodyHasNone) {
  // RBDL's gymnast set has no frontal-plane shoulder abduction/adduction; the body model has no wrist.
  EXPECT_FALSE(single_subject_shape_for(JointAction::shoulder_abduction).has_value());
  EXPECT_FALSE(single_subject_shape_for(JointAction::shoulder_adduction).has_value());
  EXPECT_FALSE(single_subject_shape_for(JointAction::wrist_flexion).has_value());
  EXPECT_FALSE(single_subject_shape_for(JointAction::elbow_extension).has_value());
}

}  // namespace
}  // namespace ergopop::models
