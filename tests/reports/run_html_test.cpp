// The HTML report of a run (reports/html_report.hpp) on the drilling study: every number in its tables is
// the number of the JSON output (`--format json`), read back from the cells' data-value; it has every
// figure and asks for nothing over the network.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "reports/html_report.hpp"
#include "reports/run_report.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/runs/run_study.hpp"

namespace ergopop::reports {
namespace {

using Json = nlohmann::json;

struct HtmlCell {
  std::string value;  // data-value, "" when the cell has none
  std::string upper;  // data-upper of an interval
};

// The rows of the table with this id, each the cells after the row label.
std::vector<std::vector<HtmlCell>> table_rows(const std::string& html, const std::string& id) {
  const std::size_t start = html.find("<table id=\"table-" + id + "\">");
  if (start == std::string::npos) return {};
  const std::size_t end = html.find("</table>", start);
  const std::string body = html.substr(start, end - start);
  std::vector<std::vector<HtmlCell>> rows;
  const std::regex row_re("<tr>(.*?)</tr>");
  const std::regex cell_re("<t[hd]( data-value=\"([^\"]*)\")?( data-upper=\"([^\"]*)\")?[^>]*>");
  for (auto r = std::sregex_iterator(body.begin(), body.end(), row_re); r != std::sregex_iterator(); ++r) {
    const std::string row = (*r)[1];
    if (row.find("<td") == std::string::npos) continue;  // the header row
    std::vector<HtmlCell> cells;
    for (auto c = std::sregex_iterator(row.begin(), row.end(), cell_re); c != std::sregex_iterator(); ++c)
      cells.push_back({(*c)[2], (*c)[4]});
    cells.erase(cells.begin());  // the row label
    rows.push_back(cells);
  }
  return rows;
}

// A cell's value against the JSON's: null is a missing value; "exhausted" and "not_exhausted" are states,
// shown as text (no data-value).
void expect_same(const std::string& shown, const Json& json, const std::string& where) {
  if (json.is_string()) {
    EXPECT_TRUE(json == "exhausted" || json == "not_exhausted") << where << ": " << json;
    EXPECT_TRUE(shown.empty()) << where << ": " << shown;
    return;
  }
  if (json.is_null()) {
    EXPECT_TRUE(shown == "inf" || shown == "NA") << where << ": " << shown;
    return;
  }
  ASSERT_FALSE(shown.empty()) << where;
  EXPECT_EQ(std::stod(shown), json.get<double>()) << where;
}

class RunHtmlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    studies::Study study = studies::resolve_study("drilling");
    study.workers = 20000;
    engine::RunOptions options;
    options.show_progress = false;
    const studies::RunResult result = studies::run_study(study, options, true);
    html_ = new std::string(render_run_html(result));
    json_ = new Json(Json::parse(render_json(result)));
  }
  static void TearDownTestSuite() {
    delete html_;
    delete json_;
  }
  static std::string* html_;
  static Json* json_;
};

std::string* RunHtmlTest::html_ = nullptr;
Json* RunHtmlTest::json_ = nullptr;

TEST_F(RunHtmlTest, GridTablesCarryTheJsonNumbers) {
  const Json& grid = (*json_)["grid"];
  int checked = 0;
  for (const auto& [label, loads] : grid["relative_load"].items()) {
    const auto met = table_rows(*html_, "grid.met_s." + label);
    ASSERT_EQ(met.size(), 1 + grid["met_s"][label].size()) << label;
    for (std::size_t c = 0; c < loads.size(); ++c) expect_same(met[0][c].value, loads[c], label + " f");
    for (std::size_t r = 0; r + 1 < met.size(); ++r)
      for (std::size_t c = 0; c < met[r + 1].size(); ++c, ++checked)
        expect_same(met[r + 1][c].value, grid["met_s"][label][r][c], label + " MET");
    const auto reduction = table_rows(*html_, "grid.reduction_at_end." + label);
    ASSERT_EQ(reduction.size(), grid["reduction_at_end"][label].size());
    for (std::size_t r = 0; r < reduction.size(); ++r)
      for (std::size_t c = 0; c < reduction[r].size(); ++c, ++checked)
        expect_same(reduction[r][c].value, grid["reduction_at_end"][label][r][c], label + " reduction");
  }
  EXPECT_EQ(checked, 2 * (15 + 15));  // shoulder and elbow, 3 × 5 MET and 3 × 5 reduction cells
}

TEST_F(RunHtmlTest, PopulationTablesCarryTheJsonNumbers) {
  const Json& population = (*json_)["population"];
  const std::vector<std::string> percentiles{"p1", "p5", "p10", "p25", "p50", "p75", "p90", "p95", "p99"};
  for (const std::string label : {"shoulder", "elbow"}) {
    const Json& j = population[label];
    const auto rows = table_rows(*html_, "population." + label);
    ASSERT_EQ(rows.size(), 2 + population["time_s"].size()) << label;
    const auto distribution = [&](const std::vector<HtmlCell>& row, const Json& d, const std::string& what) {
      expect_same(row[0].value, d["mean"], what + " mean");
      expect_same(row[1].value, d["sd"], what + " sd");
      expect_same(row[2].value, d["mean_ci95"][0], what + " CI lower");
      expect_same(row[2].upper, d["mean_ci95"][1], what + " CI upper");
      for (std::size_t i = 0; i < percentiles.size(); ++i)
        expect_same(row[3 + i].value, d[percentiles[i]], what + " " + percentiles[i]);
    };
    distribution(rows[0], j["met_s"], label + " MET");
    distribution(rows[1], j["reduction_at_end"], label + " reduction");
    for (std::size_t t = 0; t < population["time_s"].size(); ++t)
      for (std::size_t i = 0; i < percentiles.size(); ++i)
        expect_same(rows[2 + t][3 + i].value, j["normalized_strength"][percentiles[i]][t], label + " HS");
  }
  const auto at_risk = table_rows(*html_, "population.at_risk");
  ASSERT_EQ(at_risk.size(), 2u);
  for (std::size_t j = 0; j < 2; ++j) {
    const Json& joint = population[j == 0 ? "shoulder" : "elbow"];
    expect_same(at_risk[j][0].value, joint["fraction_not_sustaining"], "at risk");
    for (std::size_t t = 0; t < population["time_s"].size(); ++t)
      expect_same(at_risk[j][1 + t].value, joint["fraction_exhausted"][t], "exhausted");
  }
  const auto summary = table_rows(*html_, "summary");
  ASSERT_EQ(summary.size(), 2u);
  expect_same(summary[0][0].value, population["shoulder"]["fraction_not_sustaining"], "summary shoulder");
  expect_same(summary[1][0].value, population["elbow"]["fraction_not_sustaining"], "summary elbow");
}

