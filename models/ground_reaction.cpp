#include "models/ground_reaction.hpp"

#include <Eigen/Geometry>

namespace ergopop::models {

GroundReaction split_ground_reaction(const Eigen::Vector3d& force_n, const Eigen::Vector3d& moment_origin_nm,
                                     const Eigen::Vector3d& right_contact_world_m,
                                     const Eigen::Vector3d& left_contact_world_m,
                                     std::optional<double> right_couple_share) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d across = right_contact_world_m - left_contact_world_m;
  const Eigen::Vector3d midpoint = 0.5 * (right_contact_world_m + left_contact_world_m);
  const Eigen::Vector3d n = across.cross(up);
  // The moment the ground must supply about the midpoint of the contact points.
  const Eigen::Vector3d moment_mid = moment_origin_nm - midpoint.cross(force_n);
  const double n2 = n.squaredNorm();
  const double delta = n2 > 0.0 ? moment_mid.dot(n) / n2 : 0.0;
  // Σ P_k × F_k = P̄ × F + δ (d × ẑ): the vertical split carries the roll moment, the couples the rest,
  // shared as the vertical force is (step 3).
  const Eigen::Vector3d couple = moment_mid - delta * n;
  const double right_vertical_n = 0.5 * force_n.z() + delta;
  const double share = right_couple_share.value_or(vertical_share_right(right_vertical_n, force_n.z()));
  GroundReaction reaction;
  reaction.right = {right_contact_world_m, 0.5 * force_n + delta * up, share * couple};
  reaction.left = {left_contact_world_m, 0.5 * force_n - delta * up, (1.0 - share) * couple};
  return reaction;
}

double vertical_share_right(double right_vertical_n, double total_vertical_n) {
  return total_vertical_n != 0.0 ? right_vertical_n / total_vertical_n : 0.5;
}

Eigen::Vector3d centre_of_pressure(const FootReaction& foot) {
  Eigen::Vector3d horizontal = foot.couple_nm;
  horizontal.z() = 0.0;
  return foot.contact_world_m + Eigen::Vector3d::UnitZ().cross(horizontal) / foot.force_n.z();
}

}  // namespace ergopop::models
