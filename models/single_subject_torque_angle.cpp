#include "models/single_subject_torque_angle.hpp"

#include <cmath>

namespace ergopop::models {

namespace {

// RBDL addons/muscle/Millard2016TorqueMuscle.cc, GymnastWholeBody, row {4,1,0,0,…} (joint 4 = elbow,
// direction 1 = flexion, male, 18–25): column ActiveAngleAtOneNormTorque 0.33 rad, column
// ActiveAngularStandardDeviation 3.62155 rad (tau max 101.384 N·m, not used). From Kentel et al. 2011,
// scaled to Jackson's gymnast.
constexpr TorqueAngleShape kElbowFlexion{JointAction::elbow_flexion, 0.33, 3.62155, "right_elbow_flexion"};

}  // namespace

std::optional<TorqueAngleShape> single_subject_shape_for(JointAction action) {
  if (action == JointAction::elbow_flexion) return kElbowFlexion;
  return std::nullopt;
}

double torque_angle_factor(const TorqueAngleShape& shape, double angle_rad) {
  const double d = angle_rad - shape.peak_angle_rad;
  return std::exp(-d * d / (2.0 * shape.angular_sd_rad * shape.angular_sd_rad));
}

double normalised_torque_angle_factor(const TorqueAngleShape& shape, double angle_rad, double reference_rad) {
  // One exponential of the difference of the exponents, so that θ = θ_ref gives exp(0) = 1 exactly.
  const double d = angle_rad - shape.peak_angle_rad;
  const double r = reference_rad - shape.peak_angle_rad;
  return std::exp(-(d * d - r * r) / (2.0 * shape.angular_sd_rad * shape.angular_sd_rad));
}

}  // namespace ergopop::models
