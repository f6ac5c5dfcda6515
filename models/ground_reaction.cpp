#include "models/ground_reaction.hpp"

#include <Eigen/Geometry>

namespace ergopop::models {

GroundReaction split_ground_reaction(const Eigen::Vector3d& force_n, const Eigen::Vector3d& moment_origin_nm,
                                     const Eigen::Vector3d& right_contact_world_m,
                                     const Eigen::Vector3d& left_contact_world_m) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d across = right_contact_world_m - left_contact_world_m;
  const Eigen::Vector3d midpoint = 0.5 * (right_contact_world_m + left_contact_world_m);
  const Eigen::Vector3d n = across.cross(up);
  // The moment the ground must supply about the midpoint of the contact points.
  const Eigen::Vector3d moment_mid = moment_origin_nm - midpoint.cross(force_n);
  const double n2 = n.squaredNorm();
  const double delta = n2 > 0.0 ? moment_mid.dot(n) / n2 : 0.0;
  // Σ P_k × F_k = P̄ × F + δ (d × ẑ): the vertical split carries the roll moment, the couples the rest.
  const Eigen::Vector3d couple = 0.5 * (moment_mid - delta * n);
  GroundReaction reaction;
  reaction.right = {right_contact_world_m, 0.5 * force_n + delta * up, couple};
  reaction.left = {left_contact_world_m, 0.5 * force_n - delta * up, couple};
  return reaction;
}

}  // namespace ergopop::models
