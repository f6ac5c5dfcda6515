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
//      forward or back under the feet) and about the vertical (the free moment), shared as couples in the
//      proportion the body's own weight is shared: s to the right foot, 1 − s to the left, with s the lever
//      rule of the body's centre of mass between the contact points (models::body_weight_share_right,
//      clamped to [0, 1]). Without external loads each foot then carries the couple in proportion to its
//      vertical force, so both centres of pressure lie the same distance ahead of their foot's centre as
//      the whole body's does ahead of the feet's line: on the feet whenever the whole body's is. Halving
//      the couple instead (the former rule) put the lightly loaded foot's centre of pressure off the foot in
//      an asymmetric stance (756 N on one foot, 116 N on the other: 11 cm from its centre for 3 cm of
//      whole-body offset, 19 cm, beyond the toe, for 5 cm).
// Every step is linear in (F, M_O) with coefficients set by the contact points and the posture's mass
// distribution alone (s depends on where the segments are, not on the worker's mass, stature or loads), so
// the torques stay in the static basis's family τ = H(M a + b) + c and the dynamic basis's d terms
// (models/static_torque_basis.hpp, models/dynamic_torque_basis.hpp). Moving both contact points fore and aft
// together does not change any leg torque (the couples absorb it); only their lateral positions matter.
// Limits: external loads and inertial forces move the vertical forces but not s, so with a large one-sided
// load a centre of pressure can still leave its foot (no check); no check that both vertical forces push (a
// centre of mass outside the feet gives one foot a pull); no friction cone; the feet are taken where the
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
// contact points (world), the couples shared s : 1 − s with s = right_share (step 3). The contact points
// must be apart horizontally (|n| > 0); when they are not, the roll moment cannot be split and the vertical
// force is halved (δ = 0).
GroundReaction split_ground_reaction(const Eigen::Vector3d& force_n, const Eigen::Vector3d& moment_origin_nm,
                                     const Eigen::Vector3d& right_contact_world_m,
                                     const Eigen::Vector3d& left_contact_world_m, double right_share = 0.5);

// The share s of the body's weight the right foot carries by the lever rule: the horizontal position of the
// centre of mass `centre_of_mass_world_m` projected on the line from the left to the right contact point,
// 0 at the left one, 1 at the right one, clamped to [0, 1]; 0.5 when the contact points are not apart.
double body_weight_share_right(const Eigen::Vector3d& centre_of_mass_world_m,
                               const Eigen::Vector3d& right_contact_world_m,
                               const Eigen::Vector3d& left_contact_world_m);

// The centre of pressure of one foot on the horizontal plane through its contact point: the point where its
// vertical force alone has the horizontal part of its couple, contact + ẑ × C / F_z (world, m). Not finite
// when the foot carries no vertical force.
Eigen::Vector3d centre_of_pressure(const FootReaction& foot);

}  // namespace ergopop::models
