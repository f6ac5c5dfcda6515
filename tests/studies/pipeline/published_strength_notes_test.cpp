// The run notes of the published strengths (studies/pipeline/published_strength_notes.hpp): a held posture
// outside Anderson 2007's measured angles, workers outside the sources' ages, and a task of phases, whose
// notes say over what share of the cycle the angle left its range and where the bound applies.
#include "studies/pipeline/published_strength_notes.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "models/joint_table.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/static_task_model.hpp"

namespace ergopop::studies {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(PublishedStrengthNotes, HeldPostureInsideTheMeasuredAnglesSaysNothingOfThem) {
  // box_hold_standing: hips 20°, knees 40°, ankles 20°, ages 20–65: inside every range.
  const Study study = resolve_study("box_hold_standing");
  const std::string notes = StaticTaskModel(study).strength_provenance();
  EXPECT_FALSE(has(notes, "measured range")) << notes;
  EXPECT_FALSE(has(notes, "ages")) << notes;
  EXPECT_FALSE(has(notes, "younger")) << notes;
}

TEST(PublishedStrengthNotes, HeldPostureOutsideTheMeasuredAnglesIsNamed) {
  Study study = resolve_study("box_hold_standing");
  // Hip flexed 85°, past the hip's 1.3 rad (74.5°); the ankle at 40°, past its 0.5 rad (28.6°).
  study.task.state.angle_rad(models::joint_index("right_hip_flexion")) = 85.0 * kRadPerDeg;
  study.task.state.angle_rad(models::joint_index("right_ankle_dorsiflexion")) = 40.0 * kRadPerDeg;
  const std::string notes = StaticTaskModel(study).strength_provenance();
  EXPECT_TRUE(has(notes,
                  "joint 'hip': the angle (85.0° to 85.0°) leaves Anderson 2007's measured range "
                  "-28.6° to 74.5° in 100.0 % of the task"))
      << notes;
  EXPECT_TRUE(has(notes,
                  "joint 'ankle': the angle (40.0° to 40.0°) leaves Anderson 2007's measured range "
                  "-34.4° to 28.6°"))
      << notes;
  EXPECT_FALSE(has(notes, "joint 'knee': the angle")) << notes;
}

TEST(PublishedStrengthNotes, WorkersOutsideTheSourcesAgesAreCounted) {
  Study study = resolve_study("box_hold_standing");
  // Men 16–26: 2 of 10 years under Anderson's 18 (20 %), 1 of 10 under Harbo's 15? none; women 60–90: 7 of 30
  // years over Harbo's 83 (23.3 %).
  (*study.population.age_years)[0] = {16.0, 26.0};
  (*study.population.age_years)[1] = {60.0, 90.0};
  const std::string notes = StaticTaskModel(study).strength_provenance();
  EXPECT_TRUE(has(notes, "joint 'hip': 20.0 % of the male workers are younger than Anderson 2007's subjects"))
      << notes;
  EXPECT_TRUE(has(notes, "joint 'elbow': 23.3 % of the female workers are outside Harbo 2012's ages"))
      << notes;
  EXPECT_FALSE(has(notes, "of the male workers are outside Harbo")) << notes;
}

TEST(PublishedStrengthNotes, ATaskOfPhasesSaysWhereInTheCycle) {
  // box_lift_standing: a squat lift whose hip reaches about 80° of flexion (past 74.5°) part of the time.
  const Study study = resolve_study("box_lift_standing");
  const StaticTaskModel model(study);
  const OutcomeJointSpec& hip = study.joints.at(0);
  const std::string notes = published_strength_notes(study, hip, model.joints().at(0));
  EXPECT_TRUE(has(notes, "of the cycle's loaded time")) << notes;
  EXPECT_TRUE(has(notes, "joint 'hip': the angle (")) << notes;
  EXPECT_FALSE(has(notes, "in 100.0 % of the cycle's loaded time, where the law")) << notes;
}

}  // namespace
}  // namespace ergopop::studies
