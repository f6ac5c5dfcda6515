#include "models/static_torque_basis.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "models/inverse_dynamics.hpp"

namespace ergopop::models {
namespace {

// Two reference bodies of unit stature that differ only in mass: τ₁ = a + b + c, τ₂ = 2a + b + c.
constexpr Anthropometry kUnitBody{1.0, 1.0};
constexpr Anthropometry kDoubleMassBody{1.0, 2.0};

JointVector static_torques(const Anthropometry& anthropometry, const JointVector& q,
                           std::span<const LoadSpec> loads, const Eigen::Vector3d& gravity,
                           BodySupport support) {
  const BodyModel body = BodyModel::build(anthropometry);
  const std::vector<ExternalWrench> wrenches = resolve_loads(body, loads);
  InverseDynamicsWorkspace ws(body);
  const JointVector zero = JointVector::Zero();
  return inverse_dynamics(body, q, zero, zero, wrenches, ws, gravity, support);
}

}  // namespace

StaticTorqueBasis::StaticTorqueBasis(const JointVector& q, std::span<const LoadSpec> loads,
                                     BodySupport support) {
  if (!q.allFinite()) throw std::invalid_argument("static torque basis: joint angles must be finite");
  std::vector<LoadSpec> moments_only;
  for (const LoadSpec& load : loads) {
    if (!load.force_world_n.allFinite() || !load.moment_world_nm.allFinite()) {
      throw std::invalid_argument("static torque basis: load at '" + load.point + "' must be finite");
    }
    moments_only.push_back({load.point, Eigen::Vector3d::Zero(), load.moment_world_nm});
  }
  const JointVector unit = static_torques(kUnitBody, q, loads, kGravityWorld, support);
  const JointVector doubled = static_torques(kDoubleMassBody, q, loads, kGravityWorld, support);
  // A pure moment's torque is the same on any body: one weightless evaluation isolates it.
  moment_ = static_torques(kUnitBody, q, moments_only, Eigen::Vector3d::Zero(), support);
  gravity_per_m_kg_ = doubled - unit;
  force_per_m_ = unit - gravity_per_m_kg_ - moment_;
}

}  // namespace ergopop::models
