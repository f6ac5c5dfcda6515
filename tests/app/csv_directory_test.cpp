// `ergopop run --format csv|json --output DIR/`: one file per table; each CSV file's header and rows come
// from one table, every row as wide as its header (RFC 4180 counting, quoted commas inside a field), `NA`
// where the worker cannot hold the task (the JSON's null), never over existing files without --force.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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

// Fields of one CSV line by RFC 4180: commas inside quotes do not split, "" is a quote.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::vector<std::vector<std::string>> rows(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::stringstream in(csv);
  for (std::string line; std::getline(in, line);) out.push_back(fields(line));
  return out;
}

class CsvDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::private_temp_folder().path() /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(CsvDirectoryTest, WritesOneRectangularCsvPerTable) {
  const CommandResult r =
      run_ergopop("run drilling --workers 2000 --quiet --format csv --output " + dir_.string() + "/");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.stdout_text, "");
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    ++files;
    const auto table = rows(read_file(entry.path()));
    ASSERT_GE(table.size(), 2u) << entry.path();
    for (const auto& row : table) EXPECT_EQ(row.size(), table[0].size()) << entry.path();
  }
  // study, joint models, at risk, per joint MET grid, reduction grid and population, the mean worker's table.
  EXPECT_EQ(files, 3 + 2 * 3 + 1u);
}

TEST_F(CsvDirectoryTest, ExhaustedCellsAreExhaustedInBothFormats) {
  ASSERT_EQ(run_ergopop("run drilling --workers 2000 --quiet --format csv --output " + dir_.string() + "/")
                .exit_code,
            0);
  const auto json =
      nlohmann::json::parse(run_ergopop("run drilling --workers 2000 --quiet --format json").stdout_text);
  const auto table = rows(read_file(dir_ / "grid.reduction_at_end.shoulder.csv"));
  ASSERT_EQ(table[0], (std::vector<std::string>{"fatigue_resistance", "unit", "S-2sd", "S-1sd", "S+0sd",
                                                "S+1sd", "S+2sd"}));
  const auto& cells = json["grid"]["reduction_at_end"]["shoulder"];
  for (std::size_t r = 0; r < cells.size(); ++r)
    for (std::size_t c = 0; c < cells[r].size(); ++c) {
      if (cells[r][c].is_string())
        EXPECT_EQ(table[r + 1][c + 2], cells[r][c].get<std::string>());
      else
        EXPECT_EQ(std::stod(table[r + 1][c + 2]), cells[r][c].get<double>());
    }
}

TEST_F(CsvDirectoryTest, RefusesExistingFilesWithoutForceAndOtherFormats) {
  const std::string args = "run drilling --workers 2000 --quiet --format csv --output " + dir_.string() + "/";
  ASSERT_EQ(run_ergopop(args).exit_code, 0);
  std::ofstream(dir_ / "study.csv") << "mine";
  EXPECT_EQ(run_ergopop(args).exit_code, 2);  // an existing file without --force is bad input
  EXPECT_EQ(read_file(dir_ / "study.csv"), "mine");
  EXPECT_EQ(run_ergopop(args + " --force").exit_code, 0);
  EXPECT_NE(read_file(dir_ / "study.csv"), "mine");
  EXPECT_EQ(run_ergopop("run drilling --workers 2000 --quiet --format md --output " + dir_.string() + "/")
                .exit_code,
            2);
}

TEST_F(CsvDirectoryTest, JsonPerTableCarriesTheSameNumbers) {
  ASSERT_EQ(run_ergopop("run drilling --workers 2000 --quiet --format json --output " + dir_.string() + "/")
                .exit_code,
            0);
  const auto json =
      nlohmann::json::parse(run_ergopop("run drilling --workers 2000 --quiet --format json").stdout_text);
  const auto table = nlohmann::json::parse(read_file(dir_ / "grid.met_s.elbow.json"));
  EXPECT_EQ(table["columns"][1], "S-2sd");
  EXPECT_EQ(table["rows"][0][0], "relative_load");
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 5; ++c)
      EXPECT_EQ(table["rows"][r + 1][c + 1].get<double>(),
                json["grid"]["met_s"]["elbow"][r][c].get<double>());
}

}  // namespace
}  // namespace ergopop::app
