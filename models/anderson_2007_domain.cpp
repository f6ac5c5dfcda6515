#include "models/anderson_2007_domain.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ergopop::models {
AngleRange anderson_2007_angle_range(JointAction action) {
  switch (action) {
    case JointAction::hip_extension:
    case JointAction::hip_flexion:
      return {-0.5, 1.3};
    case JointAction::knee_extension:
    case JointAction::knee_flexion:
      return {0.0, 1.8};
    case JointAction::ankle_dorsiflexion:
    case JointAction::ankle_plantarflexion:
      return {-0.6, 0.5};
    default:
      throw std::invalid_argument("Anderson 2007 has no angle range for '" + std::string(to_string(action)) +
                                  "'");
  }
}

double anderson_2007_angle_in_range(JointAction action, double angle_rad) {
  const AngleRange range = anderson_2007_angle_range(action);
  return std::clamp(angle_rad, range.lower_rad, range.upper_rad);
}

}  // namespace ergopop::models
