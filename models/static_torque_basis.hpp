#pragma once
// Static joint torques of a fixed posture and fixed loads as a function of stature H and mass M only.
// Under this body model every segment mass is a fixed fraction of M and every lever arm a fixed fraction
// of H, so gravity torques are H·M·a; forces at body points give H·b; pure external moments do not scale
// and give c:  τ(H, M) = H·(M·a + b) + c.  a, b, c come from full Newton-Euler on reference bodies, once
// per posture; a worker's torques are then a few multiply-adds (docs/architecture.md, "The per-worker
// loop allocates nothing").
#include <span>

#include "models/body_point.hpp"
#include "models/body_support.hpp"
#include "models/joint_table.hpp"

namespace ergopop::models {

class StaticTorqueBasis {
 public:
  // q: MDH joint coordinates (rad); loads by named point; what carries the body. Throws
  // std::invalid_argument on unknown points or non-finite values. With BodySupport::standing the ground
  // reaction is linear in the loads with coefficients set by the contact points (∝ H), so the torques keep
  // this form exactly (models/ground_reaction.hpp).
  StaticTorqueBasis(const JointVector& q, std::span<const LoadSpec> loads,
                    BodySupport support = BodySupport::pelvis);

  // Torque of joint `joint` (N·m, sense of q) for a worker of this stature and mass. No checks: hot path.
  [[nodiscard]] double torque_nm(int joint, double stature_m, double mass_kg) const {
    return stature_m * (mass_kg * gravity_per_m_kg_(joint) + force_per_m_(joint)) + moment_(joint);
  }
  [[nodiscard]] JointVector torques(double stature_m, double mass_kg) const {
    return stature_m * (mass_kg * gravity_per_m_kg_ + force_per_m_) + moment_;
  }

  [[nodiscard]] const JointVector& gravity_per_m_kg() const { return gravity_per_m_kg_; }  // a, N·m/(m·kg)
  [[nodiscard]] const JointVector& force_per_m() const { return force_per_m_; }            // b, N·m/m
  [[nodiscard]] const JointVector& moment() const { return moment_; }                      // c, N·m

 private:
  JointVector gravity_per_m_kg_;
  JointVector force_per_m_;
  JointVector moment_;
};

}  // namespace ergopop::models