// The HS(t) band follows the exhausted rule (reports/run_figures.cpp): the drilling shoulder's P5 is
// exhausted from 30 s on at 20,000 workers, and there the 5–95 % band's lower edge lies on the axis (y = 320,
// the plot's bottom, reports/svg_plot.cpp), elsewhere at the JSON's percentile (y = 320 − 280·HS); the band's
// path runs along the upper edge (P95) forward, then the lower edge (P5) back, one point per reporting time.
TEST_F(RunHtmlTest, TheStrengthBandDropsToTheAxisWhereItsPercentileIsExhausted) {
  const std::string& html = *html_;
  const std::size_t figure = html.find("id=\"fig-shoulder-strength\"");
  ASSERT_NE(figure, std::string::npos);
  const std::size_t band = html.find("<path class=\"band\" d=\"", figure);
  ASSERT_NE(band, std::string::npos);
  const std::size_t from = band + std::string("<path class=\"band\" d=\"").size();
  const std::string d = html.substr(from, html.find('"', from) - from);
  std::vector<double> ys;
  const std::regex point_re("[ML]([-0-9.]+) ([-0-9.]+)");
  for (auto m = std::sregex_iterator(d.begin(), d.end(), point_re); m != std::sregex_iterator(); ++m)
    ys.push_back(std::stod((*m)[2]));
  const Json& hs = (*json_)["population"]["shoulder"]["normalized_strength"];
  const std::size_t n = (*json_)["population"]["time_s"].size();
  ASSERT_EQ(ys.size(), 2 * n) << d;
  const auto expected_y = [](const Json& v) {
    return v.is_string() ? 320.0 : 320.0 - 280.0 * v.get<double>();
  };
  std::size_t exhausted = 0;
  for (std::size_t t = 0; t < n; ++t) {
    EXPECT_NEAR(ys[t], expected_y(hs["p95"][t]), 0.006) << "P95 at time " << t;
    EXPECT_NEAR(ys[2 * n - 1 - t], expected_y(hs["p5"][t]), 0.006) << "P5 at time " << t;
    exhausted += hs["p5"][t] == "exhausted" ? 1 : 0;
  }
  EXPECT_GE(exhausted, 1u) << "the test needs a study whose P5 becomes exhausted";
}

TEST_F(RunHtmlTest, HasEveryFigureAndNoNetworkAddress) {
  const std::string& html = *html_;
  std::size_t figures = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++figures;
  EXPECT_EQ(figures, 1 + 2 * 5u);  // the posture, and five figures per joint
  for (const char* id :
       {"fig-posture", "fig-shoulder-survival", "fig-shoulder-strength", "fig-shoulder-met-by-strength",
        "fig-elbow-met-histogram", "fig-elbow-reduction-histogram"})
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  // The only address is the SVG namespace, an identifier that is never fetched; the page's policy forbids
  // every request.
  std::string without_namespace = std::regex_replace(html, std::regex("http://www\\.w3\\.org/2000/svg"), "");
  EXPECT_FALSE(std::regex_search(without_namespace, std::regex("(https?|ftp|wss?)://|src=")));
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("content=\"default-src 'none';"), std::string::npos);
  // Each figure has its own save link.
  std::size_t links = 0;
  for (std::size_t at = html.find("download=\""); at != std::string::npos;
       at = html.find("download=\"", at + 1))
    ++links;
  EXPECT_EQ(links, figures);
}

TEST_F(RunHtmlTest, MarksTheGridCellsWhereTheWorkerCannotHold) {
  // The shoulder fails within 180 s in six cells of the reduction grid (rows m̄, m̄+σ, m̄+2σ): by hand,
  // MET = −m·ln f / f (eq. 3) with f = 0.3047/(1 + k·0.2311) (models/drilling_calibration.hpp) and m̄ =
  // 0.7562 min, σ_m = 0.4347 min, e.g. m̄ at S: 45.37 s · 1.1884 / 0.3047 = 177 s < 180 s; m̄+σ at S: 278 s.
  const std::size_t start = html_->find("<table id=\"table-grid.reduction_at_end.shoulder\">");
  const std::string table = html_->substr(start, html_->find("</table>", start) - start);
  std::size_t flagged = 0;
  for (std::size_t at = table.find("cannot-hold"); at != std::string::npos;
       at = table.find("cannot-hold", at + 1))
    ++flagged;
  std::size_t missing = 0;
  for (const auto& row : (*json_)["grid"]["reduction_at_end"]["shoulder"])
    for (const auto& cell : row) missing += cell == "exhausted" ? 1 : 0;
  EXPECT_EQ(missing, 6u);
  EXPECT_EQ(flagged, missing);
}

}  // namespace
}  // namespace ergopop::reports
