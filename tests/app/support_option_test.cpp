// `--support pelvis|standing` of `ergopop body` and `ergopop torques`: standing puts the ground reaction on
// the feet (the hand calculation of tests/models/ground_reaction_test.cpp), leaves the arms unchanged, is
// named in the JSON, and bad values exit 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/run_command.hpp"
#include "tests/support/private_temp_folder.hpp"

namespace ergopop::app {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = test_support::private_temp_folder().file(name);
  std::ofstream(path) << text;
  return path;
}

// Upright, elbows at 90°, a 10 kg box, 5 kg at each hand's centre.
const char* kBoxPosture = R"(posture_deg: {right_elbow_flexion: 90, left_elbow_flexion: 90}
loads:
  - {point: right_hand, force_n: [0, 0, -49.05]}
  - {point: left_hand, force_n: [0, 0, -49.05]}
)";

TEST(SupportOption, BodyStandingGivesTheHandCalculationAndKeepsTheArms) {
  const std::string posture = write_temp("ergopop_support_box.yaml", kBoxPosture);
  const std::string base = "body --stature 1.75 --mass 70 --format json --posture " + posture;
  const CommandResult standing = run_ergopop(base + " --support standing");
  const CommandResult hanging = run_ergopop(base);
  ASSERT_EQ(standing.exit_code, 0);
  ASSERT_EQ(hanging.exit_code, 0);
  const nlohmann::json s = nlohmann::json::parse(standing.stdout_text);
  const nlohmann::json h = nlohmann::json::parse(hanging.stdout_text);
  EXPECT_EQ(s["support"], "standing");
  EXPECT_FALSE(h.contains("support"));
  // 20.1037 N·m of plantarflexor torque at each ankle (tests/models/ground_reaction_test.cpp, by hand).
  EXPECT_NEAR(s["joints"][22]["torque_nm"].get<double>(), -20.1037, 5e-4);  // right_ankle_dorsiflexion
  EXPECT_NEAR(s["joints"][27]["torque_nm"].get<double>(), -20.1037, 5e-4);  // left
  EXPECT_NEAR(s["joints"][11]["torque_nm"].get<double>(), h["joints"][11]["torque_nm"].get<double>(), 1e-9);
  std::remove(posture.c_str());
}

TEST(SupportOption, TorquesStandingLoadsTheLegsFromTheFeet) {
  std::string csv =
      "time_s,right_elbow_flexion,left_elbow_flexion,right_hand_force_z_n,left_hand_force_z_n\n";
  for (int i = 0; i <= 10; ++i) csv += std::to_string(i * 0.04) + ",90,90,-49.05,-49.05\n";
  const std::string clip = write_temp("ergopop_support_box.csv", csv);
  const std::string base = "torques " + clip + " --stature 1.75 --mass 70 --format json";
  const CommandResult standing = run_ergopop(base + " --support standing");
  const CommandResult hanging = run_ergopop(base);
  ASSERT_EQ(standing.exit_code, 0);
  const nlohmann::json s = nlohmann::json::parse(standing.stdout_text);
  const nlohmann::json h = nlohmann::json::parse(hanging.stdout_text);
  EXPECT_EQ(s["support"], "standing");
  EXPECT_FALSE(h.contains("support"));
  for (const auto& frame : s["frames"]) EXPECT_NEAR(frame["torque_nm"][22].get<double>(), -20.1037, 5e-4);
  EXPECT_NEAR(s["frames"][5]["torque_nm"][11].get<double>(), h["frames"][5]["torque_nm"][11].get<double>(),
              1e-9);
  std::remove(clip.c_str());
}

TEST(SupportOption, BadValuesExitTwo) {
  EXPECT_EQ(run_ergopop("body --support standing").exit_code, 2);  // no posture, no torques to support
  EXPECT_EQ(run_ergopop("body --posture x.yaml --support kneeling").exit_code, 2);
  EXPECT_EQ(run_ergopop("torques x.csv --support kneeling").exit_code, 2);
}

}  // namespace
}  // namespace ergopop::app
