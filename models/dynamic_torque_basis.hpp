#pragma once
// Joint torques of one moving state (q, q̇, q̈ and loads: a frame of a recorded motion) as a function of
// stature H and mass M only, extending models/static_torque_basis.hpp to the inertial terms.
//
// Newton-Euler is linear in each link's inertial parameters (mass, first moment, inertia) once the motion is
// fixed, and under this body model those parameters are fixed functions of H and M (models/body_model.cpp):
// masses ∝ M; centres of mass and lever arms ∝ H, so m·c ∝ M·H and the parallel-axis and length terms of the
// inertias ∝ M·H²; but a cylinder's radius comes from its mass and density, r² = m/(ρπL) ∝ M/H, so its
// m·r² terms scale as M²/H, and a torso cuboid's depth d = m/(ρ·L·w) ∝ M/H², so its m·d² terms as M³/H⁴.
// Angular velocities and accelerations do not depend on the body, linear accelerations scale with H. Hence
// exactly
//   τ(H, M) = H·(M·a + b) + c                       (gravity, forces at points, pure moments: the static
//   basis)
//           + M·H²·d₁ + (M²/H)·d₂ + (M³/H⁴)·d₃       (the inertial terms of q̇ and q̈)
// The d terms come from three weightless, unloaded Newton-Euler evaluations on unit-stature bodies of mass
// 1, 2 and 3 kg (τ = M d₁ + M² d₂ + M³ d₃, a 3×3 Vandermonde system); a worker's torques are then a few
// multiply-adds per joint. Full Newton-Euler stays the reference route (tests hold the two equal).
#include <span>

#include "models/static_torque_basis.hpp"

namespace ergopop::models {

class DynamicTorqueBasis {
 public:
  // MDH coordinates q (rad), rates q̇ (rad/s), accelerations q̈ (rad/s²), loads by named point, what
  // carries the body (with BodySupport::standing the feet also carry the inertial forces). Throws
  // std::invalid_argument on unknown points or non-finite values.
  DynamicTorqueBasis(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                     std::span<const LoadSpec> loads, BodySupport support = BodySupport::pelvis);

  // Torques (N·m, sense of q, Table 1 order) for a worker of this stature and mass. No checks: hot path.
  [[nodiscard]] JointVector torques(double stature_m, double mass_kg) const {
    const double m_h2 = mass_kg * stature_m * stature_m;
    const double m2_per_h = mass_kg * mass_kg / stature_m;
    const double h2 = stature_m * stature_m;
    const double m3_per_h4 = mass_kg * mass_kg * mass_kg / (h2 * h2);
    return held_.torques(stature_m, mass_kg) + m_h2 * inertial_m_h2_ + m2_per_h * inertial_m2_per_h_ +
           m3_per_h4 * inertial_m3_per_h4_;
  }

  [[nodiscard]] const StaticTorqueBasis& held() const { return held_; }              // a, b, c
  [[nodiscard]] const JointVector& inertial_m_h2() const { return inertial_m_h2_; }  // d₁, N·m/(kg·m²)
  [[nodiscard]] const JointVector& inertial_m2_per_h() const { return inertial_m2_per_h_; }    // d₂
  [[nodiscard]] const JointVector& inertial_m3_per_h4() const { return inertial_m3_per_h4_; }  // d₃

 private:
  StaticTorqueBasis held_;
  JointVector inertial_m_h2_;
  JointVector inertial_m2_per_h_;
  JointVector inertial_m3_per_h4_;
};

}  // namespace ergopop::models
