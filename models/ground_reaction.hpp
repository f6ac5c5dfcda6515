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
//      proportion the vertical force is shared: s = F_Rz / F_z to the right foot, 1 − s to the left
//      (vertical_share_right). Each foot's centre of pressure is then the same distance from its contact
//      point as the whole body's is from the feet's line, C_h / F_z, whatever the loads: with feet of the
//      same size both are on their feet exactly when the whole body's centre of pressure is within one
//      foot's extent of the line, and no other split can then do better (Σ F_kz·o_k = C_h bounds the
//      offsets o_k: if |C_h / F_z| exceeds a foot's half-length, one centre of pressure must leave its
//      foot; nor can any split balance a stance in which one vertical force pulls, F_kz < 0). Sharing the
//      couples by the body's own weight instead (the former rule) kept them on the feet without external
//      loads, where it is the same split, but not under large one-sided loads; halving them (the rule
//      before that) put the lightly loaded foot's centre of pressure off the foot in an asymmetric stance
//      (756 N on one foot, 116 N on the other: 11 cm from its centre for 3 cm of whole-body offset).
// Steps 1 and 2 are linear in (F, M_O) with coefficients set by the contact points alone, so the forces and
// the torques at a fixed share stay in the static basis's family τ = H(M a + b) + c and the dynamic basis's
// d terms (models/static_torque_basis.hpp, models/dynamic_torque_basis.hpp); the share s is the ratio of two
// members of the same family (H·F_Rz over H·F_z), so a worker's torques are τ₀ + s·Δτ with τ₀ the torques at
// s = 0 and Δτ = τ(s = 1) − τ₀, both bases. Moving both contact points fore and aft together does not change
// any leg torque (the couples absorb it); only their lateral positions matter.
// Limits: no friction cone; the feet are taken where the posture puts them, flat on a level floor or not;
// whether a stance is in balance is a question for the caller (centre_of_pressure, each foot's size).
#include <Eigen/Core>

#include <optional>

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
// contact points (world), the couples shared s : 1 − s with s = right_couple_share when given (the bases'
// route, models/static_torque_basis.hpp: torques are linear in s), else the right foot's share of the
// vertical force (step 3). The contact points must be apart horizontally (|n| > 0); when they are not, the
// roll moment cannot be split and the vertical force is halved (δ = 0).
GroundReaction split_ground_reaction(const Eigen::Vector3d& force_n, const Eigen::Vector3d& moment_origin_nm,
                                     const Eigen::Vector3d& right_contact_world_m,
                                     const Eigen::Vector3d& left_contact_world_m,
                                     std::optional<double> right_couple_share = std::nullopt);

// Step 3's share of the couples: F_Rz / F_z, the right foot's share of the vertical force (not clamped: a
// foot that pulls gives s outside [0, 1], a stance out of balance); 0.5 when F_z is 0.
double vertical_share_right(double right_vertical_n, double total_vertical_n);

// The centre of pressure of one foot on the horizontal plane through its contact point: the point where its
// vertical force alone has the horizontal part of its couple, contact + ẑ × C / F_z (world, m). Not finite
// when the foot carries no vertical force.
Eigen::Vector3d centre_of_pressure(const FootReaction& foot);

}  // namespace ergopop::models
