// Newton-Euler inverse dynamics checked against routes that do not use it: hand statics, energy, the
// Jacobian transpose, and the body's symmetry and scaling.
#include "models/inverse_dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "models/segment_table.hpp"
#include "tests/models/body_test_support.hpp"

namespace ergopop::models {
namespace {

using testing::kRadPerDeg;
using testing::kTestGravity;

const JointVector kZero = JointVector::Zero();
const Eigen::Vector3d kNoGravity = Eigen::Vector3d::Zero();

// Table 3 masses and Table 2 lengths, recomputed here from the printed percentages (not from the model).
struct ArmByHand {
  double upper_arm_kg, forearm_kg, hand_kg, upper_arm_m, forearm_m, hand_m;
};
ArmByHand arm_by_hand(double stature_m, double mass_kg) {
  const double arm_kg = 0.051 * mass_kg;  // Table 3: total arm 5.1 %
  return {0.549 * arm_kg,    0.333 * arm_kg,    0.118 * arm_kg,
          0.186 * stature_m, 0.146 * stature_m, 0.108 * stature_m};  // Table 2
}

JointVector q_for(std::initializer_list<std::pair<const char*, double>> anatomical_deg) {
  JointVector angle = JointVector::Zero();
  for (const auto& [name, deg] : anatomical_deg) angle(joint_index(name)) = deg * kRadPerDeg;
  return q_from_anatomical(angle);
}

JointVector static_torques(const BodyModel& body, const JointVector& q, const std::vector<LoadSpec>& loads,
                           const Eigen::Vector3d& gravity = kGravityWorld) {
  InverseDynamicsWorkspace ws(body);
  const std::vector<ExternalWrench> wrenches = resolve_loads(body, loads);
  return anatomical_torque(inverse_dynamics(body, q, kZero, kZero, wrenches, ws, gravity));
}

TEST(InverseDynamics, ArmHorizontalWithLoadEqualsSumOfWeightTimesLever) {
  // Arm straight forward (shoulder flexion 90°), 40 N hanging at the hand's centre of mass. Every lever
  // is horizontal, so the torque is Σ m g x with x measured forward from the joint (uniform segments:
  // centres of mass at mid-length).
  const double h = 1.80, m = 80.0, load_n = 40.0;
  const BodyModel body = BodyModel::build({h, m});
  const ArmByHand a = arm_by_hand(h, m);
  const double x_hand = a.upper_arm_m + a.forearm_m + a.hand_m / 2.0;
  const double shoulder =
      kTestGravity * (a.upper_arm_kg * a.upper_arm_m / 2.0 +
                      a.forearm_kg * (a.upper_arm_m + a.forearm_m / 2.0) + a.hand_kg * x_hand) +
      load_n * x_hand;
  const double elbow =
      kTestGravity * (a.forearm_kg * a.forearm_m / 2.0 + a.hand_kg * (a.forearm_m + a.hand_m / 2.0)) +
      load_n * (a.forearm_m + a.hand_m / 2.0);
  const JointVector tau = static_torques(body, q_for({{"right_shoulder_flexion", 90.0}}),
                                         {{"right_hand", {0.0, 0.0, -load_n}, Eigen::Vector3d::Zero()}});
  EXPECT_NEAR(tau(joint_index("right_shoulder_flexion")), shoulder, 1e-9 * shoulder);
  // Gravity and the load would extend the elbow, so the flexors hold it: a positive flexion torque.
  EXPECT_NEAR(tau(joint_index("right_elbow_flexion")), elbow, 1e-9 * elbow);
  // The unloaded left arm hangs: no shoulder or elbow torque.
  EXPECT_NEAR(tau(joint_index("left_shoulder_flexion")), 0.0, 1e-12);
  EXPECT_NEAR(tau(joint_index("left_elbow_flexion")), 0.0, 1e-12);
}

TEST(InverseDynamics, PaperDrillingPostureMatchesHandCalculation) {
  // Ma et al., drilling case: shoulder flexion 30°, elbow flexion 90°, the 5 kg drill split 2.5 kg per hand,
  // on a 50th-percentile male taken as 1.755 m / 78 kg. The upper arm points 30° forward of vertical and
  // the forearm and hand 30° above horizontal. Horizontal levers from the elbow: forearm centre
  // (L_fa/2) cos 30°, hand centre (L_fa + L_h/2) cos 30°; from the shoulder add L_ua sin 30°.
  const double h = 1.755, m = 78.0;
  const BodyModel body = BodyModel::build({h, m});
  const ArmByHand a = arm_by_hand(h, m);
  const double load_n = 2.5 * kTestGravity;
  const double cos30 = std::cos(30.0 * kRadPerDeg), sin30 = std::sin(30.0 * kRadPerDeg);
  const double x_forearm = a.forearm_m / 2.0 * cos30;
  const double x_hand = (a.forearm_m + a.hand_m / 2.0) * cos30;
  const double x_elbow = a.upper_arm_m * sin30;
  const double elbow_load_only = load_n * x_hand;
  const double elbow_with_arm =
      elbow_load_only + kTestGravity * (a.forearm_kg * x_forearm + a.hand_kg * x_hand);
  const double shoulder_load_only = load_n * (x_elbow + x_hand);
  const double shoulder_with_arm = shoulder_load_only + kTestGravity * (a.upper_arm_kg * x_elbow / 2.0 +
                                                                        a.forearm_kg * (x_elbow + x_forearm) +
                                                                        a.hand_kg * (x_elbow + x_hand));
  // The same numbers as the worked reading in docs/sources.md, "The body": 7.45 / 10.30 and
  // 11.46 / 18.92 N·m.
  EXPECT_NEAR(elbow_load_only, 7.45, 0.01);
  EXPECT_NEAR(elbow_with_arm, 10.30, 0.01);
  EXPECT_NEAR(shoulder_load_only, 11.46, 0.01);
  EXPECT_NEAR(shoulder_with_arm, 18.92, 0.01);

  const JointVector q = q_for({{"right_shoulder_flexion", 30.0}, {"right_elbow_flexion", 90.0}});
  const std::vector<LoadSpec> drill{{"right_hand", {0.0, 0.0, -load_n}, Eigen::Vector3d::Zero()}};
  const JointVector with_arm = static_torques(body, q, drill);
  const JointVector load_only = static_torques(body, q, drill, kNoGravity);
  const int shoulder = joint_index("right_shoulder_flexion"), elbow = joint_index("right_elbow_flexion");
  EXPECT_NEAR(load_only(elbow), elbow_load_only, 1e-9);
  EXPECT_NEAR(with_arm(elbow), elbow_with_arm, 1e-9);
  EXPECT_NEAR(load_only(shoulder), shoulder_load_only, 1e-9);
  EXPECT_NEAR(with_arm(shoulder), shoulder_with_arm, 1e-9);
}

TEST(InverseDynamics, GravityTorqueIsGradientOfPotentialEnergy) {
  // Static generalized gravity force G(q) = ∂V/∂q, V = Σ m g z_com from forward kinematics.
  std::mt19937 rng(7);
  const BodyModel body = BodyModel::build({1.70, 70.0});
  InverseDynamicsWorkspace ws(body);
  for (int trial = 0; trial < 3; ++trial) {
    const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
    const JointVector tau = inverse_dynamics(body, q, kZero, kZero, {}, ws);
    constexpr double kStep = 1e-6;
    for (int k = 0; k < kJointCount; ++k) {
      JointVector up = q, down = q;
      up(k) += kStep;
      down(k) -= kStep;
      const double gradient =
          (testing::potential_energy(body, up) - testing::potential_energy(body, down)) / (2 * kStep);
      EXPECT_NEAR(tau(k), gradient, 1e-6) << joint_name(k);
    }
  }
}

TEST(InverseDynamics, PowerEqualsRateOfKineticEnergyWithoutGravity) {
  // Along q(t) = q0 + q̇0 t + ½ q̈0 t², d(KE)/dt at t = 0 equals τ·q̇0 (no gravity, no loads).
  std::mt19937 rng(11);
  const BodyModel body = BodyModel::build({1.80, 85.0});
  InverseDynamicsWorkspace ws(body);
  for (int trial = 0; trial < 3; ++trial) {
    const JointVector q0 = q_from_anatomical(testing::random_anatomical(rng));
    const JointVector qd0 = testing::random_vector(rng, 2.0);
    const JointVector qdd0 = testing::random_vector(rng, 5.0);
    const double power = inverse_dynamics(body, q0, qd0, qdd0, {}, ws, kNoGravity).dot(qd0);
    constexpr double kStep = 1e-5;
    auto energy_at = [&](double t) {
      return testing::kinetic_energy(body, q0 + qd0 * t + 0.5 * qdd0 * t * t, qd0 + qdd0 * t);
    };
    const double rate = (energy_at(kStep) - energy_at(-kStep)) / (2 * kStep);
    EXPECT_NEAR(power, rate, 1e-6 * std::max(1.0, std::abs(rate)));
  }
}

TEST(InverseDynamics, MassMatrixFromColumnsIsSymmetricPositiveDefiniteAndMatchesJacobians) {
  std::mt19937 rng(3);
  const BodyModel body = BodyModel::build({1.65, 60.0});
  InverseDynamicsWorkspace ws(body);
  const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
  Eigen::Matrix<double, kJointCount, kJointCount> mass;
  for (int k = 0; k < kJointCount; ++k) {
    mass.col(k) = inverse_dynamics(body, q, kZero, JointVector::Unit(k), {}, ws, kNoGravity);
  }
  EXPECT_LT((mass - mass.transpose()).norm(), 1e-12 * mass.norm());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kJointCount, kJointCount>> eigen(mass);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  // Second algorithm: M = Σ Jvᵀ m Jv + Jωᵀ I Jω over the segments' centres of mass.
  const testing::MassMatrix from_jacobians = testing::mass_matrix_from_jacobians(body, q);
  EXPECT_LT((mass - from_jacobians).norm(), 1e-10 * mass.norm());
}

TEST(InverseDynamics, MatchesLagrangeEquationsAlongAMotion) {
  // τ = d/dt(∂T/∂q̇) − ∂T/∂q + ∂V/∂q, with ∂T/∂q̇ = M(q) q̇ from the Jacobians, the time derivative taken
  // along q(t) = q0 + q̇0 t + ½ q̈0 t² and ∂T/∂q, ∂V/∂q by central differences. Unlike the power balance,
  // this sees every velocity term, including the gyroscopic ω × Iω whose power is zero.
  std::mt19937 rng(19);
  const BodyModel body = BodyModel::build({1.72, 68.0});
  InverseDynamicsWorkspace ws(body);
  const JointVector q0 = q_from_anatomical(testing::random_anatomical(rng));
  const JointVector qd0 = testing::random_vector(rng, 2.0);
  const JointVector qdd0 = testing::random_vector(rng, 5.0);
  const JointVector tau = inverse_dynamics(body, q0, qd0, qdd0, {}, ws);
  constexpr double kStep = 1e-5;
  auto momentum_at = [&](double t) {
    return JointVector(testing::mass_matrix_from_jacobians(body, q0 + qd0 * t + 0.5 * qdd0 * t * t) *
                       (qd0 + qdd0 * t));
  };
  const JointVector momentum_rate = (momentum_at(kStep) - momentum_at(-kStep)) / (2 * kStep);
  for (int k = 0; k < kJointCount; ++k) {
    JointVector up = q0, down = q0;
    up(k) += kStep;
    down(k) -= kStep;
    const double dT =
        (testing::kinetic_energy(body, up, qd0) - testing::kinetic_energy(body, down, qd0)) / (2 * kStep);
    const double dV =
        (testing::potential_energy(body, up) - testing::potential_energy(body, down)) / (2 * kStep);
    EXPECT_NEAR(tau(k), momentum_rate(k) - dT + dV, 1e-5 * (1.0 + std::abs(tau(k)))) << joint_name(k);
  }
}

TEST(InverseDynamics, ExternalWrenchTorquesEqualJacobianTranspose) {
  // Statically and without gravity the joints hold τ = -Jᵀ [f; n] against a wrench (f, n) at a point.
  std::mt19937 rng(5);
  const BodyModel body = BodyModel::build({1.75, 75.0});
  InverseDynamicsWorkspace ws(body);
  const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
  const BodyPoint point = body_point(body, "left_hand");
  const Eigen::Vector3d force(12.0, -7.0, -30.0), moment(1.5, -2.0, 0.7);
  const std::vector<ExternalWrench> load{{point, force, moment}};
  const JointVector tau = inverse_dynamics(body, q, kZero, kZero, load, ws, kNoGravity);
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << force, moment;
  const JointVector expected = -point_jacobian(body, forward_kinematics(body, q), point).transpose() * wrench;
  EXPECT_LT((tau - expected).norm(), 1e-10 * expected.norm());
}

TEST(InverseDynamics, LeftRightMirrorPosturesGiveMirrorTorques) {
  // Mirror in the sagittal plane: paired limb joints swap sides with the same anatomical angle (the
  // anatomical conventions are side-symmetric); lateral bending and axial rotations change sign; forces
  // map (x, y, z) -> (x, -y, z) and moments, being axial vectors, (x, y, z) -> (-x, y, -z).
  std::mt19937 rng(13);
  const BodyModel body = BodyModel::build({1.75, 75.0});
  const JointVector angle = testing::random_anatomical(rng);
  JointVector mirror = angle;
  const auto& rows = joint_table();
  std::vector<int> partner(kJointCount), sign(kJointCount, 1);
  for (int j = 0; j < kJointCount; ++j) {
    std::string name(rows[j].name);
    partner[j] = j;
    if (name.starts_with("right_")) partner[j] = joint_index("left_" + name.substr(6));
    if (name.starts_with("left_")) partner[j] = joint_index("right_" + name.substr(5));
    if (name.find("lateral_bending") != std::string::npos || name.find("_rotation") != std::string::npos) {
      if (partner[j] == j) sign[j] = -1;
    }
  }
  for (int j = 0; j < kJointCount; ++j) mirror(partner[j]) = sign[j] * angle(j);
  const Eigen::Vector3d force(5.0, 8.0, -20.0), moment(0.4, -0.3, 0.9);
  const std::vector<LoadSpec> loads{{"right_hand", force, moment}};
  const std::vector<LoadSpec> mirrored{
      {"left_hand", {force.x(), -force.y(), force.z()}, {-moment.x(), moment.y(), -moment.z()}}};
  const JointVector tau = static_torques(body, q_from_anatomical(angle), loads);
  const JointVector tau_mirror = static_torques(body, q_from_anatomical(mirror), mirrored);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_NEAR(tau_mirror(partner[j]), sign[j] * tau(j), 1e-9 * (1.0 + std::abs(tau(j)))) << rows[j].name;
  }
}

TEST(InverseDynamics, GravityTorquesScaleWithMassTimesStatureAndForcesWithStature) {
  std::mt19937 rng(17);
  const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
  const BodyModel small = BodyModel::build({1.55, 50.0});
  const BodyModel large = BodyModel::build({1.95, 110.0});
  const std::vector<LoadSpec> none;
  const JointVector ratio_gravity =
      static_torques(large, q, none) - (1.95 * 110.0) / (1.55 * 50.0) * static_torques(small, q, none);
  EXPECT_LT(ratio_gravity.norm(), 1e-10 * static_torques(large, q, none).norm());
  const std::vector<LoadSpec> push{{"right_hand", {-30.0, 5.0, 10.0}, Eigen::Vector3d::Zero()}};
  const JointVector ratio_force =
      static_torques(large, q, push, kNoGravity) - (1.95 / 1.55) * static_torques(small, q, push, kNoGravity);
  EXPECT_LT(ratio_force.norm(), 1e-10 * static_torques(large, q, push, kNoGravity).norm());
}

TEST(InverseDynamics, StandingAtReferenceNeedsNoArmOrTrunkTorque) {
  // Arms hanging straight, trunk upright: every centre of mass above or below the arm and trunk joints.
  const BodyModel body = BodyModel::build({1.75, 75.0});
  const JointVector tau = static_torques(body, body.reference_q(), {});
  for (const char* name : {"lumbar_flexion", "lumbar_lateral_bending", "thoracic_flexion", "neck_flexion",
                           "right_shoulder_flexion", "right_shoulder_abduction", "right_elbow_flexion",
                           "left_shoulder_flexion", "left_elbow_flexion"}) {
    EXPECT_NEAR(tau(joint_index(name)), 0.0, 1e-12) << name;
  }
  // The foot sticks forward of the ankle (segment_table.cpp): holding it up takes a dorsiflexion torque
  // m_foot g L_foot / 2.
  const double foot = 0.157 * 0.089 * 75.0 * kTestGravity * 0.152 * 1.75 / 2.0;
  EXPECT_NEAR(tau(joint_index("right_ankle_dorsiflexion")), foot, 1e-9);
}

}  // namespace
}  // namespace ergopop::models
