// CSV rendering of a run, in long form: one value per line, "section,joint,row,column,value",
// so that any spreadsheet or data-frame tool can pivot it. Rows and columns are named by their
// percentile (S-2sd, m+1sd, p50) or time (t=30s).
#include <fmt/format.h>

#include <ergopop/version.hpp>

#include "reports/percentile_names.hpp"
#include "reports/run_report.hpp"
#include "reports/study_json.hpp"
#include "reports/table_formats.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

namespace {

std::string sigma_name(const char* symbol, double k) { return fmt::format("{}{:+g}sd", symbol, k); }

// Shortest text that reads back to the same double; "not_exhausted" for an endless time (studies/SCHEMA.md,
// "The JSON result"); empty for a value that does not exist.
std::string value_text(double v) {
  return std::isfinite(v) ? fmt::format("{}", v) : (v > 0 ? std::string(kNotExhaustedJson) : "");
}
// An HS(t) percentile: NaN is an exhausted one (studies/runs/exhausted_percentiles.hpp).
std::string capacity_text(double v) { return std::isnan(v) ? std::string(kExhaustedJson) : value_text(v); }

class CsvWriter {
 public:
  CsvWriter() { text_ = "section,joint,row,column,value\n"; }
  void add(std::string_view section, std::string_view joint, std::string_view row, std::string_view column,
           const std::string& value) {
    text_ += fmt::format("{},{},{},{},{}\n", csv_field(section), csv_field(joint), csv_field(row),
                         csv_field(column), csv_field(value));
  }
  [[nodiscard]] std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

void grid_rows(CsvWriter& csv, const PercentileGrid& grid) {
  for (const JointGrid& j : grid.joints) {
    for (std::size_t c = 0; c < grid.strength_sigmas.size(); ++c) {
      const std::string col = sigma_name("S", grid.strength_sigmas[c]);
      csv.add("grid.relative_load", j.label, "", col, value_text(j.relative_load[c]));
      csv.add("grid.strength_nm", j.label, "", col, value_text(j.strength_nm[c]));
      for (std::size_t r = 0; r < j.met_s.size(); ++r)
        csv.add("grid.met_s", j.label, sigma_name("m", grid.met_resistance_sigmas[r]), col,
                value_text(j.met_s[r][c]));
      for (std::size_t r = 0; r < j.reduction_at_end.size(); ++r) {
        const std::string row = sigma_name("m", grid.reduction_resistance_sigmas[r]);
        const auto& cell = j.reduction_at_end[r][c];
        csv.add("grid.reduction_at_end", j.label, row, col, cell ? value_text(*cell) : kExhaustedJson);
        csv.add("grid.reduction_if_held", j.label, row, col, value_text(j.reduction_if_held[r][c]));
      }
    }
    for (std::size_t t = 0; t < grid.time_s.size(); ++t)
      csv.add("grid.normalized_strength", j.label, "m+0sd,S+0sd", fmt::format("t={:g}s", grid.time_s[t]),
              value_text(j.normalized_strength[t]));
  }
}

void distribution_rows(CsvWriter& csv, std::string_view section, std::string_view joint,
                       const DistributionSummary& d) {
  csv.add(section, joint, "", "count", fmt::format("{}", d.count));
  if (d.count == 0) return;
  csv.add(section, joint, "", "mean", value_text(d.mean));
  csv.add(section, joint, "", "sd", value_text(d.sd));
  csv.add(section, joint, "", "mean_ci95_lower", value_text(d.mean_ci95.lower));
  csv.add(section, joint, "", "mean_ci95_upper", value_text(d.mean_ci95.upper));
  csv.add(section, joint, "", "min", value_text(d.min));
  csv.add(section, joint, "", "max", value_text(d.max));
  for (std::size_t i = 0; i < d.percentiles.size(); ++i)
    csv.add(section, joint, "", percentile_key(i), value_text(d.percentiles[i]));
}

void population_rows(CsvWriter& csv, const PopulationSummary& p) {
  for (const JointPopulation& j : p.joints) {
    distribution_rows(csv, "population.met_s", j.label, j.met_s);
    distribution_rows(csv, "population.reduction_at_end", j.label, j.reduction_at_end);
    csv.add("population.not_sustaining", j.label, "", "count", fmt::format("{}", j.not_sustaining));
    csv.add("population.not_sustaining", j.label, "", "fraction", value_text(j.fraction_not_sustaining));
    for (std::size_t t = 0; t < p.time_s.size(); ++t) {
      const std::string time = fmt::format("t={:g}s", p.time_s[t]);
      csv.add("population.fraction_exhausted", j.label, "", time, value_text(j.fraction_exhausted[t]));
      for (std::size_t i = 0; i < engine::kReportPercentiles.size(); ++i)
        csv.add("population.normalized_strength", j.label, percentile_key(i), time,
                capacity_text(j.normalized_strength[t][i]));
    }
  }
}

// Percent capable (studies/runs/percent_capable.hpp), as in the JSON and Markdown: only for joints with a
// published strength, so calibrated studies' CSV is unchanged.
void percent_capable_rows(CsvWriter& csv, const std::vector<CapableJoint>& capable) {
  constexpr std::string_view section = "population.percent_capable";
  for (const CapableJoint& c : capable) {
    csv.add(section, c.label, "", "action", c.action);
    csv.add(section, c.label, "", "model", c.model);
    csv.add(section, c.label, "", "fraction_capable", value_text(c.fraction_capable));
    csv.add(section, c.label, "", "strength_p5_nm", value_text(c.strength_p5_nm));
    csv.add(section, c.label, "", "strength_p50_nm", value_text(c.strength_p50_nm));
    csv.add(section, c.label, "", "strength_p95_nm", value_text(c.strength_p95_nm));
    csv.add(section, c.label, "", "required_torque_p50_nm", value_text(c.torque_p50_nm));
    csv.add(section, c.label, "", "required_torque_p95_nm", value_text(c.torque_p95_nm));
  }
}

}  // namespace

std::string render_csv(const RunResult& result) {
  CsvWriter csv;
  csv.add("run", "", "", "ergopop_version", kVersion);
  csv.add("run", "", "", "ergopop_source_commit", kSourceCommit);
  csv.add("run", "", "", "study", result.study.name);
  csv.add("run", "", "", "source", result.study.source);
  csv.add("run", "", "", "seed", fmt::format("{}", result.study.seed));
  csv.add("run", "", "", "workers", fmt::format("{}", result.study.workers));
  if (const auto& schedule = result.study.task.schedule) {
    csv.add("run", "", "", "schedule_work_s", fmt::format("{}", schedule->work_s));
    csv.add("run", "", "", "schedule_rest_s", fmt::format("{}", schedule->rest_s));
  }
  // The paper's case (held posture, Ma model) keeps its rows unchanged.
  if (needs_general_fatigue_path(result.study))
    for (const OutcomeJointSpec& j : result.study.joints)
      csv.add("run", j.label, "", "fatigue_model", j.fatigue_model);
  grid_rows(csv, result.grid);
  population_rows(csv, result.population);
  percent_capable_rows(csv, result.capable);
  return csv.take();
}

}  // namespace ergopop::reports
