#pragma once
// Static joint torques of a fixed posture and fixed loads as a function of stature H and mass M only.
// Under this body model every segment mass is a fixed fraction of M and every lever arm a fixed fraction
// of H, so gravity torques are H·M·a; forces at body points give H·b; pure external moments do not scale
// and give c:  τ(H, M) = H·(M·a + b) + c.  a, b, c come from full Newton-Euler on reference bodies, once
// per posture; a worker's torques are then a few multiply-adds (docs/architecture.md, "The per-worker
// loop allocates nothing").
//
// Standing (models/ground_reaction.hpp): the feet share the ground's couples s : 1 − s with s = F_Rz / F_z,
// which depends on the worker. At a fixed s everything is linear in the loads, so the torques are
// τ₀ + s·Δτ, both of the form above (τ₀ at s = 0, Δτ = τ(s = 1) − τ₀), and s is the ratio of H·F_Rz and
// H·F_z, both of the form H·(M·a + b) + c too (the lever rule divides moments ∝ H by the feet's spacing ∝ H).
#include <span>

#include "models/body_point.hpp"
#include "models/body_support.hpp"
#include "models/joint_table.hpp"

namespace ergopop::models {

// H·F (N·m) of a vertical ground force F as H·(M·a + b) + c.
struct StaticForceTerms {
  double per_m_kg = 0.0;  // a
  double per_m = 0.0;     // b
  double constant = 0.0;  // c
  [[nodiscard]] double times_stature(double stature_m, double mass_kg) const {
    return stature_m * (mass_kg * per_m_kg + per_m) + constant;
  }
};

class StaticTorqueBasis {
 public:
  // q: MDH joint coordinates (rad); loads by named point; what carries the body. Throws
  // std::invalid_argument on unknown points or non-finite values.
  StaticTorqueBasis(const JointVector& q, std::span<const LoadSpec> loads,
                    BodySupport support = BodySupport::pelvis);

  // The right foot's share of the couples, F_Rz / F_z (models/ground_reaction.hpp, step 3); 0 unless
  // standing. No checks: hot path.
  [[nodiscard]] double couple_share(double stature_m, double mass_kg) const {
    if (!standing_) return 0.0;
    return right_vertical_.times_stature(stature_m, mass_kg) /
           total_vertical_.times_stature(stature_m, mass_kg);
  }
  // Torque of joint `joint` (N·m, sense of q) for a worker of this stature and mass. No checks: hot path.
  [[nodiscard]] double torque_nm(int joint, double stature_m, double mass_kg) const {
    const double base =
        stature_m * (mass_kg * gravity_per_m_kg_(joint) + force_per_m_(joint)) + moment_(joint);
    if (!standing_) return base;
    return base + couple_share(stature_m, mass_kg) *
                      (stature_m * (mass_kg * shift_gravity_per_m_kg_(joint) + shift_force_per_m_(joint)) +
                       shift_moment_(joint));
  }
  [[nodiscard]] JointVector torques(double stature_m, double mass_kg) const {
    JointVector tau = stature_m * (mass_kg * gravity_per_m_kg_ + force_per_m_) + moment_;
    if (standing_)
      tau += couple_share(stature_m, mass_kg) *
             (stature_m * (mass_kg * shift_gravity_per_m_kg_ + shift_force_per_m_) + shift_moment_);
    return tau;
  }

  [[nodiscard]] bool standing() const { return standing_; }
  // τ₀: the torques (pelvis), or those at s = 0 (standing).
  [[nodiscard]] const JointVector& gravity_per_m_kg() const { return gravity_per_m_kg_; }  // a, N·m/(m·kg)
  [[nodiscard]] const JointVector& force_per_m() const { return force_per_m_; }            // b, N·m/m
  [[nodiscard]] const JointVector& moment() const { return moment_; }                      // c, N·m
  // Δτ = τ(s = 1) − τ(s = 0), same units; zero unless standing.
  [[nodiscard]] const JointVector& shift_gravity_per_m_kg() const { return shift_gravity_per_m_kg_; }
  [[nodiscard]] const JointVector& shift_force_per_m() const { return shift_force_per_m_; }
  [[nodiscard]] const JointVector& shift_moment() const { return shift_moment_; }
  // H·F_Rz and H·F_z, the share's numerator and denominator; zero unless standing.
  [[nodiscard]] const StaticForceTerms& right_vertical() const { return right_vertical_; }
  [[nodiscard]] const StaticForceTerms& total_vertical() const { return total_vertical_; }

 private:
  bool standing_ = false;
  JointVector gravity_per_m_kg_;
  JointVector force_per_m_;
  JointVector moment_;
  JointVector shift_gravity_per_m_kg_ = JointVector::Zero();
  JointVector shift_force_per_m_ = JointVector::Zero();
  JointVector shift_moment_ = JointVector::Zero();
  StaticForceTerms right_vertical_;
  StaticForceTerms total_vertical_;
};

}  // namespace ergopop::models
