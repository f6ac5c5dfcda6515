// The harbo_2012_angle composite strength end to end: `ergopop strength --posture` and `--study` show it
// with its single-subject label, and `ergopop run` records it in the strength provenance; the values are
// Harbo 2012's times the shape, checked by hand (tests/models/single_subject_torque_angle_test.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "tests/app/run_command.hpp"

namespace ergopop::app {
namespace {

const std::string kData = std::string(ERGOPOP_SOURCE_DIR) + "/tests/app/data/";
constexpr std::string_view kLabel = "single-subject shape (Jackson 2010 / Kentel 2011)";

TEST(Harbo2012AngleCommand, PersonStrengthAtThePosturesElbowAngle) {
  const CommandResult r = run_ergopop(
      "strength --sex male --age 40 --stature 1.80 --mass 80 --format json "
      "--posture " +
      kData + "elbow_45_posture.yaml");
  ASSERT_EQ(r.exit_code, 0);
  const nlohmann::json doc = nlohmann::json::parse(r.stdout_text);
  const nlohmann::json& elbow = doc["actions"]["elbow_flexion"];
  ASSERT_EQ(elbow.size(), 3U);  // Harbo isokinetic, Harbo isometric (90°), the composite at 45°
  EXPECT_EQ(elbow[2]["model"], "harbo_2012_angle");
  EXPECT_EQ(elbow[2]["shape"], kLabel);
  EXPECT_EQ(elbow[2]["joint"], "right_elbow_flexion");
  EXPECT_NEAR(elbow[2]["angle_deg"].get<double>(), 45.0, 1e-9);
  // Harbo isometric: −23.8 − 0.13·40 + 22·1.80 + 0.51·80 = 51.4 N·m, SD 12.3; shape at 45°: 1.052098. The
  // mean printed is that of the strength floored at 0 (models/strength_moments.hpp), by hand
  // μ·Φ(μ/σ) + σ·φ(μ/σ) = 51.4000392 N·m: Harbo's residual SD puts 1.5·10⁻⁵ of the mass below 0.
  const double z = 51.4 / 12.3;
  const double floored_mean =
      51.4 * 0.5 * std::erfc(-z / std::sqrt(2.0)) + 12.3 * std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
  EXPECT_NEAR(floored_mean, 51.4000392, 1e-7);
  EXPECT_NEAR(elbow[1]["mean_nm"].get<double>(), floored_mean, 1e-9);
  // Its SD: E[Y²] = (μ² + σ²)·Φ(μ/σ) + μσ·φ(μ/σ), less the squared mean.
  const double floored_square = (51.4 * 51.4 + 12.3 * 12.3) * 0.5 * std::erfc(-z / std::sqrt(2.0)) +
                                51.4 * 12.3 * std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
  const double floored_sd = std::sqrt(floored_square - floored_mean * floored_mean);
  EXPECT_NEAR(elbow[2]["mean_nm"].get<double>(), floored_mean * 1.052098, 1e-4);
  EXPECT_NEAR(elbow[2]["sd_nm"].get<double>(), floored_sd * 1.052098, 1e-4);
  bool cited = false;
  for (const auto& s : doc["sources"])
    cited = cited || s.get<std::string>().find(kLabel) != std::string::npos;
  EXPECT_TRUE(cited);
}

TEST(Harbo2012AngleCommand, TableSaysTheShapeIsSingleSubject) {
  const CommandResult r =
      run_ergopop("strength --sex female --age 50 --posture " + kData + "elbow_45_posture.yaml");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.stdout_text.find("harbo_2012_angle"), std::string::npos);
  EXPECT_NE(r.stdout_text.find(kLabel), std::string::npos);
}

TEST(Harbo2012AngleCommand, StudyStrengthAndRunProvenanceNameTheShape) {
  const std::string study = kData + "elbow_45_study.yaml";
  const CommandResult s = run_ergopop("strength --study " + study + " --workers 5000 --format json");
  ASSERT_EQ(s.exit_code, 0);
  const nlohmann::json doc = nlohmann::json::parse(s.stdout_text);
  EXPECT_EQ(doc["joints"]["elbow"]["model"], "harbo_2012_angle");
  EXPECT_EQ(doc["joints"]["elbow"]["shape"], kLabel);
  const CommandResult table = run_ergopop("strength --study " + study + " --workers 5000");
  ASSERT_EQ(table.exit_code, 0);
  EXPECT_NE(table.stdout_text.find(kLabel), std::string::npos);
  const CommandResult run = run_ergopop("run " + study + " --workers 5000 --format json --quiet");
  ASSERT_EQ(run.exit_code, 0);
  const nlohmann::json result = nlohmann::json::parse(run.stdout_text);
  EXPECT_NE(result["strength_provenance"].get<std::string>().find(kLabel), std::string::npos);
}

}  // namespace
}  // namespace ergopop::app
