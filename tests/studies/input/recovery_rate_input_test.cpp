// recovery_rate_per_min: read for an ma_recovery joint within [1e-3, 100] min⁻¹, refused elsewhere with the
// file, line and column.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "studies/input/study_parser.hpp"
#include "tests/studies/input/minimal_study.hpp"

namespace ergopop::studies {
namespace {

// kMinimalStudy with `joint_lines` added to its shoulder joint (after its strength, line 16).
std::string study_with(const std::string& joint_lines) {
  const std::string strength = "cv: 0.2311}\n";
  return testing::replaced(strength, strength + joint_lines);
}

std::string error_of(const std::string& text) {
  return testing::error_of<std::invalid_argument>(text, "bad.yaml");
}

TEST(RecoveryRateInput, ReadForMaRecoveryOnly) {
  const Study s =
      parse_study(study_with("    fatigue_model: ma_recovery\n    recovery_rate_per_min: 1.2\n"), "s.yaml");
  EXPECT_EQ(s.joints.front().recovery_rate_per_min, 1.2);
  EXPECT_FALSE(parse_study(study_with("    fatigue_model: ma_recovery\n"), "s.yaml")
                   .joints.front()
                   .recovery_rate_per_min);
  EXPECT_EQ(error_of(study_with("    recovery_rate_per_min: 1.2\n")),
            "bad.yaml:17:28: recovery_rate_per_min has no effect unless fatigue_model is ma_recovery");
  EXPECT_NE(error_of(study_with("    fatigue_model: ma_recovery\n    recovery_rate_per_min: 0\n"))
                .find("bad.yaml:18:28"),
            std::string::npos);
  EXPECT_NE(error_of(study_with("    fatigue_model: ma_recovery\n    recovery_rate_per_min: 101\n")), "");
}

}  // namespace
}  // namespace ergopop::studies
