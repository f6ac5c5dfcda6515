#pragma once
// The minimal valid study the parser tests start from: each test replaces one piece of it to make it invalid
// (or to add what it tests) and checks the message a user would see.
#include <gtest/gtest.h>

#include <string>

#include "studies/input/study_parser.hpp"

namespace ergopop::studies::testing {

inline const std::string kMinimalStudy = R"(name: t
task:
  duration_s: 180
  reporting_interval_s: 30
  state:
    posture_deg: {right_shoulder_flexion: 30, right_elbow_flexion: 90}
    loads:
      - {point: right_hand, force_n: [0, 0, -24.525]}
population:
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3047, cv: 0.2311}
workers: 1000
seed: 7
)";

// kMinimalStudy with the first `from` replaced by `to` (a test failure if `from` is not in it).
inline std::string replaced(const std::string& from, const std::string& to) {
  std::string text = kMinimalStudy;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The message of the `Error` that parsing `text` as the file `file_name` throws, or "" if it parses.
template <class Error>
std::string error_of(const std::string& text, const std::string& file_name) {
  try {
    (void)parse_study(text, file_name);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace ergopop::studies::testing
