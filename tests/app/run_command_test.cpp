// `ergopop run` end to end: the JSON schema's keys with the paper's numbers, reproducibility across
// thread counts, and the output-file and bad-input rules.
#include <gtest/gtest.h>

#include <cstdio>
#include <ergopop/version.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/run_command.hpp"
#include "tests/support/private_temp_folder.hpp"

namespace ergopop::app {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch_dir() {
  const fs::path dir = test_support::private_temp_folder().path() / "run";
  fs::create_directories(dir);
  return dir;
}

TEST(RunCommand, JsonCarriesThePapersTablesAndThePopulation) {
  const CommandResult r = run_ergopop("run --workers 20000 --format json --quiet");
  ASSERT_EQ(r.exit_code, 0);
  const auto doc = nlohmann::json::parse(r.stdout_text);
  EXPECT_EQ(doc["workers"], 20000);
  EXPECT_EQ(doc["study"]["name"], "drilling");
  EXPECT_EQ(doc["ergopop_version"], kVersion);
  EXPECT_EQ(doc["ergopop_source_commit"], kSourceCommit);
  EXPECT_TRUE(doc.contains("seed"));
  // grid.met_s.shoulder: rows m̄−σ, m̄, m̄+σ; columns S−2σ…S+2σ; paper's MET table, 1 %.
  const auto& met = doc["grid"]["met_s"]["shoulder"];
  ASSERT_EQ(met.size(), 3U);
  ASSERT_EQ(met[1].size(), 5U);
  EXPECT_NEAR(met[1][2].get<double>(), 176.94, 0.01 * 176.94);
  EXPECT_NEAR(doc["grid"]["met_s"]["elbow"][2][4].get<double>(), 3137.2, 0.01 * 3137.2);
  // Reduction at 180 s: "exhausted" where the worker cannot sustain (m̄, S: MET 176.9 s < 180 s).
  EXPECT_EQ(doc["grid"]["reduction_at_end"]["shoulder"][0][2], "exhausted");
  EXPECT_NEAR(doc["grid"]["reduction_at_end"]["shoulder"][0][3].get<double>(), 0.625, 0.006);
  EXPECT_EQ(doc["grid"]["normalized_strength"]["time_s"].size(), 7U);
  const auto& shoulder = doc["population"]["shoulder"];
  const double p5 = shoulder["met_s"]["p5"];
  const double p50 = shoulder["met_s"]["p50"];
  const double p95 = shoulder["met_s"]["p95"];
  EXPECT_LT(p5, p50);
  EXPECT_LT(p50, p95);
  EXPECT_GT(shoulder["fraction_not_sustaining"].get<double>(), 0.0);
  EXPECT_TRUE(shoulder["reduction_at_end"].contains("mean"));
}

// Fields of one CSV line read as RFC 4180 says (a quoted field may hold commas; "" is one quote): a
// reader written here, independent of the writer's quoting.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields{""};
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

TEST(RunCommand, LongFormCsvHasFiveFieldsOnEveryLine) {
  // section,joint,row,column,value: the mean worker's row key "m+0sd,S+0sd" holds a comma, and the study's
  // description holds several, so a writer that does not quote splits them.
  const CommandResult r = run_ergopop("run --workers 2000 --format csv --quiet");
  ASSERT_EQ(r.exit_code, 0);
  std::istringstream lines(r.stdout_text);
  std::string line;
  std::size_t count = 0;
  bool saw_mean_worker_row = false;
  while (std::getline(lines, line)) {
    const std::vector<std::string> fields = csv_fields(line);
    ASSERT_EQ(fields.size(), 5U) << line;
    saw_mean_worker_row = saw_mean_worker_row || fields[2] == "m+0sd,S+0sd";
    ++count;
  }
  EXPECT_GT(count, 100U);
  EXPECT_TRUE(saw_mean_worker_row);
}

TEST(RunCommand, SameSeedSameBytesForAnyThreadCount) {
  const CommandResult one = run_ergopop("run --workers 30000 --threads 1 --format csv --quiet");
  const CommandResult two = run_ergopop("run --workers 30000 --threads 2 --format csv --quiet");
  ASSERT_EQ(one.exit_code, 0);
  EXPECT_EQ(one.stdout_text, two.stdout_text);
  EXPECT_EQ(one.stdout_text.rfind("section,joint,row,column,value\n", 0), 0U);
  const CommandResult other_seed = run_ergopop("run --workers 30000 --seed 1 --format csv --quiet");
  EXPECT_NE(one.stdout_text, other_seed.stdout_text);
}

TEST(RunCommand, OutputFileIsNotOverwrittenUnlessForced) {
  const fs::path path = scratch_dir() / "result.md";
  { std::ofstream(path) << "the user's notes\n"; }
  const CommandResult refused = run_ergopop("run --workers 1000 --quiet --output " + path.string());
  EXPECT_EQ(refused.exit_code, 2);  // bad input (docs/cli.md, "Exit codes")
  EXPECT_EQ(read_file(path), "the user's notes\n");
  const CommandResult forced = run_ergopop("run --workers 1000 --quiet --force --output " + path.string());
  EXPECT_EQ(forced.exit_code, 0);
  EXPECT_TRUE(forced.stdout_text.empty());
  EXPECT_NE(read_file(path).find("## Maximum endurance time"), std::string::npos);
  fs::remove_all(path.parent_path());
}

TEST(RunCommand, BadStudyFailsWithoutOutput) {
  const fs::path path = scratch_dir() / "bad.yaml";
  { std::ofstream(path) << "name: x\nworkers: many\n"; }
  const CommandResult r = run_ergopop("run " + path.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.stdout_text.empty());
  const CommandResult missing = run_ergopop("run /nonexistent.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(missing.stdout_text.empty());
  fs::remove_all(path.parent_path());
}

}  // namespace
}  // namespace ergopop::app
