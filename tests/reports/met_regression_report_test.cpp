// The met-regression report: rows and group statistics against the paper's printed values,
// and the two renderings (the JSON parsed back, the table's disagreement flag).
#include "reports/met_regression_report.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace ergopop::reports {
namespace {

const MetRegressionRow& row_for(const MetRegressionReport& report, std::string_view key) {
  for (const MetRegressionRow& row : report.rows) {
    if (row.model->key == key) return row;
  }
  throw std::invalid_argument("no row " + std::string(key));
}

const MetRegressionGroup& group_for(const MetRegressionReport& report, models::MuscleGroup group) {
  for (const MetRegressionGroup& g : report.groups) {
    if (g.group == group) return g;
  }
  throw std::invalid_argument("no group");
}

TEST(MetRegressionReport, FlagsAgreementAndDisagreementWithThePaper) {
  const MetRegressionReport report = build_met_regression_report();
  EXPECT_EQ(row_for(report, "sato_1984").agrees_with_paper, true);                 // 0.4274 vs 0.427
  EXPECT_EQ(row_for(report, "mathiassen_ahsberg_1999").agrees_with_paper, false);  // 0.6598 vs 0.698
  EXPECT_FALSE(row_for(report, "rohmert_1960").agrees_with_paper.has_value());     // paper prints none
  EXPECT_FALSE(row_for(report, "garg_2002").m_min.has_value());                    // formula unconfirmed
}

TEST(MetRegressionReport, ShoulderGroupStatistics) {
  const MetRegressionReport report = build_met_regression_report();  // outlives the reference below
  const MetRegressionGroup& shoulder = group_for(report, models::MuscleGroup::shoulder);
  // Paper's table: 0.7562 ± 0.4347 (sample SD), reproduced by regressed-or-printed values
  // (0.4274, 0.545, 0.6598, 1.393).
  EXPECT_EQ(shoulder.computed_or_printed.count, 4u);
  EXPECT_NEAR(*shoulder.computed_or_printed.mean, 0.7562, 0.0005);
  EXPECT_NEAR(*shoulder.computed_or_printed.sample_sd, 0.4347, 0.0005);
  // The two confirmed formulas alone: mean (0.4274 + 0.6598)/2 = 0.5436.
  EXPECT_EQ(shoulder.computed.count, 2u);
  EXPECT_NEAR(*shoulder.computed.mean, 0.5436, 0.0005);
  EXPECT_EQ(shoulder.paper_model_count, 5);
}

TEST(MetRegressionReport, JsonHasTheDocumentedFields) {
  const nlohmann::json j = nlohmann::json::parse(render_met_regression_json(build_met_regression_report()));
  ASSERT_TRUE(j["models"].is_array());
  bool saw_sato = false;
  for (const auto& model : j["models"]) {
    for (const char* field : {"citation", "group", "formula", "m", "paper_m", "subjects", "load_unit",
                              "time_unit", "valid_range", "provenance", "set"}) {
      EXPECT_TRUE(model.contains(field)) << field;
    }
    if (model["citation"] == "Sato et al. 1984") {
      saw_sato = true;
      EXPECT_EQ(model["group"], "shoulder");
      EXPECT_EQ(model["formula"], "MET[min] = 0.398*f^-1.29");
      EXPECT_NEAR(model["m"].get<double>(), 0.427, 0.0005);
      EXPECT_EQ(model["paper_m"].get<double>(), 0.427);
    }
    if (model["key"] == "rohmert_1960") {
      EXPECT_TRUE(model["paper_m"].is_null());
    }
  }
  EXPECT_TRUE(saw_sato);
  ASSERT_EQ(j["groups"].size(), 4u);
  EXPECT_EQ(j["regression"]["points"], 84);
}

TEST(MetRegressionReport, TableShowsTheDisagreement) {
  const std::string table = render_met_regression_table(build_met_regression_report());
  EXPECT_NE(table.find("Mathiassen & Åhsberg 1999"), std::string::npos);
  EXPECT_NE(table.find("DISAGREES with paper (m - paper m = -0.0382)"), std::string::npos);
  EXPECT_NE(table.find("0.4274"), std::string::npos);
}

TEST(MetRegressionReport, FormatParser) {
  EXPECT_EQ(parse_met_regression_format("table"), MetRegressionFormat::table);
  EXPECT_EQ(parse_met_regression_format("json"), MetRegressionFormat::json);
  EXPECT_THROW((void)parse_met_regression_format("csv"), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::reports
