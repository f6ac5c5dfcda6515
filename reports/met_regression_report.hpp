#pragma once
// The `ergopop met-regression` report: every MET model of the library with the fatigue
// resistance m the paper's regression gives it, beside the m the paper prints (flagging where
// they disagree), and per muscle group the mean and sample SD of the m values beside the
// paper's Table "Fatigue resistance m̄ for different muscle groups".
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/fatigue_resistance.hpp"
#include "models/fatigue_resistance_regression.hpp"
#include "models/met_models.hpp"

namespace ergopop::reports {

// A computed m "agrees" with the paper's printed one within this many minutes: twice the
// rounding half-unit of its three printed decimals, to allow for the paper's own arithmetic.
inline constexpr double kPaperAgreementTolerance_min = 0.001;

struct MetRegressionRow {
  const models::MetModel* model = nullptr;
  std::optional<double> m_min;  // regressed; nullopt without a confirmed formula
  // true/false where both m and the paper's m exist, nullopt otherwise.
  std::optional<bool> agrees_with_paper;
};

struct MetRegressionGroup {
  models::MuscleGroup group;
  models::SampleStatistics computed;             // regressed m of the confirmed formulas
  models::SampleStatistics computed_or_printed;  // regressed where possible, else the paper's printed m
  models::FatigueResistance paper;               // the paper's table row
  int paper_model_count = 0;                     // how many models the paper pooled for the row
};

struct MetRegressionReport {
  std::vector<MetRegressionRow> rows;      // library order
  std::vector<MetRegressionGroup> groups;  // the paper's four groups, over the kMaPool set
};

MetRegressionReport build_met_regression_report();

enum class MetRegressionFormat { table, json };

// "table" or "json"; anything else throws std::invalid_argument naming the accepted values.
MetRegressionFormat parse_met_regression_format(std::string_view text);

// Whole output as one string (written by the caller in one go, so no partial output).
std::string render_met_regression_table(const MetRegressionReport& report);
std::string render_met_regression_json(const MetRegressionReport& report);
std::string render_met_regression(const MetRegressionReport& report, MetRegressionFormat format);

}  // namespace ergopop::reports
