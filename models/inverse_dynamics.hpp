#pragma once
// Recursive Newton-Euler inverse dynamics for tree structures in modified DH (Khalil & Dombre 2002,
// "Modeling, identification and control of robots"; Khalil & Kleinfinger 1986 for the tree notation).
// The root frame's parent is the world. With BodySupport::pelvis (the default) the pelvis is held in place
// and the torques are those the joints must produce to follow q(t) under gravity and the external loads,
// with the legs hanging. With BodySupport::standing the wrench the world would supply at the pelvis is
// instead supplied by the ground at the feet (split by models/ground_reaction.hpp) and the recursion is run
// back again with those reactions as loads on the feet: the root then carries nothing and the leg torques
// are those of a standing person.
#include <Eigen/Core>

#include <array>
#include <optional>
#include <span>

#include "models/body_model.hpp"
#include "models/body_point.hpp"
#include "models/body_support.hpp"
#include "models/ground_reaction.hpp"

namespace ergopop::models {

// Gravity vector in the world: 9.81 m/s² along -Z.
inline const Eigen::Vector3d kGravityWorld{0.0, 0.0, -kGravity_m_s2};

// Per-thread scratch memory of the recursion: fixed size, so a call never allocates.
class InverseDynamicsWorkspace {
 public:
  explicit InverseDynamicsWorkspace(const BodyModel& body);

  // The ground reaction of the last standing call (zero after a pelvis-supported one).
  [[nodiscard]] const GroundReaction& ground_reaction() const { return ground_reaction_; }

  // After a call: the force (N, world axes) that joint `j`'s parent exerts on link j and everything it
  // carries (the net force the joint transmits), and frame j's origin and orientation in the world.
  [[nodiscard]] Eigen::Vector3d force_from_parent_world(int j) const {
    return rotation_world_[j] * force_[j];
  }
  [[nodiscard]] const Eigen::Vector3d& origin_world(int j) const { return origin_world_[j]; }
  [[nodiscard]] const Eigen::Matrix3d& rotation_world(int j) const { return rotation_world_[j]; }

 private:
  friend const JointVector& inverse_dynamics(const BodyModel&, const JointVector&, const JointVector&,
                                             const JointVector&, std::span<const ExternalWrench>,
                                             InverseDynamicsWorkspace&, const Eigen::Vector3d&, BodySupport,
                                             std::optional<double>);
  std::array<Eigen::Matrix3d, kJointCount> rotation_from_parent_;  // ^{a(j)}R_j
  std::array<Eigen::Matrix3d, kJointCount> rotation_world_;        // ^0R_j, for loads given in world axes
  std::array<Eigen::Vector3d, kJointCount> angular_velocity_;      // ω_j, frame j
  std::array<Eigen::Vector3d, kJointCount> angular_acceleration_;  // ω̇_j, frame j
  std::array<Eigen::Vector3d, kJointCount> linear_acceleration_;   // of the origin, minus gravity, frame j
  std::array<Eigen::Vector3d, kJointCount> force_;                 // f_j exerted on link j by its parent
  std::array<Eigen::Vector3d, kJointCount> moment_;                // n_j about origin j
  std::array<Eigen::Vector3d, kJointCount> origin_world_;          // origin of frame j, world
  std::array<Eigen::Vector3d, kJointCount> link_force_;            // link j's own net force, before the
  std::array<Eigen::Vector3d, kJointCount> link_moment_;           // backward pass (standing runs it twice)
  GroundReaction ground_reaction_;
  JointVector torque_ = JointVector::Zero();
};

// Joint torques τ (N·m, about each joint's z axis in the sense of q, Table 1 order) for joint coordinates q
// (rad, MDH), rates q̇ (rad/s) and accelerations q̈ (rad/s²), with `loads` acting on the body. Returns a
// reference into `ws`, valid until its next use. `gravity_world` defaults to kGravityWorld; pass zero to
// study the inertial terms alone. `support` says what carries the body (models/body_support.hpp).
// `right_couple_share` (standing only): the share of the ground's couples the right foot takes, fixed, as
// the torque bases evaluate the two ends s = 0 and s = 1 (models/static_torque_basis.hpp); by default the
// right foot's share of the vertical force (models/ground_reaction.hpp, step 3).
const JointVector& inverse_dynamics(const BodyModel& body, const JointVector& q, const JointVector& qd,
                                    const JointVector& qdd, std::span<const ExternalWrench> loads,
                                    InverseDynamicsWorkspace& ws,
                                    const Eigen::Vector3d& gravity_world = kGravityWorld,
                                    BodySupport support = BodySupport::pelvis,
                                    std::optional<double> right_couple_share = std::nullopt);

}  // namespace ergopop::models
