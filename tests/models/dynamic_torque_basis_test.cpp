// The dynamic torque basis τ(H, M) = H (M a + b) + c + M H² d₁ + (M²/H) d₂ + (M³/H⁴) d₃ against full
// Newton-Euler on each body, for moving states.
#include "models/dynamic_torque_basis.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "models/inverse_dynamics.hpp"
#include "tests/models/body_test_support.hpp"

namespace ergopop::models {
namespace {

JointVector full_newton_euler(double stature_m, double mass_kg, const JointVector& q, const JointVector& qd,
                              const JointVector& qdd, const std::vector<LoadSpec>& loads,
                              BodySupport support = BodySupport::pelvis) {
  const BodyModel body = BodyModel::build({stature_m, mass_kg});
  const std::vector<ExternalWrench> wrenches = resolve_loads(body, loads);
  InverseDynamicsWorkspace ws(body);
  return inverse_dynamics(body, q, qd, qdd, wrenches, ws, kGravityWorld, support);
}

TEST(DynamicTorqueBasis, EqualsFullNewtonEulerForSeveralBodiesAndStates) {
  std::mt19937 rng(41);
  const std::vector<LoadSpec> loads{{"right_hand", {-24.5, 3.0, -24.525}, Eigen::Vector3d::Zero()},
                                    {"left_hand", Eigen::Vector3d::Zero(), {0.5, -1.2, 2.0}}};
  for (int state = 0; state < 5; ++state) {
    const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
    const JointVector qd = testing::random_vector(rng, 3.0);    // rad/s: brisk arm movements
    const JointVector qdd = testing::random_vector(rng, 20.0);  // rad/s²
    const DynamicTorqueBasis basis(q, qd, qdd, loads);
    for (const auto& [h, m] : {std::pair{1.50, 45.0}, {1.755, 78.0}, {1.90, 120.0}, {2.05, 62.0}}) {
      const JointVector expected = full_newton_euler(h, m, q, qd, qdd, loads);
      const JointVector fast = basis.torques(h, m);
      const double scale = expected.cwiseAbs().maxCoeff();
      for (int j = 0; j < kJointCount; ++j) {
        EXPECT_NEAR(fast(j), expected(j), 1e-9 * scale) << joint_name(j) << " H=" << h << " M=" << m;
      }
    }
  }
}

// Standing: the feet carry the inertial forces too, and the d terms stay exact.
TEST(DynamicTorqueBasis, StandingEqualsFullNewtonEulerWithGroundReaction) {
  std::mt19937 rng(43);
  const std::vector<LoadSpec> loads{{"right_hand", {-24.5, 3.0, -24.525}, Eigen::Vector3d::Zero()},
                                    {"left_hand", Eigen::Vector3d::Zero(), {0.5, -1.2, 2.0}}};
  for (int state = 0; state < 4; ++state) {
    const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
    const JointVector qd = testing::random_vector(rng, 3.0);
    const JointVector qdd = testing::random_vector(rng, 20.0);
    const DynamicTorqueBasis basis(q, qd, qdd, loads, BodySupport::standing);
    for (const auto& [h, m] : {std::pair{1.50, 45.0}, {1.755, 78.0}, {1.90, 120.0}, {2.05, 62.0}}) {
      const JointVector expected = full_newton_euler(h, m, q, qd, qdd, loads, BodySupport::standing);
      const JointVector fast = basis.torques(h, m);
      const double scale = expected.cwiseAbs().maxCoeff();
      for (int j = 0; j < kJointCount; ++j)
        EXPECT_NEAR(fast(j), expected(j), 1e-9 * scale) << joint_name(j) << " H=" << h << " M=" << m;
    }
  }
}

TEST(DynamicTorqueBasis, AtRestItIsTheStaticBasis) {
  std::mt19937 rng(5);
  const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
  const JointVector zero = JointVector::Zero();
  const DynamicTorqueBasis basis(q, zero, zero, {});
  EXPECT_EQ(
      basis.inertial_m_h2().norm() + basis.inertial_m2_per_h().norm() + basis.inertial_m3_per_h4().norm(),
      0.0);
  const StaticTorqueBasis held(q, {});
  EXPECT_NEAR((basis.torques(1.8, 80.0) - held.torques(1.8, 80.0)).norm(), 0.0, 1e-12);
}

TEST(DynamicTorqueBasis, EveryInertialTermIsNeeded) {
  // The radius and cuboid-depth terms are not negligible: dropping d₂ or d₃ misses Newton-Euler by far more
  // than round-off on a fast movement, so a basis of M·H² alone would be wrong (body_model.cpp's shapes).
  std::mt19937 rng(9);
  const JointVector q = q_from_anatomical(testing::random_anatomical(rng));
  const JointVector qd = testing::random_vector(rng, 3.0);
  const JointVector qdd = testing::random_vector(rng, 20.0);
  const DynamicTorqueBasis basis(q, qd, qdd, {});
  const double m = 78.0, h = 1.755;
  EXPECT_GT((m * m / h) * basis.inertial_m2_per_h().cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_GT((m * m * m / (h * h * h * h)) * basis.inertial_m3_per_h4().cwiseAbs().maxCoeff(), 1e-3);
}

TEST(DynamicTorqueBasis, RejectsNonFiniteRates) {
  const JointVector q = q_from_anatomical(JointVector::Zero());
  JointVector bad = JointVector::Zero();
  bad(4) = std::nan("");
  EXPECT_THROW(DynamicTorqueBasis(q, bad, JointVector::Zero(), {}), std::invalid_argument);
  EXPECT_THROW(DynamicTorqueBasis(q, JointVector::Zero(), bad, {}), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::models
