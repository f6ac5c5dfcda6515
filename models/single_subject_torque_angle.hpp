#pragma once
// One person's active torque–angle shape, for the angle dependence of a population strength that has none
// (models/published_strength_law.hpp, "harbo_2012_angle").
//
// Source: the whole-body torque set of the rigid-body dynamics library RBDL (repository rbdl/rbdl,
// addons/muscle/Millard2016TorqueMuscle.cc, table `GymnastWholeBody`, and Millard2016TorqueMuscle.h, "Data
// Set: Gymnast"), which carries for each joint action the peak angle θ* and the angular standard deviation
// σ of a Gaussian active torque–angle curve
//
//   t_A(θ) = exp(−(θ − θ*)² / (2σ²)),   t_A(θ*) = 1,   t_A(θ* ± σ) = e^(−1/2)
//
// (TorqueMuscleFunctionFactory::createGaussianShapedActiveTorqueAngleCurve; RBDL stores a C2 quintic
// Bézier through the Gaussian's values and slopes at θ* − σ, θ* and θ* + σ, equal to the Gaussian there and
// close to it between; here the Gaussian itself is evaluated, which is what the two parameters define).
// The subject: Jackson 2010 (PhD thesis, Loughborough University, "The mechanics of the table contact phase
// of gymnastics vaulting"), one elite male gymnast, 21 years, 69.6 kg, 1.732 m; the elbow curves come from
// Kentel, King & Mitchell 2011 (J Appl Biomech 27(4):345, an elite tennis player) scaled to that gymnast.
// ONE SUBJECT: the shape, not the level, is used, and every report says so.
//
// Angle zero and sign (elbow): RBDL defines its angles anatomically; for the elbow, 0 = the elbow fully
// extended and positive = flexion. The table's passive curves confirm the direction: the extension
// action's passive torque (triceps stretched) starts at 120° and reaches one maximal torque at 150°, the
// flexion action's at 0° and −10° (hyperextension). The body model's elbow angle (studies/input/
// posture_file.hpp: 0 = standing, arm hanging straight, flexion positive) is the same angle, so the mapping
// is the identity.
#include <optional>
#include <string_view>

#include "models/joint_strength.hpp"

namespace ergopop::models {

struct TorqueAngleShape {
  JointAction action = JointAction::elbow_flexion;
  double peak_angle_rad = 0.0;  // θ*, in the body model's anatomical angle
  double angular_sd_rad = 0.0;  // σ
  std::string_view body_joint;  // the body model's joint whose angle θ is, on the right side
};

// The shape for `action`, std::nullopt where the source (or the body model) has none: the source has no
// frontal-plane shoulder abduction or adduction, and the body model has no wrist joint.
std::optional<TorqueAngleShape> single_subject_shape_for(JointAction action);

// t_A(θ) of the shape (dimensionless, 1 at the peak).
double torque_angle_factor(const TorqueAngleShape& shape, double angle_rad);

// s(θ) = t_A(θ) / t_A(θ_ref): the shape normalised to 1 at the reference angle θ_ref (a population
// regression's test angle). Exactly 1 at θ = θ_ref.
double normalised_torque_angle_factor(const TorqueAngleShape& shape, double angle_rad, double reference_rad);

inline constexpr std::string_view kSingleSubjectShapeLabel =
    "single-subject shape (Jackson 2010 / Kentel 2011)";

}  // namespace ergopop::models
