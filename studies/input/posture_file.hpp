#pragma once
// A posture or full inverse-dynamics state read from YAML: joint angles by name in degrees, optional joint
// velocities and accelerations, and external loads at named body points. Keys (all optional):
//
//   posture_deg:          {right_shoulder_flexion: 30, right_elbow_flexion: 90}   # anatomical, degrees
//   velocity_deg_s:       {right_elbow_flexion: 10}                               # deg/s
//   acceleration_deg_s2:  {right_elbow_flexion: -5}                               # deg/s²
//   loads:
//     - {point: right_hand, force_n: [0, 0, -24.525]}                             # N, world axes
//     - {point: right_hand, force_n: [-24.5, 0, 0], moment_nm: [0, 0, 0]}         # N·m, optional
//
// Joints not named are at 0 (standing, arms hanging), with zero rate and acceleration. World axes: X
// forward, Y left, Z up; gravity is -Z. A load is what the environment applies to the body. Unknown keys,
// unknown joint or point names, non-finite numbers and angles outside a joint's limits (joint_table.cpp)
// are errors naming file:line:col.
#include <string>
#include <vector>

#include "models/body_point.hpp"
#include "models/joint_table.hpp"

namespace ergopop::studies {

using LoadSpec = models::LoadSpec;

struct TaskState {
  models::JointVector angle_rad = models::JointVector::Zero();            // anatomical angles, rad
  models::JointVector velocity_rad_s = models::JointVector::Zero();       // anatomical rates, rad/s
  models::JointVector acceleration_rad_s2 = models::JointVector::Zero();  // anatomical, rad/s²
  std::vector<LoadSpec> loads;

  // The state in MDH coordinates, for models::inverse_dynamics.
  [[nodiscard]] models::JointVector q() const { return models::q_from_anatomical(angle_rad); }
  [[nodiscard]] models::JointVector qd() const { return models::q_rate_from_anatomical(velocity_rad_s); }
  [[nodiscard]] models::JointVector qdd() const {
    return models::q_rate_from_anatomical(acceleration_rad_s2);
  }
};

TaskState load_task_state_file(const std::string& path);

}  // namespace ergopop::studies
