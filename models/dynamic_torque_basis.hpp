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
//
// Standing, as in the static basis: τ = τ₀ + s·Δτ with s = H·F_Rz / H·F_z, each of τ₀, Δτ, H·F_Rz and H·F_z
// the six terms above (the inertial forces ∝ M·H, so H·F_z's inertial part is M·H²·d₁; the lever rule's
// inertial moments over the feet's spacing give the three d terms).
#include <array>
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

  // The inertial body factors M·H², M²/H, M³/H⁴.
  [[nodiscard]] static std::array<double, 3> inertial_factors(double stature_m, double mass_kg) {
    const double h2 = stature_m * stature_m;
    return {mass_kg * h2, mass_kg * mass_kg / stature_m, mass_kg * mass_kg * mass_kg / (h2 * h2)};
  }

  // The right foot's share of the couples F_Rz / F_z; 0 unless standing. No checks: hot path.
  [[nodiscard]] double couple_share(double stature_m, double mass_kg) const {
    if (!held_.standing()) return 0.0;
    const std::array<double, 3> f = inertial_factors(stature_m, mass_kg);
    double right = held_.right_vertical().times_stature(stature_m, mass_kg);
    double total = held_.total_vertical().times_stature(stature_m, mass_kg);
    for (int k = 0; k < 3; ++k) {
      right += f[k] * right_vertical_[k];
      total += f[k] * total_vertical_[k];
    }
    return right / total;
  }

  // Torques (N·m, sense of q, Table 1 order) for a worker of this stature and mass. No checks: hot path.
  [[nodiscard]] JointVector torques(double stature_m, double mass_kg) const {
    const std::array<double, 3> f = inertial_factors(stature_m, mass_kg);
    JointVector tau = stature_m * (mass_kg * held_.gravity_per_m_kg() + held_.force_per_m()) +
                      held_.moment() + f[0] * inertial_[0] + f[1] * inertial_[1] + f[2] * inertial_[2];
    if (held_.standing()) {
      const JointVector shift =
          stature_m * (mass_kg * held_.shift_gravity_per_m_kg() + held_.shift_force_per_m()) +
          held_.shift_moment() + f[0] * shift_inertial_[0] + f[1] * shift_inertial_[1] +
          f[2] * shift_inertial_[2];
      tau += couple_share(stature_m, mass_kg) * shift;
    }
    return tau;
  }

  // a, b, c, their shift and the vertical forces' static terms (standing: τ₀ at s = 0).
  [[nodiscard]] const StaticTorqueBasis& held() const { return held_; }
  [[nodiscard]] const JointVector& inertial_m_h2() const { return inertial_[0]; }      // d₁, N·m/(kg·m²)
  [[nodiscard]] const JointVector& inertial_m2_per_h() const { return inertial_[1]; }  // d₂
  [[nodiscard]] const JointVector& inertial_m3_per_h4() const { return inertial_[2]; }  // d₃
  // Standing: Δτ's d₁, d₂, d₃, and H·F_Rz's and H·F_z's (zero otherwise).
  [[nodiscard]] const std::array<JointVector, 3>& shift_inertial() const { return shift_inertial_; }
  [[nodiscard]] const std::array<double, 3>& right_vertical_inertial() const { return right_vertical_; }
  [[nodiscard]] const std::array<double, 3>& total_vertical_inertial() const { return total_vertical_; }

 private:
  StaticTorqueBasis held_;
  std::array<JointVector, 3> inertial_;
  std::array<JointVector, 3> shift_inertial_{JointVector::Zero(), JointVector::Zero(), JointVector::Zero()};
  std::array<double, 3> right_vertical_{};
  std::array<double, 3> total_vertical_{};
};

}  // namespace ergopop::models
