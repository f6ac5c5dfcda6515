// The posture drawing (reports/stick_figure.hpp) against a hand calculation: in the drilling posture
// (shoulder flexion 30°, elbow flexion 90°, docs/cli.md) the right upper arm points 30° forward of straight
// down, (sin 30°, 0, −cos 30°), and the forearm 120°, (sin 120°, 0, −cos 120°), in world axes X forward, Z
// up; segments keep their length; each load is drawn once per view.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/forward_kinematics.hpp"
#include "models/joint_table.hpp"
#include "models/segment_table.hpp"
#include "reports/stick_figure.hpp"

namespace ergopop::reports {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::size_t segment_index(std::string_view name) {
  for (std::size_t i = 0; i < models::kSegmentCount; ++i)
    if (models::segment_table()[i].name == name) return i;
  throw std::invalid_argument("no segment");
}

studies::TaskState drilling_state() {
  studies::TaskState s;
  s.angle_rad(models::joint_index("right_shoulder_flexion")) = 30 * kDeg;
  s.angle_rad(models::joint_index("right_elbow_flexion")) = 90 * kDeg;
  s.loads.push_back({"right_hand", Eigen::Vector3d(0, 0, -24.525), Eigen::Vector3d::Zero()});
  return s;
}

TEST(StickFigureTest, TheArmFollowsTheAnglesOfThePosture) {
  const models::BodyModel body = models::BodyModel::build({1.759, 78.9});
  const std::vector<SegmentLine> lines = segment_lines(body, drilling_state());
  const auto direction = [&](std::string_view name) {
    const SegmentLine& l = lines[segment_index(name)];
    return Eigen::Vector3d((l.end_m - l.start_m).normalized());
  };
  const Eigen::Vector3d upper = direction("right_upper_arm");
  const Eigen::Vector3d fore = direction("right_forearm");
  EXPECT_NEAR(upper.x(), std::sin(30 * kDeg), 1e-9);
  EXPECT_NEAR(upper.y(), 0.0, 1e-9);
  EXPECT_NEAR(upper.z(), -std::cos(30 * kDeg), 1e-9);
  EXPECT_NEAR(fore.x(), std::sin(120 * kDeg), 1e-9);
  EXPECT_NEAR(fore.z(), -std::cos(120 * kDeg), 1e-9);
  // The left arm was not moved: it hangs.
  EXPECT_NEAR(direction("left_upper_arm").z(), -1.0, 1e-9);
  for (std::size_t i = 0; i < models::kSegmentCount; ++i)
    EXPECT_NEAR((lines[i].end_m - lines[i].start_m).norm(), models::segment_table()[i].length_per_h * 1.759,
                1e-12);
}

// The limbs join the trunk as the body's joints do: each girdle line runs from the trunk (the thorax's top,
// the pelvis root) to the shoulder or hip joint's own position, from the body model's forward
// kinematics directly (a second route to the points the segment lines start at); every limb's first segment
// starts where its girdle ends, in the posture as at rest.
TEST(StickFigureTest, GirdlesJoinTheLimbsToTheTrunkAtTheBodysJoints) {
  const models::BodyModel body = models::BodyModel::build({1.759, 78.9});
  for (const studies::TaskState& state : {studies::TaskState{}, drilling_state()}) {
    const std::vector<SegmentLine> lines = segment_lines(body, state);
    const std::vector<SegmentLine> girdles = girdle_lines(body, state);
    const models::FramePoses poses = models::forward_kinematics(body, state.q());
    ASSERT_EQ(girdles.size(), 4u);
    const char* joints[] = {"right_shoulder_flexion", "left_shoulder_flexion", "right_hip_flexion",
                            "left_hip_flexion"};
    const char* limbs[] = {"right_upper_arm", "left_upper_arm", "right_thigh", "left_thigh"};
    const char* trunk[] = {"thorax", "thorax", "pelvis", "pelvis"};
    const bool trunk_end[] = {true, true, false, false};  // the thorax's top, the pelvis root
    for (std::size_t i = 0; i < 4; ++i) {
      SCOPED_TRACE(joints[i]);
      EXPECT_LT((girdles[i].end_m - poses[models::joint_index(joints[i])].origin_m).norm(), 1e-12);
      EXPECT_LT((girdles[i].end_m - lines[segment_index(limbs[i])].start_m).norm(), 1e-12);
      const SegmentLine& t = lines[segment_index(trunk[i])];
      EXPECT_LT((girdles[i].start_m - (trunk_end[i] ? t.end_m : t.start_m)).norm(), 1e-12);
      // A girdle has a length: the shoulders and hips lie off the trunk's axis, to either side.
      EXPECT_GT(std::abs(girdles[i].end_m.y() - girdles[i].start_m.y()), 0.05);
    }
  }
  const std::string svg = stick_figure_svg("fig", body, drilling_state());
  std::size_t drawn = 0;  // one girdle path per view
  for (std::size_t at = svg.find("class=\"girdles\""); at != std::string::npos;
       at = svg.find("class=\"girdles\"", at + 1))
    ++drawn;
  EXPECT_EQ(drawn, 2u);
}

TEST(StickFigureTest, EachLoadIsAnArrowInBothViews) {
  const models::BodyModel body = models::BodyModel::build({1.759, 78.9});
  const std::string svg = stick_figure_svg("fig", body, drilling_state());
  std::size_t arrows = 0;
  for (std::size_t at = svg.find("class=\"load\""); at != std::string::npos;
       at = svg.find("class=\"load\"", at + 1))
    ++arrows;
  EXPECT_EQ(arrows, 2u);
  EXPECT_NE(svg.find("24.5 N"), std::string::npos);
}

}  // namespace
}  // namespace ergopop::reports
