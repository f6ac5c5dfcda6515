#include "models/inverse_dynamics.hpp"

#include <Eigen/Geometry>

#include "models/forward_kinematics.hpp"

namespace ergopop::models {
namespace {

// The foot frames (their segments ride on the ankle frames, models/segment_table.cpp).
const int kRightFootFrame = joint_index("right_ankle_dorsiflexion");
const int kLeftFootFrame = joint_index("left_ankle_dorsiflexion");

// A load on link j (given in world axes, at `position` of frame j) is subtracted from what the parent must
// supply to the link.
void subtract_load(const Eigen::Matrix3d& rotation_world, const Eigen::Vector3d& position,
                   const Eigen::Vector3d& force_world, const Eigen::Vector3d& moment_world,
                   Eigen::Vector3d& force, Eigen::Vector3d& moment) {
  const Eigen::Matrix3d to_local = rotation_world.transpose();
  const Eigen::Vector3d f = to_local * force_world;
  force -= f;
  moment -= to_local * moment_world + position.cross(f);
}

}  // namespace

InverseDynamicsWorkspace::InverseDynamicsWorkspace(const BodyModel& /*body: sizes are fixed at 28 joints*/) {}

const JointVector& inverse_dynamics(const BodyModel& body, const JointVector& q, const JointVector& qd,
                                    const JointVector& qdd, std::span<const ExternalWrench> loads,
                                    InverseDynamicsWorkspace& ws, const Eigen::Vector3d& gravity_world,
                                    BodySupport support, std::optional<double> right_couple_share) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  // Forward recursion (parents first, Table 1 order). Gravity enters as an upward acceleration of the
  // world frame, so every link's inertial force also carries its weight.
  for (int j = 0; j < kJointCount; ++j) {
    const JointGeometry& joint = body.joint(j);
    const Eigen::Matrix3d& r = ws.rotation_from_parent_[j] = joint_rotation(joint, q(j));
    const Eigen::Matrix3d rt = r.transpose();
    Eigen::Vector3d w_parent = Eigen::Vector3d::Zero();
    Eigen::Vector3d wd_parent = Eigen::Vector3d::Zero();
    Eigen::Vector3d a_parent = -gravity_world;
    if (joint.parent == kWorldParent) {
      ws.rotation_world_[j] = r;
      ws.origin_world_[j] = joint.origin_in_parent;
    } else {
      const int p = joint.parent;
      ws.rotation_world_[j] = ws.rotation_world_[p] * r;
      ws.origin_world_[j] = ws.origin_world_[p] + ws.rotation_world_[p] * joint.origin_in_parent;
      w_parent = ws.angular_velocity_[p];
      wd_parent = ws.angular_acceleration_[p];
      a_parent = ws.linear_acceleration_[p];
    }
    const Eigen::Vector3d& p_j = joint.origin_in_parent;
    const Eigen::Vector3d w_carried = rt * w_parent;
    ws.angular_velocity_[j] = w_carried + qd(j) * z;
    ws.angular_acceleration_[j] = rt * wd_parent + w_carried.cross(qd(j) * z) + qdd(j) * z;
    ws.linear_acceleration_[j] = rt * (a_parent + wd_parent.cross(p_j) + w_parent.cross(w_parent.cross(p_j)));

    // Newton-Euler equations of link j about its origin.
    const LinkInertia& link = body.link(j);
    const Eigen::Vector3d& w = ws.angular_velocity_[j];
    const Eigen::Vector3d& wd = ws.angular_acceleration_[j];
    const Eigen::Vector3d& ms = link.first_moment_kg_m;
    ws.force_[j] = link.mass_kg * ws.linear_acceleration_[j] + wd.cross(ms) + w.cross(w.cross(ms));
    ws.moment_[j] = link.inertia_origin_kg_m2 * wd + w.cross(link.inertia_origin_kg_m2 * w) +
                    ms.cross(ws.linear_acceleration_[j]);
  }
  // External loads act on the link carrying their point.
  for (const ExternalWrench& load : loads) {
    const int j = load.point.frame;
    subtract_load(ws.rotation_world_[j], load.point.position, load.force_world_n, load.moment_world_nm,
                  ws.force_[j], ws.moment_[j]);
  }
  // Backward recursion (children first): each link hands its wrench to its parent.
  const auto backward = [&] {
    for (int j = kJointCount - 1; j >= 0; --j) {
      ws.torque_(j) = ws.moment_[j].z();
      const int p = body.joint(j).parent;
      if (p == kWorldParent) continue;
      const Eigen::Vector3d f_in_parent = ws.rotation_from_parent_[j] * ws.force_[j];
      ws.force_[p] += f_in_parent;
      ws.moment_[p] +=
          ws.rotation_from_parent_[j] * ws.moment_[j] + body.joint(j).origin_in_parent.cross(f_in_parent);
    }
  };
  ws.ground_reaction_ = {};
  if (support == BodySupport::pelvis) {
    backward();
    return ws.torque_;
  }
  ws.link_force_ = ws.force_;
  ws.link_moment_ = ws.moment_;
  backward();
  // What the world supplies at the root (frame 0, about its origin), in world axes about the world origin:
  // the resultant the ground must supply instead.
  const Eigen::Matrix3d& r0 = ws.rotation_world_[0];
  const Eigen::Vector3d root_force = r0 * ws.force_[0];
  const Eigen::Vector3d root_moment = r0 * ws.moment_[0] + ws.origin_world_[0].cross(root_force);
  const Eigen::Vector3d right_centre = body.segment("right_foot").com_local_m;
  const Eigen::Vector3d left_centre = body.segment("left_foot").com_local_m;
  const auto contact_world = [&](int frame, const Eigen::Vector3d& local) -> Eigen::Vector3d {
    return ws.origin_world_[frame] + ws.rotation_world_[frame] * local;
  };
  const Eigen::Vector3d right_contact = contact_world(kRightFootFrame, right_centre);
  const Eigen::Vector3d left_contact = contact_world(kLeftFootFrame, left_centre);
  ws.ground_reaction_ =
      split_ground_reaction(root_force, root_moment, right_contact, left_contact, right_couple_share);
  // Run back again with the ground reactions as loads on the feet: the root is left with nothing.
  ws.force_ = ws.link_force_;
  ws.moment_ = ws.link_moment_;
  const auto load_foot = [&](int frame, const Eigen::Vector3d& centre, const FootReaction& foot) {
    subtract_load(ws.rotation_world_[frame], centre, foot.force_n, foot.couple_nm, ws.force_[frame],
                  ws.moment_[frame]);
  };
  load_foot(kRightFootFrame, right_centre, ws.ground_reaction_.right);
  load_foot(kLeftFootFrame, left_centre, ws.ground_reaction_.left);
  backward();
  return ws.torque_;
}

}  // namespace ergopop::models
