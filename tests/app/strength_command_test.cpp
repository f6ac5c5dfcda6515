// `ergopop strength` end to end: one person's published strengths as JSON and table, hand-checked values,
// and bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "tests/app/run_command.hpp"

namespace ergopop::app {
namespace {

const std::string kKnee70 = std::string(ERGOPOP_SOURCE_DIR) + "/tests/app/data/knee_70_posture.yaml";

TEST(StrengthCommand, JsonNamesActionsWithUnitsAndHandCheckedValues) {
  const CommandResult r =
      run_ergopop("strength --sex male --age 40 --stature 1.80 --mass 80 --format json --posture " + kKnee70);
  ASSERT_EQ(r.exit_code, 0);
  const nlohmann::json doc = nlohmann::json::parse(r.stdout_text);
  EXPECT_EQ(doc["person"]["sex"], "male");
  const nlohmann::json& knee = doc["actions"]["knee_extension"];
  ASSERT_EQ(knee.size(), 3U);  // anderson_2007, Harbo isokinetic, Harbo isometric
  EXPECT_EQ(knee[0]["model"], "anderson_2007");
  EXPECT_NEAR(knee[0]["angle_deg"].get<double>(), 70.0, 1e-9);
  // Harbo isokinetic knee extension: the article's worked example, 198 N·m; isometric at 70°, by hand
  // −107.9 − 1.40·40 + 158·1.80 + 1.75·80 = 260.5 N·m.
  EXPECT_NEAR(knee[1]["mean_nm"].get<double>(), 198.0, 1e-9);
  // (mean of the law floored at 0: 5.6 SDs above 0, within 1e-6 N·m of the normal law's)
  EXPECT_NEAR(knee[2]["mean_nm"].get<double>(), 260.5, 1e-6);
  EXPECT_NEAR(knee[2]["p95_nm"].get<double>(), 260.5 + 1.6448536 * 46.7, 1e-4);
  EXPECT_TRUE(knee[2]["inside_sample"].get<bool>());
  // Anderson at 40 years, the groups 18–25 and 55–65 mixed with weight w = (40 − 21.5)/38.5 on 55–65:
  // active = Σ w_g·c1_g·m·g·h·cos(c2_g(θ − c3_g)), c1, c2, c3 = 0.163, 1.258, 1.133 and 0.156, 1.225, 1.173
  // (Table 3, knee extension, men).
  const double w = (40.0 - 21.5) / 38.5;
  const double theta = 70.0 * M_PI / 180.0;
  const double active =
      80 * 9.81 * 1.80 *
      ((1.0 - w) * 0.163 * std::cos(1.258 * (theta - 1.133)) + w * 0.156 * std::cos(1.225 * (theta - 1.173)));
  EXPECT_NEAR(knee[0]["active_mean_nm"].get<double>(), active, 1e-9);
  EXPECT_TRUE(doc["actions"].contains("ankle_plantarflexion"));
  EXPECT_FALSE(doc["actions"].contains("shoulder_flexion"));  // no published source
}

TEST(StrengthCommand, TableNamesTheSources) {
  const CommandResult r = run_ergopop("strength --sex female --age 70");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.stdout_text.find("Anderson, Madigan & Nussbaum 2007"), std::string::npos);
  EXPECT_NE(r.stdout_text.find("Harbo, Brincks & Andersen 2012"), std::string::npos);
  EXPECT_NE(r.stdout_text.find("knee_extension"), std::string::npos);
}

TEST(StrengthCommand, StudyPopulationStrengthsAndPercentCapable) {
  const CommandResult r = run_ergopop("strength --study pedal_hold --workers 20000 --format json");
  ASSERT_EQ(r.exit_code, 0);
  const nlohmann::json doc = nlohmann::json::parse(r.stdout_text);
  EXPECT_EQ(doc["workers"], 20000);
  const nlohmann::json& knee = doc["joints"]["knee"];
  EXPECT_EQ(knee["model"], "anderson_2007");
  EXPECT_LT(knee["strength_p5_nm"].get<double>(), knee["strength_p50_nm"].get<double>());
  EXPECT_LT(knee["strength_p50_nm"].get<double>(), knee["strength_p95_nm"].get<double>());
  EXPECT_GT(knee["fraction_capable"].get<double>(), 0.99);
  // The same workers as `ergopop run`: its percent capable for the knee is the same number.
  const CommandResult run = run_ergopop("run pedal_hold --workers 20000 --format json --quiet");
  ASSERT_EQ(run.exit_code, 0);
  const nlohmann::json run_doc = nlohmann::json::parse(run.stdout_text);
  EXPECT_EQ(run_doc["percent_capable"]["knee"]["strength_p50_nm"], knee["strength_p50_nm"]);
  // A calibrated study has no published strength.
  EXPECT_TRUE(
      nlohmann::json::parse(run_ergopop("strength --study drilling --format json").stdout_text)["joints"]
          .empty());
}

TEST(StrengthCommand, BadInputExitsTwoWithoutOutput) {
  for (const char* args : {"strength --sex other", "strength --age 5", "strength --mass -3",
                           "strength --posture /nonexistent.yaml", "strength --format xml",
                           "strength --study pedal_hold --sex male", "strength --workers 10",
                           "strength --study /nonexistent.yaml", "strength --age nan"}) {
    const CommandResult r = run_ergopop(args);
    EXPECT_EQ(r.exit_code, 2) << args;  // bad input (docs/cli.md, "Exit codes")
    EXPECT_TRUE(r.stdout_text.empty()) << args;
  }
}

}  // namespace
}  // namespace ergopop::app
