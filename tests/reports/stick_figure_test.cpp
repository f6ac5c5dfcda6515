// The posture drawing (reports/stick_figure.hpp) against a hand calculation: in the drilling posture
// (shoulder flexion 30°, elbow flexion 90°, docs/cli.md) the right upper arm points 30° forward of straight
// down, (sin 30°, 0, −cos 30°), and the forearm 120°, (sin 120°, 0, −cos 120°), in world axes X forward, Z
// up; segments keep their length; each load is drawn once per view.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
