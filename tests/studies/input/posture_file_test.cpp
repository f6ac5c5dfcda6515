// Posture/state files: what parses, and that every kind of bad input names file:line:col.
#include "studies/input/posture_file.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "studies/input/task_state_yaml.hpp"
#include "studies/input/yaml_input.hpp"

namespace ergopop::studies {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

TaskState parse(const std::string& text) { return parse_task_state(parse_yaml(text, "p.yaml"), "p.yaml"); }

std::string error_of(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PostureFile, ParsesAnglesRatesAccelerationsAndLoads) {
  const TaskState s = parse(
      "posture_deg: {right_shoulder_flexion: 30, right_elbow_flexion: 90}\n"
      "velocity_deg_s: {left_knee_flexion: -12.5}\n"
      "acceleration_deg_s2: {neck_flexion: 4}\n"
      "loads:\n"
      "  - {point: right_hand, force_n: [0, 0, -24.525]}\n"
      "  - {point: left_wrist, force_n: [-24.5, 0, 0], moment_nm: [0, 1.5, 0]}\n");
  EXPECT_DOUBLE_EQ(s.angle_rad(models::joint_index("right_shoulder_flexion")), 30 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(s.angle_rad(models::joint_index("right_elbow_flexion")), 90 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(s.angle_rad(models::joint_index("left_elbow_flexion")), 0.0);
  EXPECT_DOUBLE_EQ(s.velocity_rad_s(models::joint_index("left_knee_flexion")), -12.5 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(s.acceleration_rad_s2(models::joint_index("neck_flexion")), 4 * kRadPerDeg);
  ASSERT_EQ(s.loads.size(), 2u);
  EXPECT_EQ(s.loads[0].point, "right_hand");
  EXPECT_DOUBLE_EQ(s.loads[0].force_world_n.z(), -24.525);
  EXPECT_TRUE(s.loads[0].moment_world_nm.isZero());
  EXPECT_DOUBLE_EQ(s.loads[1].moment_world_nm.y(), 1.5);
  // MDH coordinates: q = q_ini + sign · angle (joint_table.cpp).
  EXPECT_DOUBLE_EQ(s.q()(models::joint_index("right_elbow_flexion")), -90 * kRadPerDeg);
}

TEST(PostureFile, ErrorsNameFileLineAndColumn) {
  EXPECT_NE(error_of("posture_deg: {right_elbow_flexion: 90}\nspeed: 3\n").find("p.yaml:"),
            std::string::npos);
  // Unknown joint at line 2, column 3.
  const std::string unknown = error_of("posture_deg:\n  right_elbw_flexion: 90\n");
  EXPECT_NE(unknown.find("p.yaml:2:3"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("right_elbow_flexion"), std::string::npos) << unknown;  // lists valid names
  // Outside the documented elbow range [0, 150] degrees, at the value's position (line 1, column 36).
  const std::string range = error_of("posture_deg: {right_elbow_flexion: 170}\n");
  EXPECT_NE(range.find("p.yaml:1:36"), std::string::npos) << range;
  EXPECT_NE(range.find("150"), std::string::npos) << range;
  EXPECT_NE(error_of("velocity_deg_s: {right_elbow_flexion: .nan}\n").find("p.yaml:1:"), std::string::npos);
  EXPECT_NE(error_of("loads: [{point: right_paw, force_n: [0, 0, -1]}]\n").find("right_paw"),
            std::string::npos);
  EXPECT_NE(error_of("loads: [{point: right_hand, force_n: [0, -1]}]\n").find("3 numbers"),
            std::string::npos);
  EXPECT_NE(error_of("loads: [{point: right_hand}]\n").find("force_n"), std::string::npos);
  EXPECT_NE(error_of("loads: [{point: right_hand, force_n: [0, 0, -1], torque: 1}]\n").find("torque"),
            std::string::npos);
  EXPECT_NE(error_of("posture_deg: 30\n").find("p.yaml:1:"), std::string::npos);
  const std::string twice = error_of("posture_deg:\n  neck_flexion: 10\n  neck_flexion: 20\n");
  EXPECT_NE(twice.find("p.yaml:3:3"), std::string::npos) << twice;
}

TEST(PostureFile, MissingFileIsAnErrorNamingIt) {
  try {
    (void)load_task_state_file("/nonexistent/posture.yaml");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/posture.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace ergopop::studies
