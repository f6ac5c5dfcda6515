#include "reports/met_regression_report.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "reports/program_version.hpp"

namespace ergopop::reports {

namespace {

constexpr double kGridStep = 0.01;
constexpr double kPercentPerFraction = 100.0;
constexpr int kJsonIndent = 2;

std::string status_text(const MetRegressionRow& row) {
  if (!row.m_min) return "formula not confirmed: paper's m only";
  if (!row.agrees_with_paper) return "";
  const double difference = *row.m_min - *row.model->paper_m_min;
  return *row.agrees_with_paper ? "agrees with paper"
                                : fmt::format("DISAGREES with paper (m - paper m = {:+.4f})", difference);
}

std::string optional_number(const std::optional<double>& value, int decimals) {
  return value ? fmt::format("{:.{}f}", *value, decimals) : std::string("-");
}

nlohmann::json json_number(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json json_statistics(const models::SampleStatistics& stats) {
  return {{"count", stats.count}, {"mean", json_number(stats.mean)}, {"sd", json_number(stats.sample_sd)}};
}

nlohmann::json json_model(const MetRegressionRow& row) {
  const models::MetModel& model = *row.model;
  nlohmann::json j;
  j["key"] = model.key;
  j["citation"] = model.citation;
  j["reference"] = model.reference;
  j["set"] = models::to_string(model.set);
  j["group"] = model.group;
  j["subjects"] = model.subjects;
  if (model.formula) {
    j["formula"] = models::formula_text(*model.formula);
    j["load_unit"] = models::to_string(model.formula->load_unit);
    j["time_unit"] = models::to_string(model.formula->time_unit);
  } else {
    j["formula"] = nullptr;
    j["load_unit"] = nullptr;
    j["time_unit"] = nullptr;
  }
  j["valid_range"] = model.valid_range ? nlohmann::json{{"min_fraction", model.valid_range->min_fraction},
                                                        {"max_fraction", model.valid_range->max_fraction}}
                                       : nlohmann::json(nullptr);
  j["m"] = json_number(row.m_min);
  j["paper_m"] = json_number(model.paper_m_min);
  j["agrees_with_paper"] =
      row.agrees_with_paper ? nlohmann::json(*row.agrees_with_paper) : nlohmann::json(nullptr);
  j["provenance"] = model.provenance;
  return j;
}

}  // namespace

MetRegressionReport build_met_regression_report() {
  MetRegressionReport report;
  for (const models::MetModel& model : models::met_models()) {
    MetRegressionRow row;
    row.model = &model;
    row.m_min = models::regress_fatigue_resistance(model);
    if (row.m_min && model.paper_m_min) {
      row.agrees_with_paper = std::fabs(*row.m_min - *model.paper_m_min) <= kPaperAgreementTolerance_min;
    }
    report.rows.push_back(row);
  }
  for (const models::PublishedFatigueResistance& published : models::kPaperFatigueResistance) {
    std::vector<double> computed;
    std::vector<double> computed_or_printed;
    for (const MetRegressionRow& row : report.rows) {
      if (row.model->muscle_group != published.group) continue;
      if (row.m_min) computed.push_back(*row.m_min);
      if (row.m_min) {
        computed_or_printed.push_back(*row.m_min);
      } else if (row.model->paper_m_min) {
        computed_or_printed.push_back(*row.model->paper_m_min);
      }
    }
    report.groups.push_back({published.group, models::sample_statistics(computed),
                             models::sample_statistics(computed_or_printed), published.resistance,
                             published.model_count});
  }
  return report;
}

MetRegressionFormat parse_met_regression_format(std::string_view text) {
  if (text == "table") return MetRegressionFormat::table;
  if (text == "json") return MetRegressionFormat::json;
  throw std::invalid_argument("unknown --format '" + std::string(text) + "': expected table or json");
}

std::string render_met_regression_table(const MetRegressionReport& report) {
  std::string out = program_version_line() + "\n\n";
  out += fmt::format(
      "Fatigue resistance m (minutes) regressed from published MET models: m = sum p(x)MET(x) / sum p(x)^2,\n"
      "p(x) = -ln(x)/x, x = {:.2f} ... {:.2f} step {:.2f} ({} points) (Ma, Chablat, Bennis et al.)\n\n",
      models::kRegressionFirstPercent / kPercentPerFraction,
      models::kRegressionLastPercent / kPercentPerFraction, kGridStep, models::kRegressionPointCount);
  out += fmt::format("{:<20} {:<10} {:<34} {:>7} {:>8}  {}\n", "set", "group", "citation", "m", "paper m",
                     "status");
  for (const MetRegressionRow& row : report.rows) {
    const std::string status = status_text(row);
    // A row without a status ends at its last number (no trailing blanks in a text a user may diff).
    out += fmt::format("{:<20} {:<10} {:<34} {:>7} {:>8}{}{}\n", models::to_string(row.model->set),
                       row.model->group, row.model->citation, optional_number(row.m_min, 4),
                       optional_number(row.model->paper_m_min, 3), status.empty() ? "" : "  ", status);
  }
  out += fmt::format("\nPer muscle group (paper's pool; sd is the sample SD)\n");
  out += fmt::format("{:<10} {:>5} {:>8} {:>8}   {:>5} {:>8} {:>8}   {:>8} {:>8} {:>9}\n", "group", "n",
                     "mean", "sd", "n*", "mean*", "sd*", "paper", "paper sd", "paper n");
  for (const MetRegressionGroup& g : report.groups) {
    out += fmt::format("{:<10} {:>5} {:>8} {:>8}   {:>5} {:>8} {:>8}   {:>8.4f} {:>8.4f} {:>9}\n",
                       models::to_string(g.group), g.computed.count, optional_number(g.computed.mean, 4),
                       optional_number(g.computed.sample_sd, 4), g.computed_or_printed.count,
                       optional_number(g.computed_or_printed.mean, 4),
                       optional_number(g.computed_or_printed.sample_sd, 4), g.paper.mean_min, g.paper.sd_min,
                       g.paper_model_count);
  }
  out +=
      "n, mean, sd: regressed m of the confirmed formulas; n*, mean*, sd*: regressed where the formula is\n"
      "confirmed, else the paper's printed m.\n";
  return out;
}

std::string render_met_regression_json(const MetRegressionReport& report) {
  nlohmann::json j;
  j["ergopop_version"] = kVersion;
  j["ergopop_source_commit"] = kSourceCommit;
  j["regression"] = {{"x_first", models::kRegressionFirstPercent / kPercentPerFraction},
                     {"x_last", models::kRegressionLastPercent / kPercentPerFraction},
                     {"x_step", kGridStep},
                     {"points", models::kRegressionPointCount},
                     {"agreement_tolerance_min", kPaperAgreementTolerance_min}};
  j["models"] = nlohmann::json::array();
  for (const MetRegressionRow& row : report.rows) j["models"].push_back(json_model(row));
  j["groups"] = nlohmann::json::array();
  for (const MetRegressionGroup& g : report.groups) {
    j["groups"].push_back({{"group", models::to_string(g.group)},
                           {"computed", json_statistics(g.computed)},
                           {"computed_or_printed", json_statistics(g.computed_or_printed)},
                           {"paper", {{"mean", g.paper.mean_min}, {"sd", g.paper.sd_min}}},
                           {"paper_model_count", g.paper_model_count}});
  }
  return j.dump(kJsonIndent) + "\n";
}

std::string render_met_regression(const MetRegressionReport& report, MetRegressionFormat format) {
  return format == MetRegressionFormat::json ? render_met_regression_json(report)
                                             : render_met_regression_table(report);
}

}  // namespace ergopop::reports
