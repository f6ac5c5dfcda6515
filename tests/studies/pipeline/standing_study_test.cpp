// The built-in standing study (studies/box_hold_standing.yaml): the feet carry the body, so the hip, knee and
// ankle are loaded in the direction of the published actions the study names, for small and large workers.
#include <gtest/gtest.h>

#include "models/joint_table.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/static_task_model.hpp"

namespace ergopop::studies {
namespace {

TEST(StandingStudy, LegsAndElbowAreLoadedInTheirActionsDirection) {
  // Anatomical torques (positive = a flexion moment; models/joint_table.hpp): the box in front tips the
  // body forward, so the hip extensors and the plantarflexors hold it; with the knees bent 40° the knee
  // lies in front of the line of the ground reaction and the extensors hold it; the elbow flexors hold the
  // box. 1.50 m / 45 kg and 2.00 m / 120 kg bracket the 3dsspp_2016 workforce.
  const StaticTaskModel model(resolve_study("box_hold_standing"));
  ASSERT_EQ(model.joints().size(), 4U);
  for (const ReportedJoint& joint : model.joints()) {
    const double sign = joint.label == "elbow" ? 1.0 : -1.0;
    for (const auto& [h, m] : {std::pair{1.50, 45.0}, {1.759, 78.9}, {2.00, 120.0}})
      EXPECT_GT(sign * joint.torque_nm(h, m), 0.0)
          << joint.label << " H=" << h << " M=" << m << " tau=" << joint.torque_nm(h, m);
  }
}

TEST(StandingStudy, TheSupportChangesTheLegsNotTheElbow) {
  Study standing = resolve_study("box_hold_standing");
  Study hanging = standing;
  hanging.task.support = models::BodySupport::pelvis;
  const StaticTaskModel on_feet(standing);
  const StaticTaskModel on_pelvis(hanging);
  for (std::size_t j = 0; j < on_feet.joints().size(); ++j) {
    const double a = on_feet.joints()[j].reference_torque_nm;
    const double b = on_pelvis.joints()[j].reference_torque_nm;
    if (on_feet.joints()[j].label == "elbow")
      EXPECT_NEAR(a, b, 1e-9 * std::abs(b));
    else
      EXPECT_GT(std::abs(a - b), 1.0) << on_feet.joints()[j].label;
  }
}

}  // namespace
}  // namespace ergopop::studies
