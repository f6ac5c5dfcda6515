// task.support: absent = the paper's fixed pelvis; `standing`; anything else names file, line and column.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "studies/input/study_parser.hpp"

namespace ergopop::studies {
namespace {

std::string study_with(const std::string& support_line) {
  return R"(name: t
task:
  duration_s: 180
  reporting_interval_s: 30
)" + support_line +
         R"(  state:
    posture_deg: {right_elbow_flexion: 90}
population:
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: calibrated, action: elbow_flexion, relative_load_at_mean: 0.2, cv: 0.2}
workers: 1000
seed: 7
)";
}

TEST(TaskSupport, DefaultsToThePelvisAndReadsStanding) {
  EXPECT_EQ(parse_study(study_with(""), "s.yaml").task.support, models::BodySupport::pelvis);
  EXPECT_EQ(parse_study(study_with("  support: pelvis\n"), "s.yaml").task.support,
            models::BodySupport::pelvis);
  EXPECT_EQ(parse_study(study_with("  support: standing\n"), "s.yaml").task.support,
            models::BodySupport::standing);
  EXPECT_EQ(resolve_study("box_hold_standing").task.support, models::BodySupport::standing);
}

TEST(TaskSupport, UnknownSupportNamesFileLineAndColumn) {
  try {
    (void)parse_study(study_with("  support: kneeling\n"), "bad.yaml");
    FAIL() << "kneeling was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "bad.yaml:5:12: expected task.support pelvis or standing, got 'kneeling'");
  }
  EXPECT_THROW((void)parse_study(study_with("  support: [standing]\n"), "bad.yaml"), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::studies
