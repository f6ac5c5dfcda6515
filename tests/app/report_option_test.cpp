// `--report FILE.html` of `ergopop run` and `ergopop validate`: the HTML file besides the unchanged text
// output, never over an existing file without --force.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/app/run_command.hpp"
#include "tests/support/private_temp_folder.hpp"

namespace ergopop::app {
namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ReportOptionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::private_temp_folder().path() /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(ReportOptionTest, RunWritesTheReportBesidesTheSameTextOutput) {
  const std::filesystem::path report = dir_ / "run.html";
  const CommandResult plain = run_ergopop("run drilling --workers 2000 --quiet");
  const CommandResult with = run_ergopop("run drilling --workers 2000 --quiet --report " + report.string());
  ASSERT_EQ(with.exit_code, 0);
  EXPECT_EQ(with.stdout_text, plain.stdout_text);
  const std::string html = read_file(report);
  EXPECT_TRUE(html.starts_with("<!DOCTYPE html>\n"));
  EXPECT_TRUE(html.ends_with("</html>\n"));
}

TEST_F(ReportOptionTest, AnExistingReportIsKeptWithoutForce) {
  const std::filesystem::path report = dir_ / "run.html";
  std::ofstream(report) << "mine";
  const CommandResult refused =
      run_ergopop("run drilling --workers 2000 --quiet --report " + report.string());
  EXPECT_EQ(refused.exit_code, 2);  // bad input (docs/cli.md, "Exit codes")
  EXPECT_EQ(refused.stdout_text, "");
  EXPECT_EQ(read_file(report), "mine");
  const CommandResult forced =
      run_ergopop("run drilling --workers 2000 --quiet --force --report " + report.string());
  EXPECT_EQ(forced.exit_code, 0);
  EXPECT_TRUE(read_file(report).starts_with("<!DOCTYPE html>"));
}

TEST_F(ReportOptionTest, AnExistingOutputStopsTheRunBeforeTheReportIsWritten) {
  const std::filesystem::path output = dir_ / "run.md";
  const std::filesystem::path report = dir_ / "run.html";
  std::ofstream(output) << "mine";
  const CommandResult r = run_ergopop("run drilling --workers 2000 --quiet --output " + output.string() +
                                      " --report " + report.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(report));
  EXPECT_EQ(read_file(output), "mine");
}

TEST_F(ReportOptionTest, ValidateWritesItsReport) {
  const std::filesystem::path report = dir_ / "validate.html";
  const CommandResult r = run_ergopop("validate --cohorts 200 --quiet --report " + report.string());
  ASSERT_EQ(r.exit_code, 0);
  const std::string html = read_file(report);
  EXPECT_NE(html.find("id=\"fig-cohort-reduction-mean\""), std::string::npos);
  EXPECT_NE(html.find("id=\"table-validation.cohort_statistics\""), std::string::npos);
}

}  // namespace
}  // namespace ergopop::app
