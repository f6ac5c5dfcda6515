#pragma once
// The 28 revolute joints of the paper's Table 1 (Ma, Chablat, Bennis et al.) in modified Denavit-Hartenberg
// notation for tree structures (Khalil & Kleinfinger; Khalil & Dombre, "Modeling, identification and control
// of robots", 2002). Frame j is placed relative to its parent frame a(j) by
//   T = Rot(z, γ_j) · Trans(z, b_j) · Rot(x, α_j) · Trans(x, d_j) · Rot(z, θ_j) · Trans(z, r_j),
// with θ_j = q_j for a revolute joint (σ_j = 0; every joint here is revolute).
// Joint indices here are 0-based (Table 1's j = index + 1); names say the anatomical motion.
#include <Eigen/Core>

#include <array>
#include <string_view>

namespace ergopop::models {

inline constexpr int kJointCount = 28;
using JointVector = Eigen::Matrix<double, kJointCount, 1>;

// Parent index of a joint attached to the world frame (Table 1's a(j) = 0).
inline constexpr int kWorldParent = -1;

// One completed row of Table 1. Distances are fractions of stature H (the body scales them).
struct JointRow {
  std::string_view name;
  int parent;  // index of a(j), or kWorldParent
  int u;       // Table 1's u_j: 1 on the rows that open a branch (they carry γ_j, b_j)
  int sigma;   // σ_j: 0 = revolute (all 28)
  double gamma_rad;
  double b_per_h;
  double alpha_rad;
  double d_per_h;
  double r_per_h;
  double q_ini_rad;     // q at the reference posture (anatomical angles all 0)
  int anatomical_sign;  // q = q_ini + anatomical_sign · anatomical angle
  double lower_deg;     // anatomical range of motion, degrees
  double upper_deg;
};

const std::array<JointRow, kJointCount>& joint_table();

// Index of a joint by name (Table 1 order); throws std::invalid_argument listing the valid names.
int joint_index(std::string_view name);
// Name of joint `index` (0-based, Table 1 order); throws std::out_of_range for an index outside [0, 28).
std::string_view joint_name(int index);

// Anatomical angle (0 = standing, arms hanging, elbows straight; positive = flexion, abduction, internal
// rotation, pronation, dorsiflexion, lateral bending to the left, axial rotation to the left) <-> MDH q.
JointVector q_from_anatomical(const JointVector& anatomical_rad);
JointVector anatomical_from_q(const JointVector& q);
// Rates and accelerations only change sign: q̇ = sign · anatomical rate.
JointVector q_rate_from_anatomical(const JointVector& anatomical_rate);
// Torque about the joint axis in the anatomical sense (τ_anat · angle rate = τ_q · q̇): positive means the
// muscles act toward positive anatomical angles (e.g. a shoulder-flexion moment).
JointVector anatomical_torque(const JointVector& torque_q);

}  // namespace ergopop::models
