#include "models/dynamic_torque_basis.hpp"

#include <Eigen/Dense>

#include <array>
#include <optional>
#include <stdexcept>

#include "models/inverse_dynamics.hpp"

namespace ergopop::models {
namespace {

// Unit-stature bodies of three masses: their inertial torques are M d₁ + M² d₂ + M³ d₃ for M = 1, 2, 3.
constexpr std::array<double, 3> kReferenceMasses_kg{1.0, 2.0, 3.0};

// Per reference mass: the joint torques, then (standing) H·F_Rz and H·F_z (H = 1), one column each.
using InertialColumns = Eigen::Matrix<double, 3, kJointCount + 2>;

Eigen::Matrix<double, 1, kJointCount + 2> inertial_row(double mass_kg, const JointVector& q,
                                                       const JointVector& qd, const JointVector& qdd,
                                                       BodySupport support, std::optional<double> share) {
  const BodyModel body = BodyModel::build({1.0, mass_kg});
  InverseDynamicsWorkspace ws(body);
  Eigen::Matrix<double, 1, kJointCount + 2> row;
  row.head<kJointCount>() =
      inverse_dynamics(body, q, qd, qdd, {}, ws, Eigen::Vector3d::Zero(), support, share).transpose();
  const GroundReaction& ground = ws.ground_reaction();
  row(kJointCount) = ground.right.force_n.z();
  row(kJointCount + 1) = ground.right.force_n.z() + ground.left.force_n.z();
  return row;
}

}  // namespace

DynamicTorqueBasis::DynamicTorqueBasis(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                                       std::span<const LoadSpec> loads, BodySupport support)
    : held_(q, loads, support) {
  if (!qd.allFinite() || !qdd.allFinite()) {
    throw std::invalid_argument("dynamic torque basis: joint rates and accelerations must be finite");
  }
  Eigen::Matrix3d vandermonde;
  for (int k = 0; k < 3; ++k) {
    const double m = kReferenceMasses_kg[k];
    vandermonde.row(k) << m, m * m, m * m * m;
  }
  const auto solve = [&](std::optional<double> share) -> InertialColumns {
    InertialColumns rows;
    for (int k = 0; k < 3; ++k)
      rows.row(k) = inertial_row(kReferenceMasses_kg[k], q, qd, qdd, support, share);
    return vandermonde.fullPivLu().solve(rows);
  };
  const bool standing = support == BodySupport::standing;
  // Standing: the terms at s = 0 (as the held part's τ₀), then those at s = 1 less them.
  const InertialColumns at_zero = solve(standing ? std::optional<double>(0.0) : std::nullopt);
  for (int k = 0; k < 3; ++k) inertial_[k] = at_zero.row(k).head<kJointCount>().transpose();
  if (!standing) return;
  const InertialColumns shift = solve(1.0) - at_zero;
  for (int k = 0; k < 3; ++k) {
    shift_inertial_[k] = shift.row(k).head<kJointCount>().transpose();
    right_vertical_[k] = at_zero(k, kJointCount);
    total_vertical_[k] = at_zero(k, kJointCount + 1);
  }
}

}  // namespace ergopop::models
