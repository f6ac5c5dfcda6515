// Study files: every shipped study parses, and bad input names the file, line and column.
#include "studies/input/study_parser.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "studies/input/builtin_studies.hpp"
#include "tests/studies/input/minimal_study.hpp"

namespace ergopop::studies {
namespace {

using testing::replaced;

// The message of the std::invalid_argument that parsing `text` throws, or "" if it parses.
std::string error_of(const std::string& text) {
  return testing::error_of<std::invalid_argument>(text, "bad.yaml");
}

TEST(StudyParser, EveryShippedStudyParses) {
  for (const BuiltinStudy& s : builtin_studies()) {
    const Study study = parse_study(std::string(s.yaml), "built-in:" + std::string(s.name));
    EXPECT_EQ(study.name, s.name);
    EXPECT_FALSE(study.joints.empty());
  }
}

TEST(StudyParser, ValidStudyResolvesDefaultsFromThePaper) {
  const Study s = parse_study(testing::kMinimalStudy, "ok.yaml");
  EXPECT_EQ(s.workers, 1000U);
  EXPECT_EQ(s.seed, 7U);
  ASSERT_EQ(s.joints.size(), 1U);
  // No fatigue_resistance_min given: the paper's table, shoulder 0.7562 ± 0.4347 min.
  EXPECT_EQ(s.joints[0].resistance.mean_min, 0.7562);
  EXPECT_EQ(s.joints[0].resistance.sd_min, 0.4347);
  EXPECT_EQ(s.joints[0].resistance.lower_min, 0.0);
  EXPECT_EQ(s.joints[0].fatigue_model, "ma");
  EXPECT_FALSE(s.task.schedule.has_value());
}

TEST(StudyParser, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(error_of(replaced("workers: 1000", "workers: -3")).rfind("bad.yaml:17:10: ", 0), 0U);
  EXPECT_EQ(
      error_of(replaced("seed: 7", "seed: 7\ncolour: red")).rfind("bad.yaml:19:1: unknown key 'colour'", 0),
      0U);
  EXPECT_EQ(error_of(replaced("duration_s: 180", "duration_s: .nan")).rfind("bad.yaml:3:15: ", 0), 0U);
  EXPECT_EQ(error_of(replaced("muscle_group: shoulder", "muscle_group: wrist")).rfind("bad.yaml:15:19: ", 0),
            0U);
  EXPECT_NE(error_of(replaced("muscle_group: shoulder", "muscle_group: wrist")).find("unknown muscle group"),
            std::string::npos);
  EXPECT_EQ(error_of(replaced("model: calibrated", "model: chaffin")).rfind("bad.yaml:16:23: ", 0), 0U);
  EXPECT_EQ(error_of(replaced("right_shoulder_flexion: 30", "right_shoulder_flxion: 30"))
                .rfind("bad.yaml:6:19: ", 0),
            0U);
  EXPECT_EQ(error_of("name: [unclosed").rfind("bad.yaml:", 0), 0U);
}

TEST(StudyParser, RejectsMissingAndOutOfRangeValues) {
  EXPECT_NE(error_of(replaced("seed: 7\n", "")).find("missing required key 'seed'"), std::string::npos);
  EXPECT_NE(
      error_of(replaced("relative_load_at_mean: 0.3047", "relative_load_at_mean: 1.5")).find("in [1e-06, 1]"),
      std::string::npos);
  EXPECT_NE(error_of(replaced("reporting_interval_s: 30", "reporting_interval_s: 300"))
                .find("reporting_interval_s"),
            std::string::npos);
  // Women in the population need each joint's female strength ratio.
  EXPECT_NE(error_of(replaced("  reference_body:",
                              "  female_fraction: 0.5\n  female: {stature_m: 1.62, mass_kg: 62}\n"
                              "  reference_body:"))
                .find("missing required key 'female_ratio'"),
            std::string::npos);
}

TEST(StudyParser, MissingFileAndUnknownBuiltinAreErrors) {
  EXPECT_THROW((void)load_study_file("/nonexistent/study.yaml"), std::invalid_argument);
  try {
    (void)resolve_study("no_such_study");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("drilling"), std::string::npos);  // lists the built-in names
  }
}

}  // namespace
}  // namespace ergopop::studies

namespace ergopop::studies {
namespace {

// testing::kMinimalStudy with a second, elbow joint and a strength correlation block (`matrix` its rows).
std::string with_correlation(const std::string& actions, const std::string& matrix) {
  std::string text = testing::kMinimalStudy;
  const std::string elbow = R"(  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: calibrated, action: elbow_flexion, relative_load_at_mean: 0.0984, cv: 0.2458}
)";
  text.insert(text.find("workers:"), elbow);
  const std::string block =
      "  strength_correlation:\n    actions: " + actions + "\n    matrix: " + matrix + "\n";
  text.insert(text.find("joints:"), block);
  return text;
}

TEST(StudyParser, StrengthCorrelationIsReadAndEchoed) {
  const Study study =
      parse_study(with_correlation("[shoulder_flexion, elbow_flexion]", "[[1, 0.6], [0.6, 1]]"), "c.yaml");
  ASSERT_EQ(study.population.strength_correlation.actions.size(), 2U);
  EXPECT_EQ(study.population.strength_correlation.actions[1], "elbow_flexion");
  EXPECT_EQ(study.population.strength_correlation.matrix[0][1], 0.6);
}

TEST(StudyParser, BadStrengthCorrelationNamesTheLine) {
  // Line 13 is "    actions: …", line 14 "    matrix: …" (the block starts at line 12).
  const std::string actions = "[shoulder_flexion, elbow_flexion]";
  const std::string not_positive_definite =
      error_of(with_correlation("[shoulder_flexion, elbow_flexion, shoulder_abduction]",
                                "[[1, 0.9, -0.9], [0.9, 1, 0.9], [-0.9, 0.9, 1]]"));
  EXPECT_EQ(not_positive_definite.rfind("bad.yaml:14:13: ", 0), 0U) << not_positive_definite;
  EXPECT_NE(not_positive_definite.find("not positive definite (Cholesky pivot 3"), std::string::npos);
  EXPECT_NE(error_of(with_correlation(actions, "[[1, 0.6], [0.5, 1]]")).find("symmetric"), std::string::npos);
  EXPECT_EQ(error_of(with_correlation(actions, "[[1, 0.6]]")).rfind("bad.yaml:14:13: ", 0), 0U);
  EXPECT_NE(error_of(with_correlation(actions, "[[1, 1.6], [1.6, 1]]")).find("in [-1, 1]"),
            std::string::npos);
  EXPECT_NE(error_of(with_correlation(actions, "[[0.9, 0.6], [0.6, 1]]")).find("diagonal"),
            std::string::npos);
  const std::string unknown =
      error_of(with_correlation("[shoulder_flexion, knee_flexion]", "[[1, 0], [0, 1]]"));
  EXPECT_EQ(unknown.rfind("bad.yaml:13:33: ", 0), 0U) << unknown;
  EXPECT_NE(
      error_of(with_correlation("[shoulder_flexion, shoulder_flexion]", "[[1, 0], [0, 1]]")).find("twice"),
      std::string::npos);
  const std::string unsampled =
      error_of(with_correlation("[shoulder_flexion, shoulder_abduction]", "[[1, 0.3], [0.3, 1]]"));
  EXPECT_EQ(unsampled.rfind("bad.yaml:13:33: ", 0), 0U) << unsampled;
  EXPECT_NE(unsampled.find("no joint of the study has the strength action 'shoulder_abduction'"),
            std::string::npos);
}

}  // namespace
}  // namespace ergopop::studies
