#include "models/ground_reaction.hpp"

#include <algorithm>

#include <Eigen/Geometry>

namespace ergopop::models {

GroundReaction split_ground_reaction(const Eigen::Vector3d& force_n, const Eigen::Vector3d& moment_origin_nm,
                                     const Eigen::Vector3d& right_contact_world_m,
                                     const Eigen::Vector3d& left_contact_world_m, double right_share) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d across = right_contact_world_m - left_contact_world_m;
  const Eigen::Vector3d midpoint = 0.5 * (right_contact_world_m + left_contact_world_m);
  const Eigen::Vector3d n = across.cross(up);
  // The moment the ground must supply about the midpoint of the contact points.
  const Eigen::Vector3d moment_mid = moment_origin_nm - midpoint.cross(force_n);
  const double n2 = n.squaredNorm();
  const double delta = n2 > 0.0 ? moment_mid.dot(n) / n2 : 0.0;
  // Σ P_k × F_k = P̄ × F + δ (d × ẑ): the vertical split carries the roll moment, the couples the rest,
  // shared as the body's weight is.
  const Eigen::Vector3d couple = moment_mid - delta * n;
  GroundReaction reaction;
  reaction.right = {right_contact_world_m, 0.5 * force_n + delta * up, right_share * couple};
  reaction.left = {left_contact_world_m, 0.5 * force_n - delta * up, (1.0 - right_share) * couple};
  return reaction;
}

double body_weight_share_right(const Eigen::Vector3d& centre_of_mass_world_m,
                               const Eigen::Vector3d& right_contact_world_m,
                               const Eigen::Vector3d& left_contact_world_m) {
  Eigen::Vector3d across = right_contact_world_m - left_contact_world_m;
  across.z() = 0.0;
  const double d2 = across.squaredNorm();
  if (!(d2 > 0.0)) return 0.5;
  Eigen::Vector3d from_left = centre_of_mass_world_m - left_contact_world_m;
  from_left.z() = 0.0;
  return std::clamp(from_left.dot(across) / d2, 0.0, 1.0);
}

Eigen::Vector3d centre_of_pressure(const FootReaction& foot) {
  Eigen::Vector3d horizontal = foot.couple_nm;
  horizontal.z() = 0.0;
  return foot.contact_world_m + Eigen::Vector3d::UnitZ().cross(horizontal) / foot.force_n.z();
}

}  // namespace ergopop::models
