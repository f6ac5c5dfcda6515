// The torques report (reports/torques_report.hpp, render_torques_html) on a clip of five frames whose torques
// are set by hand: lumbar flexion 0, 1, −3, 2, 0 N·m (peak |τ| 3 at 0.2 s, RMS √(14/5) = 1.6733 N·m),
// right elbow flexion a constant 0.2 N·m (peak 0.2, 6.7 % of the largest: drawn), neck flexion a constant
// 0.1 N·m (3.3 %: below the 5 % share, in the table only), every other joint 0 (not drawn). Also the stick
// figure of an arm raised overhead fits its view (reports/stick_figure.hpp grows the view).
#include <gtest/gtest.h>

#include <string>

#include "models/joint_table.hpp"
#include "reports/stick_figure.hpp"
#include "reports/torques_report.hpp"

namespace ergopop::reports {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(TorquesHtml, DrawsTheLoadedJointsAndTabulatesEveryPeak) {
  const models::BodyModel body = models::BodyModel::build({1.759, 78.9});
  motion::MotionClip clip;
  clip.source = "hand.csv";
  clip.time_s = {0.0, 0.1, 0.2, 0.3, 0.4};
  clip.angle_rad.assign(5, models::JointVector::Zero());
  clip.recorded[static_cast<std::size_t>(models::joint_index("lumbar_flexion"))] = true;
  const int lumbar = models::joint_index("lumbar_flexion");
  const int elbow = models::joint_index("right_elbow_flexion");
  const int neck = models::joint_index("neck_flexion");
  std::vector<models::JointVector> torque(5, models::JointVector::Zero());
  const double lumbar_nm[] = {0.0, 1.0, -3.0, 2.0, 0.0};
  for (std::size_t i = 0; i < 5; ++i) {
    torque[i](lumbar) = lumbar_nm[i];
    torque[i](elbow) = 0.2;
    torque[i](neck) = 0.1;
  }
  const motion::SavitzkyGolay smoother;
  const std::string html = render_torques_html({body, clip, smoother, torque, false});

  // One figure each, counted by their "save as SVG" links.
  EXPECT_EQ(count(html, "download=\"fig-torque-"), 2U);
  EXPECT_EQ(count(html, "download=\"fig-torque-lumbar_flexion.svg\""), 1U);
  EXPECT_EQ(count(html, "download=\"fig-torque-right_elbow_flexion.svg\""), 1U);
  EXPECT_EQ(count(html, "download=\"posture-"), 4U);
  // The peak table: the hand-computed peak, its time and RMS.
  EXPECT_NE(html.find("peak |τ| 3.00 N·m at 0.200 s"), std::string::npos);
  EXPECT_NE(html.find("data-value=\"1.6733200530681511\""), std::string::npos) << "RMS √2.8";
  EXPECT_NE(html.find("no (held at 0)"), std::string::npos);
  EXPECT_NE(html.find("neck_flexion"), std::string::npos) << "in the table";
  EXPECT_NE(html.find("Joints the file does not drive, held at 0: pelvis_rotation"), std::string::npos);
  EXPECT_NE(html.find("the pelvis held in place"), std::string::npos) << "the default support, said";
}

TEST(TorquesHtml, AnArmOverheadFitsItsView) {
  // Shoulder flexion 180°: the hand is about 0.6 m above the shoulder (1.759 m body: shoulder ≈ 1.44 m), so
  // the figure needs 190 px/m × ≈2.1 m + 90 px ≈ 490 px, more than the 420 px of a standing body.
  const models::BodyModel body = models::BodyModel::build({1.759, 78.9});
  studies::TaskState up;
  up.angle_rad(models::joint_index("right_shoulder_flexion")) = 3.141592653589793;
  const std::string svg = stick_figure_svg("up", body, up);
  const auto at = svg.find("height=\"");
  ASSERT_NE(at, std::string::npos);
  const double height = std::stod(svg.substr(at + 8));
  EXPECT_GT(height, 470.0);
  EXPECT_LT(height, 520.0);
  EXPECT_NE(stick_figure_svg("down", body, studies::TaskState{}).find("height=\"420\""), std::string::npos);
}

}  // namespace
}  // namespace ergopop::reports
