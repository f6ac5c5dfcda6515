// The static torque basis τ(H, M) = H (M a + b) + c against full Newton-Euler on each body.
#include "models/static_torque_basis.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "models/inverse_dynamics.hpp"
#include "tests/models/body_test_support.hpp"

namespace ergopop::models {
namespace {

JointVector full_newton_euler(double stature_m, double mass_kg, const JointVector& q,
                              const std::vector<LoadSpec>& loads, BodySupport support = BodySupport::pelvis) {
  const BodyModel body = BodyModel::build({stature_m, mass_kg});
  const std::vector<ExternalWrench> wrenches = resolve_loads(body, loads);
  InverseDynamicsWorkspace ws(body);
  const JointVector zero = JointVector::Zero();
  return inverse_dynamics(body, q, zero, zero, wrenches, ws, kGravityWorld, support);
}

TEST(StaticTorqueBasis, EqualsFullNewtonEulerForSeveralBodies) {
  std::mt19937 rng(23);
  const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
  // Forces at two points and a pure moment (which does not scale with H and takes the basis's c term).
  const std::vector<LoadSpec> loads{{"right_hand", {-24.5, 3.0, -24.525}, Eigen::Vector3d::Zero()},
                                    {"left_elbow", {0.0, 10.0, -5.0}, Eigen::Vector3d::Zero()},
                                    {"left_hand", Eigen::Vector3d::Zero(), {0.5, -1.2, 2.0}}};
  const StaticTorqueBasis basis(q, loads);
  for (const auto& [h, m] : {std::pair{1.50, 45.0}, {1.755, 78.0}, {1.90, 120.0}, {2.05, 62.0}}) {
    const JointVector expected = full_newton_euler(h, m, q, loads);
    const JointVector fast = basis.torques(h, m);
    const double scale = expected.cwiseAbs().maxCoeff();
    for (int j = 0; j < kJointCount; ++j) {
      EXPECT_NEAR(fast(j), expected(j), 1e-9 * scale) << joint_name(j) << " H=" << h << " M=" << m;
      EXPECT_DOUBLE_EQ(basis.torque_nm(j, h, m), fast(j));
    }
  }
}

// Standing on the feet (models/ground_reaction.hpp): at a fixed share of the couples the ground reaction is
// linear in the loads with coefficients fixed by the contact points, and the share F_Rz / F_z is a ratio of
// two members of the basis's family, so τ₀ + s·Δτ stays exact although s differs from worker to worker.
TEST(StaticTorqueBasis, StandingEqualsFullNewtonEulerWithGroundReaction) {
  std::mt19937 rng(29);
  const std::vector<LoadSpec> loads{{"right_hand", {-24.5, 3.0, -24.525}, Eigen::Vector3d::Zero()},
                                    {"left_elbow", {0.0, 10.0, -5.0}, Eigen::Vector3d::Zero()},
                                    {"left_hand", Eigen::Vector3d::Zero(), {0.5, -1.2, 2.0}}};
  for (int trial = 0; trial < 3; ++trial) {
    const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
    const StaticTorqueBasis basis(q, loads, BodySupport::standing);
    EXPECT_GT(std::abs(basis.couple_share(1.50, 45.0) - basis.couple_share(1.90, 120.0)), 1e-3);
    for (const auto& [h, m] : {std::pair{1.50, 45.0}, {1.755, 78.0}, {1.90, 120.0}, {2.05, 62.0}}) {
      const JointVector expected = full_newton_euler(h, m, q, loads, BodySupport::standing);
      const JointVector fast = basis.torques(h, m);
      const double scale = expected.cwiseAbs().maxCoeff();
      for (int j = 0; j < kJointCount; ++j)
        EXPECT_NEAR(fast(j), expected(j), 1e-9 * scale) << joint_name(j) << " H=" << h << " M=" << m;
      // The support changes the leg torques, not the arms'.
      const JointVector hanging = full_newton_euler(h, m, q, loads);
      EXPECT_NEAR(fast(joint_index("right_elbow_flexion")), hanging(joint_index("right_elbow_flexion")),
                  1e-9 * scale);
      EXPECT_GT(
          std::abs(fast(joint_index("right_knee_flexion")) - hanging(joint_index("right_knee_flexion"))),
          1.0);
    }
  }
}

TEST(StaticTorqueBasis, TermsSeparateGravityForcesAndMoments) {
  const JointVector q = q_from_anatomical(JointVector::Zero());
  // A pure moment about world Y at the right hand: only c, and the right shoulder's flexion axis (world Y at
  // the reference posture) holds it whatever the body.
  const StaticTorqueBasis moment_only(
      q, std::vector<LoadSpec>{{"right_hand", Eigen::Vector3d::Zero(), {0.0, 3.0, 0.0}}});
  EXPECT_NEAR(std::abs(moment_only.moment()(joint_index("right_shoulder_flexion"))), 3.0, 1e-12);
  EXPECT_NEAR(moment_only.force_per_m().norm(), 0.0, 1e-12);
  // No loads: b = c = 0 and a is the unit body's gravity torque.
  const StaticTorqueBasis unloaded(q, {});
  EXPECT_NEAR(unloaded.force_per_m().norm() + unloaded.moment().norm(), 0.0, 1e-12);
  EXPECT_GT(unloaded.gravity_per_m_kg().norm(), 0.0);
}

TEST(StaticTorqueBasis, RejectsUnknownPointsAndNonFiniteInput) {
  const JointVector q = q_from_anatomical(JointVector::Zero());
  EXPECT_THROW(
      StaticTorqueBasis(q, std::vector<LoadSpec>{{"right_paw", {0, 0, -1}, Eigen::Vector3d::Zero()}}),
      std::invalid_argument);
  JointVector bad = q;
  bad(3) = std::nan("");
  EXPECT_THROW(StaticTorqueBasis(bad, {}), std::invalid_argument);
  EXPECT_THROW(
      StaticTorqueBasis(q, std::vector<LoadSpec>{{"right_hand", {0, 0, INFINITY}, Eigen::Vector3d::Zero()}}),
      std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
