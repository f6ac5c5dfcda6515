// End-to-end: `ergopop validate` prints the comparison and exits 0; its JSON carries the documented
// keys and the paper's measured figures; bad input exits 2 with nothing on stdout; --output writes
// the same text and refuses to overwrite without --force.
#include <gtest/gtest.h>

#include <cstdio>
#include <ergopop/version.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/app/run_command.hpp"
#include "tests/support/private_temp_folder.hpp"

namespace ergopop::app {
namespace {

constexpr int kExitInputError = 2;  // app/exit_codes.hpp

TEST(ValidateCommand, DefaultIsTheFortyWorkerExperiment) {
  const CommandResult r = run_ergopop("validate --cohorts 500 --quiet");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.stdout_text.find("validation_40_workers"), std::string::npos);
  EXPECT_NE(r.stdout_text.find("Workers not sustaining the task"), std::string::npos);
  EXPECT_NE(r.stdout_text.find("| 53.7 % |"), std::string::npos);  // paper: measured mean reduction
}

TEST(ValidateCommand, JsonParsesWithTheDocumentedKeys) {
  const CommandResult r = run_ergopop("validate --cohorts 500 --seed 7 --format json --quiet");
  ASSERT_EQ(r.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(r.stdout_text);
  EXPECT_EQ(j["ergopop_version"], kVersion);
  EXPECT_EQ(j["ergopop_source_commit"], kSourceCommit);
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), 7U);
  EXPECT_EQ(j["study"]["name"], "validation_40_workers");
  const nlohmann::json& v = j["validation"];
  EXPECT_EQ(v["cohort_size"].get<std::uint64_t>(), 40U);
  EXPECT_EQ(v["cohorts"].get<std::uint64_t>(), 500U);
  EXPECT_EQ(v["center"], "median");
  EXPECT_EQ(v["pooled"]["workers"].get<std::uint64_t>(), 20'000U);
  for (const char* key :
       {"reduction_mean", "reduction_sd", "reduction_min", "reduction_max", "not_sustaining"}) {
    const nlohmann::json& s = v["statistics"][key];
    for (const char* field : {"measured", "cohorts", "mean", "median", "interval_95", "fraction_as_far",
                              "fraction_at_most", "fraction_at_least"})
      EXPECT_TRUE(s.contains(field)) << key << "." << field;
    const double far = s["fraction_as_far"].get<double>();
    EXPECT_GE(far, 0.0);
    EXPECT_LE(far, 1.0);
  }
  // Paper, "Experiment validation": 3 of 40 not sustaining, mean reduction 53.7 %.
  EXPECT_EQ(v["statistics"]["not_sustaining"]["measured"].get<double>(), 3.0);
  EXPECT_EQ(v["statistics"]["reduction_mean"]["measured"].get<double>(), 0.537);
}

TEST(ValidateCommand, OutputDoesNotDependOnThreads) {
  const CommandResult one = run_ergopop("validate --cohorts 2000 --threads 1 --format json --quiet");
  const CommandResult two = run_ergopop("validate --cohorts 2000 --threads 2 --format json --quiet");
  ASSERT_EQ(one.exit_code, 0);
  EXPECT_EQ(one.stdout_text, two.stdout_text);
}

TEST(ValidateCommand, StudyWithoutValidationSectionExitsOne) {
  const CommandResult r = run_ergopop("validate drilling --quiet");
  EXPECT_EQ(r.exit_code, kExitInputError);
  EXPECT_TRUE(r.stdout_text.empty());
}

TEST(ValidateCommand, UnknownStudyExitsOne) {
  const CommandResult r = run_ergopop("validate no_such_study_file.yaml --quiet");
  EXPECT_EQ(r.exit_code, kExitInputError);
  EXPECT_TRUE(r.stdout_text.empty());
}

TEST(ValidateCommand, BadOptionsAreRejected) {
  EXPECT_NE(run_ergopop("validate --format csv").exit_code, 0);
  EXPECT_NE(run_ergopop("validate --cohorts 0").exit_code, 0);
}

TEST(ValidateCommand, SecondReadingRunsFromItsFile) {
  const CommandResult r = run_ergopop(std::string("validate ") + ERGOPOP_SOURCE_DIR +
                                      "/studies/validation_40_workers_above_average.yaml --cohorts 200 "
                                      "--format json --quiet");
  ASSERT_EQ(r.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(r.stdout_text);
  EXPECT_EQ(j["study"]["name"], "validation_40_workers_above_average");
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ValidateCommand, OutputFileHoldsTheSameTextAndIsNotOverwrittenWithoutForce) {
  const std::filesystem::path dir = test_support::private_temp_folder().path() / "validate";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "validation.md";
  const std::string args = "validate --cohorts 300 --quiet";
  const CommandResult to_stdout = run_ergopop(args);
  ASSERT_EQ(run_ergopop(args + " --output " + file.string()).exit_code, 0);
  EXPECT_EQ(read_file(file), to_stdout.stdout_text);
  EXPECT_EQ(run_ergopop(args + " --output " + file.string()).exit_code, kExitInputError);
  EXPECT_EQ(run_ergopop(args + " --output " + file.string() + " --force").exit_code, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ergopop::app
