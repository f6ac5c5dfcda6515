#include "motion/motion_torques.hpp"

#include "models/inverse_dynamics.hpp"

namespace ergopop::motion {

std::vector<models::JointVector> anatomical_torques(const models::BodyModel& body, const MotionClip& clip,
                                                    const JointRates& rates, models::BodySupport support) {
  models::InverseDynamicsWorkspace ws(body);
  std::vector<models::JointVector> torques(clip.frame_count());
  for (std::size_t i = 0; i < clip.frame_count(); ++i) {
    const std::vector<models::ExternalWrench> loads = models::resolve_loads(body, clip.loads[i]);
    torques[i] = models::anatomical_torque(
        models::inverse_dynamics(body, models::q_from_anatomical(clip.angle_rad[i]),
                                 models::q_rate_from_anatomical(rates.rate_rad_s[i]),
                                 models::q_rate_from_anatomical(rates.acceleration_rad_s2[i]), loads, ws,
                                 models::kGravityWorld, support));
  }
  return torques;
}

std::vector<models::DynamicTorqueBasis> per_frame_torque_basis(const MotionClip& clip,
                                                               const JointRates& rates,
                                                               models::BodySupport support) {
  std::vector<models::DynamicTorqueBasis> basis;
  basis.reserve(clip.frame_count());
  for (std::size_t i = 0; i < clip.frame_count(); ++i) {
    basis.emplace_back(models::q_from_anatomical(clip.angle_rad[i]),
                       models::q_rate_from_anatomical(rates.rate_rad_s[i]),
                       models::q_rate_from_anatomical(rates.acceleration_rad_s2[i]), clip.loads[i], support);
  }
  return basis;
}

}  // namespace ergopop::motion
