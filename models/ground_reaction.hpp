#pragma once
// The split of the ground reaction between the two feet of a standing body (BodySupport::standing).
//
// The ground must supply one resultant wrench, (F, M_O): whatever the fixed pelvis would otherwise supply
// (weight of every segment, inertial forces, every external load, so that the whole body balances). Each foot
// k touches the ground at one contact point P_k, the foot segment's centre (the middle of the foot's axis,
// models/segment_table.cpp), and receives a force F_k at P_k and a couple C_k. With d = P_R − P_L, the
// midpoint P̄ and n = d × ẑ (horizontal, across d) the rule is:
//   1. horizontal forces: half of F's horizontal part each (friction is statically indeterminate;
//      halves keep the split linear in the loads);
//   2. vertical forces: F_z/2 ± δ, with δ = (M_O − P̄ × F)·n / |n|²: the lever rule, so that the moment
//      about the horizontal axis n across the line of the feet (the sideways, "roll" moment) is carried by
//      the vertical forces alone. For vertical loads this is the split by the horizontal position of the
//      centre of mass of the body and its loads between the two contact points (each foot carries half for a
//      symmetric stance);
//   3. the rest of the moment, about the line through the two feet ("pitch", the centre of pressure moving
//      forward or back under the feet) and about the vertical (the free moment), half to each foot as a
//      couple.
// Every step is linear in (F, M_O) with coefficients set by the contact points alone, so the torques stay in
// the static basis's family τ = H(M a + b) + c and the dynamic basis's d terms
// (models/static_torque_basis.hpp, models/dynamic_torque_basis.hpp). Moving both contact points fore and aft
// together does not change any leg torque (the couples absorb it); only their lateral positions matter.
// Limits: no check that each centre of pressure lies under its foot, nor that both vertical forces push
// (a centre of mass outside the feet gives one foot a pull); no friction cone; the feet are taken where the
// posture puts them, flat on a level floor or not.
#include <Eigen/Core>

namespace ergopop::models {

// A foot's share, world axes: a force at its contact point and a couple.
struct FootReaction {
  Eigen::Vector3d contact_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d couple_nm = Eigen::Vector3d::Zero();
};

struct GroundReaction {
  FootReaction right;
  FootReaction left;
};

// Splits the resultant (force_n, moment about the world origin moment_origin_nm) between the feet at the two
// contact points (world). The contact points must be apart horizontally (|n| > 0); when they are not, the
// roll moment cannot be split and the vertical force is halved (δ = 0).
GroundReaction split_ground_reaction(const Eigen::Vector3d& force_n, const Eigen::Vector3d& moment_origin_nm,
                                     const Eigen::Vector3d& right_contact_world_m,
                                     const Eigen::Vector3d& left_contact_world_m);

}  // namespace ergopop::models
