// The study parser's refusals beyond types and ranges: numbers spelt one way, keys that would have no
// effect, implausible loads and resistances, a validation mean outside its own min and max, unknown names
// with their line, and "did you mean" for a misspelt key. Each message is the exact text a user sees.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "studies/input/input_error.hpp"
#include "studies/input/study_parser.hpp"
#include "tests/studies/input/minimal_study.hpp"

namespace ergopop::studies {
namespace {

using testing::replaced;

// The message of the InputError that parsing `text` throws, or "" if it parses.
std::string error_of(const std::string& text) { return testing::error_of<InputError>(text, "s.yaml"); }

TEST(StudyParserHardening, TheBaseStudyParses) { EXPECT_EQ(error_of(testing::kMinimalStudy), ""); }

TEST(StudyParserHardening, NumbersArePlainDecimal) {
  EXPECT_EQ(error_of(replaced("workers: 1000", "workers: \"1000\"")),
            "s.yaml:17:10: expected a whole number for workers, got the quoted text \"1000\"; write numbers "
            "without quotes");
  EXPECT_EQ(error_of(replaced("duration_s: 180", "duration_s: 0xB4")),
            "s.yaml:3:15: expected a decimal number for duration_s, got '0xB4'");
  EXPECT_EQ(error_of(replaced("seed: 7", "seed: +7")),
            "s.yaml:18:7: expected a whole number for seed in [0, 18446744073709551615], got '+7'");
  EXPECT_NE(error_of(replaced("duration_s: 180", "duration_s: .inf")).find("decimal number"),
            std::string::npos);
  EXPECT_EQ(error_of(replaced("duration_s: 180", "duration_s: 1.8e2")), "");
}

TEST(StudyParserHardening, KeysWithoutEffectAreRefused) {
  EXPECT_EQ(error_of(replaced("  male: {", "  female: {stature_m: -3, mass_kg: 50}\n  male: {")),
            "s.yaml:11:11: population.female has no effect: female_fraction is 0 (no women); remove it");
  EXPECT_EQ(error_of(replaced("cv: 0.2311}", "cv: 0.2311, female_ratio: 0.6}")),
            "s.yaml:16:118: strength.female_ratio has no effect: the population has no women; remove it");
  EXPECT_EQ(error_of(replaced("    loads:", "    velocity_deg_s: {right_elbow_flexion: 10}\n    loads:")),
            "s.yaml:7:21: task.state.velocity_deg_s has no effect: a study's task is a held posture and its "
            "torques are static; remove it");
}

TEST(StudyParserHardening, ImplausibleNumbersSayWhy) {
  EXPECT_EQ(error_of(replaced("force_n: [0, 0, -24.525]", "force_n: [0, 0, -1e300]")),
            "s.yaml:8:45: expected force_n (a load on a person) in [-10000, 10000], got -1e300");
  const std::string resistance = error_of(
      replaced("    strength:", "    fatigue_resistance_min: {mean: 1e300, sd: 0.1}\n    strength:"));
  EXPECT_EQ(resistance.rfind("s.yaml:16:36: fatigue_resistance_min.mean 1e300 min is not plausible", 0), 0U)
      << resistance;
}

TEST(StudyParserHardening, ValidationMeanWithinItsMinAndMax) {
  const std::string text =
      testing::kMinimalStudy +
      "validation:\n  joint: shoulder\n  cohort_size: 40\n  cohorts: 10\n  measured: {source: x, "
      "reduction_mean: 0.8, reduction_sd: 0.1, reduction_min: 0.3, reduction_max: 0.7, "
      "not_sustaining: 0}\n";
  EXPECT_EQ(error_of(text).rfind("s.yaml:23:41: validation.measured.reduction_mean 0.8 lies outside "
                                 "[reduction_min, reduction_max] = [0.3, 0.7]",
                                 0),
            0U)
      << error_of(text);
}

TEST(StudyParserHardening, LabelsAreOneLine) {
  EXPECT_EQ(
      error_of(replaced("label: shoulder", "label: \"shoul\\nder\"")),
      "s.yaml:13:12: expected label on one line without tabs: it names a column and a row of the outputs");
  EXPECT_EQ(error_of(replaced("label: shoulder", "label: ''")), "s.yaml:13:12: expected a non-empty label");
}

TEST(StudyParserHardening, UnknownNamesAndNearMissKeysNameTheLine) {
  EXPECT_EQ(
      error_of(replaced("workers: 1000", "wokers: 1000"))
          .rfind("s.yaml:17:1: unknown key 'wokers' in the study (did you mean 'workers'?); expected one of:",
                 0),
      0U);
  EXPECT_EQ(error_of(replaced("joint: right_shoulder_flexion", "joint: right_shoulder_flex"))
                .rfind("s.yaml:14:12: joint 'shoulder': unknown joint 'right_shoulder_flex'", 0),
            0U);
  // Far from every key: no suggestion.
  EXPECT_EQ(error_of(replaced("workers: 1000", "workers: 1000\nzzz: 1")).find("did you mean"),
            std::string::npos);
}

TEST(StudyParserHardening, RunawaySizesAreRefusedAtTheirLine) {
  std::string week = replaced("duration_s: 180", "duration_s: 604800");
  week.replace(week.find("reporting_interval_s: 30"), 24, "reporting_interval_s: 0.001");
  EXPECT_EQ(
      error_of(week).rfind("s.yaml:4:25: reporting_interval_s 0.001 makes 604800000 reporting times", 0), 0U)
      << error_of(week);
  std::string sigmas = "[0";
  for (int i = 1; i < 101; ++i) sigmas += ", 0";
  sigmas += "]";
  EXPECT_EQ(error_of(testing::kMinimalStudy + "grid: {strength_sigmas: " + sigmas + "}\n")
                .rfind("s.yaml:19:25: strength_sigmas: 101 entries; expected at most 100", 0),
            0U);
}

}  // namespace
}  // namespace ergopop::studies
