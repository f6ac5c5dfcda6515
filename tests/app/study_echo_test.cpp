// The JSON result's study echo (reports/study_json.hpp, studies/SCHEMA.md "The JSON result") read back as a
// study: `ergopop run <echo>` gives the same bytes as the run that wrote it, for a held posture and for a
// task of phases (motion clips found beside the echo, as beside a study file); the echo keeps the input's
// keys and numbers (1.759, not 1.7590000000000001; 180, not 180.0).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_command.hpp"

namespace ergopop::app {
namespace {

namespace fs = std::filesystem;

class StudyEchoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ergopop_echo_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // A study's motion files are read relative to the study file: the echo's directory holds the clips.
    fs::create_directory_symlink(fs::path(ERGOPOP_SOURCE_DIR) / "studies" / "clips", dir_ / "clips");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The run's JSON, and the JSON of the run of its echo.
  std::pair<std::string, std::string> round_trip(const std::string& study, const std::string& options) {
    const CommandResult first = run_ergopop("run " + study + " " + options + " --format json --quiet");
    EXPECT_EQ(first.exit_code, 0);
    const auto doc = nlohmann::ordered_json::parse(first.stdout_text);
    const fs::path echo = dir_ / (fs::path(study).filename().string() + "_echo.json");
    std::ofstream(echo) << doc["study"].dump(2) << "\n";
    const CommandResult second = run_ergopop("run " + echo.string() + " --format json --quiet");
    EXPECT_EQ(second.exit_code, 0);
    return {first.stdout_text, second.stdout_text};
  }

  fs::path dir_;
};

TEST_F(StudyEchoTest, AHeldPostureRunsAgainFromItsEcho) {
  const auto [first, second] = round_trip("drilling", "--workers 3000 --seed 7");
  EXPECT_EQ(first, second);
  // The input's numbers as written, the run's workers and seed.
  EXPECT_NE(first.find("\"stature_m\": 1.759,"), std::string::npos);
  EXPECT_EQ(first.find("1.7590000000000001"), std::string::npos);
  EXPECT_NE(first.find("\"duration_s\": 180,"), std::string::npos);
  const auto study = nlohmann::json::parse(first)["study"];
  EXPECT_EQ(study["workers"], 3000);
  EXPECT_EQ(study["seed"], 7);
  EXPECT_EQ(study["joints"][0]["strength"]["relative_load_at_mean"], 0.3047);
}

TEST_F(StudyEchoTest, AnInputKeyStaysTheInputsKey) {
  // drilling_mixed_workforce with the male set's stature-mass correlation given.
  const CommandResult base = run_ergopop("run drilling_mixed_workforce --workers 3000 --format json --quiet");
  ASSERT_EQ(base.exit_code, 0);
  auto study = nlohmann::ordered_json::parse(base.stdout_text)["study"];
  study["population"]["male"]["stature_mass_correlation"] = 0.4;
  const fs::path file = dir_ / "correlated.json";
  std::ofstream(file) << study.dump(2) << "\n";
  const auto [first, second] = round_trip(file.string(), "");
  EXPECT_EQ(first, second);
  EXPECT_EQ(nlohmann::json::parse(first)["study"]["population"]["male"]["stature_mass_correlation"], 0.4);
  EXPECT_EQ(first.find("stature_log_mass_correlation"), std::string::npos);
}

TEST_F(StudyEchoTest, ATaskOfPhasesRunsAgainFromItsEcho) {
  const auto [first, second] = round_trip("box_lift_standing", "--workers 400");
  EXPECT_EQ(first, second);
  const auto doc = nlohmann::ordered_json::parse(first);
  // Every run's layout: the echo, seed, workers, program, then the tables.
  auto key = doc.begin();
  for (const char* expected : {"study", "seed", "workers", "ergopop_version", "ergopop_source_commit"})
    EXPECT_EQ((key++).key(), expected);
  EXPECT_EQ(doc["workers"], 400);
  EXPECT_TRUE(doc.contains("shift.exhaustion"));
}

}  // namespace
}  // namespace ergopop::app
