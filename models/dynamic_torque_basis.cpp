#include "models/dynamic_torque_basis.hpp"

#include <Eigen/Dense>

#include <array>
#include <stdexcept>

#include "models/inverse_dynamics.hpp"

namespace ergopop::models {
namespace {

// Unit-stature bodies of three masses: their inertial torques are M d₁ + M² d₂ + M³ d₃ for M = 1, 2, 3.
constexpr std::array<double, 3> kReferenceMasses_kg{1.0, 2.0, 3.0};

JointVector inertial_torques(double mass_kg, const JointVector& q, const JointVector& qd,
                             const JointVector& qdd, BodySupport support) {
  const BodyModel body = BodyModel::build({1.0, mass_kg});
  InverseDynamicsWorkspace ws(body);
  return inverse_dynamics(body, q, qd, qdd, {}, ws, Eigen::Vector3d::Zero(), support);
}

}  // namespace

DynamicTorqueBasis::DynamicTorqueBasis(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                                       std::span<const LoadSpec> loads, BodySupport support)
    : held_(q, loads, support) {
  if (!qd.allFinite() || !qdd.allFinite()) {
    throw std::invalid_argument("dynamic torque basis: joint rates and accelerations must be finite");
  }
  Eigen::Matrix3d vandermonde;
  Eigen::Matrix<double, 3, kJointCount> torques;
  for (int k = 0; k < 3; ++k) {
    const double m = kReferenceMasses_kg[k];
    vandermonde.row(k) << m, m * m, m * m * m;
    torques.row(k) = inertial_torques(m, q, qd, qdd, support).transpose();
  }
  const Eigen::Matrix<double, 3, kJointCount> terms = vandermonde.fullPivLu().solve(torques);
  inertial_m_h2_ = terms.row(0).transpose();
  inertial_m2_per_h_ = terms.row(1).transpose();
  inertial_m3_per_h4_ = terms.row(2).transpose();
}

}  // namespace ergopop::models
