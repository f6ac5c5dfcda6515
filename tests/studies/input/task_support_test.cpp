// task.support: absent = the paper's fixed pelvis; `standing`; anything else names file, line and column.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "studies/input/study_parser.hpp"
#include "tests/studies/input/minimal_study.hpp"

namespace ergopop::studies {
namespace {

// kMinimalStudy with `support_line` added to its task (after reporting_interval_s, line 4).
std::string study_with(const std::string& support_line) {
  const std::string interval = "  reporting_interval_s: 30\n";
  return testing::replaced(interval, interval + support_line);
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
