#pragma once
// The small tasks of phases the phase kernels' tests are built from: one shoulder joint under a chosen
// fatigue model, holds of a load in the right hand, rests, and a short swing of the arm as a motion clip.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "models/fatigue_model.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "tests/support/private_temp_folder.hpp"

namespace ergopop::studies::testing {

// The population and the joint; FATIGUE stands for the joint's fatigue model.
inline const char* kPhaseJoints = R"(population:
  female_fraction: 0
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3, cv: 0.2}
    fatigue_model: FATIGUE
workers: 10
seed: 1
)";

inline std::string phase_joints(const std::string& model) {
  std::string text = kPhaseJoints;
  return text.replace(text.find("FATIGUE"), 7, model);
}

// A hold of `force_n` downwards in the right hand, the shoulder at `shoulder_deg`, the elbow at 20°.
inline std::string hold(double duration_s, double force_n, double shoulder_deg) {
  std::ostringstream s;
  s << "    - hold:\n        duration_s: " << duration_s << "\n        state:\n          posture_deg: "
    << "{right_shoulder_flexion: " << shoulder_deg << ", right_elbow_flexion: 20}\n"
    << "          loads:\n            - point: right_hand\n              force_n: [0, 0, " << -force_n
    << "]\n";
  return s.str();
}

inline std::string rest(double duration_s) {
  std::ostringstream s;
  s << "    - rest: {duration_s: " << duration_s << "}\n";
  return s.str();
}

// A short motion clip, written as `stem`.csv in the test's private folder
// (tests/support/private_temp_folder.hpp): the shoulder swings from 20° to 100° and back over 2 s at 50 Hz, 3
// kg in the hand.
inline std::string swing_clip_file(const std::string& stem) {
  const std::filesystem::path path = test_support::private_temp_folder().path() / (stem + ".csv");
  std::ofstream out(path);
  out << "time_s,right_shoulder_flexion,right_elbow_flexion,right_hand_force_z_n\n";
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.02 * i;
    out << t << "," << 60.0 - 40.0 * std::cos(M_PI * t) << ",30," << -29.43 << "\n";
  }
  return path.string();
}

// `phases` (hold(), rest(), motion lines) under `cycle` ("  cycle: {repeat: n}\n"), reported every
// `interval_s`, with the shoulder under `model`; `joint_lines` are added to the joint's entry.
inline Study phase_study(const std::string& phases, const std::string& cycle, const std::string& model,
                         double interval_s, const std::string& joint_lines = "") {
  std::string joints = phase_joints(model);
  const std::string model_line = "    fatigue_model: " + model + "\n";
  joints.insert(joints.find(model_line) + model_line.size(), joint_lines);
  std::ostringstream s;
  s << "name: t\ntask:\n  reporting_interval_s: " << interval_s << "\n  phases:\n"
    << phases << cycle << joints;
  return parse_study(s.str(), "t.yaml");
}

// The second algorithm's input: the whole task's steps, cycle after cycle (the last cut at the task's end),
// as the relative loads |τ|/S of joint 0 for the body factors `body` and strength `strength_nm`.
inline std::vector<models::LoadSegment> expanded_history(const Study& study, const PhaseTaskModel& model,
                                                         const TorqueCoefficients& body, double strength_nm) {
  std::vector<models::LoadSegment> history;
  double elapsed = 0.0;
  const double end = study.task.duration_s;
  while (elapsed < end - 1e-12) {
    for (std::size_t s = 0; s < model.step_count() && elapsed < end - 1e-12; ++s) {
      const double tau = model.torque_nm(0, s, body);
      const double duration = std::min(model.step_duration_s()[s], end - elapsed);
      history.push_back({duration, std::abs(tau) / strength_nm});
      elapsed += duration;
    }
  }
  return history;
}

}  // namespace ergopop::studies::testing
