#include "models/static_torque_basis.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "models/inverse_dynamics.hpp"

namespace ergopop::models {
namespace {

// Two reference bodies of unit stature that differ only in mass: τ₁ = a + b + c, τ₂ = 2a + b + c.
constexpr Anthropometry kUnitBody{1.0, 1.0};
constexpr Anthropometry kDoubleMassBody{1.0, 2.0};

// One evaluation on a reference body: the torques and, standing, the vertical ground forces.
struct Evaluation {
  JointVector torque;
  double right_vertical_n = 0.0;
  double total_vertical_n = 0.0;
};

Evaluation static_torques(const Anthropometry& anthropometry, const JointVector& q,
                          std::span<const LoadSpec> loads, const Eigen::Vector3d& gravity,
                          BodySupport support, std::optional<double> couple_share) {
  const BodyModel body = BodyModel::build(anthropometry);
  const std::vector<ExternalWrench> wrenches = resolve_loads(body, loads);
  InverseDynamicsWorkspace ws(body);
  const JointVector zero = JointVector::Zero();
  Evaluation e;
  e.torque = inverse_dynamics(body, q, zero, zero, wrenches, ws, gravity, support, couple_share);
  e.right_vertical_n = ws.ground_reaction().right.force_n.z();
  e.total_vertical_n = e.right_vertical_n + ws.ground_reaction().left.force_n.z();
  return e;
}

// The terms of H·(M·a + b) + c from the unit body, the doubled mass and the weightless moments (H = 1).
struct Terms {
  JointVector a, b, c;
};
Terms terms_of(const JointVector& unit, const JointVector& doubled, const JointVector& moments) {
  const JointVector a = doubled - unit;
  return {a, unit - a - moments, moments};
}
StaticForceTerms force_terms_of(double unit, double doubled, double moments) {
  const double a = doubled - unit;
  return {a, unit - a - moments, moments};
}

}  // namespace

StaticTorqueBasis::StaticTorqueBasis(const JointVector& q, std::span<const LoadSpec> loads,
                                     BodySupport support)
    : standing_(support == BodySupport::standing) {
  if (!q.allFinite()) throw std::invalid_argument("static torque basis: joint angles must be finite");
  std::vector<LoadSpec> moments_only;
  for (const LoadSpec& load : loads) {
    if (!load.force_world_n.allFinite() || !load.moment_world_nm.allFinite()) {
      throw std::invalid_argument("static torque basis: load at '" + load.point + "' must be finite");
    }
    moments_only.push_back({load.point, Eigen::Vector3d::Zero(), load.moment_world_nm});
  }
  // The three reference evaluations at one share of the couples (standing) or none (pelvis). A pure
  // moment's torque is the same on any body: one weightless evaluation isolates it.
  const auto evaluate = [&](std::optional<double> share) {
    return std::array<Evaluation, 3>{
        static_torques(kUnitBody, q, loads, kGravityWorld, support, share),
        static_torques(kDoubleMassBody, q, loads, kGravityWorld, support, share),
        static_torques(kUnitBody, q, moments_only, Eigen::Vector3d::Zero(), support, share)};
  };
  const std::array<Evaluation, 3> at_zero = evaluate(standing_ ? std::optional<double>(0.0) : std::nullopt);
  const Terms base = terms_of(at_zero[0].torque, at_zero[1].torque, at_zero[2].torque);
  gravity_per_m_kg_ = base.a;
  force_per_m_ = base.b;
  moment_ = base.c;
  if (!standing_) return;
  const std::array<Evaluation, 3> at_one = evaluate(1.0);
  const Terms shift = terms_of(at_one[0].torque - at_zero[0].torque, at_one[1].torque - at_zero[1].torque,
                               at_one[2].torque - at_zero[2].torque);
  shift_gravity_per_m_kg_ = shift.a;
  shift_force_per_m_ = shift.b;
  shift_moment_ = shift.c;
  // At H = 1, H·F is F itself.
  right_vertical_ =
      force_terms_of(at_zero[0].right_vertical_n, at_zero[1].right_vertical_n, at_zero[2].right_vertical_n);
  total_vertical_ =
      force_terms_of(at_zero[0].total_vertical_n, at_zero[1].total_vertical_n, at_zero[2].total_vertical_n);
}

}  // namespace ergopop::models
