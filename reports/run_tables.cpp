#include "reports/run_tables.hpp"

#include <cmath>

#include <fmt/format.h>

#include <ergopop/version.hpp>

#include "models/human_status.hpp"
#include "reports/percentile_names.hpp"
#include "reports/program_version.hpp"
#include "reports/shift_tables.hpp"
#include "reports/study_json.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/pipeline/task_load_history.hpp"

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

namespace {

// The note under a joint whose model ignores the rows' fatigue resistance, so that equal rows read as meant.
void note_rows_without_resistance(const JointGrid& j, Table& t) {
  if (j.depends_on_resistance) return;
  t.notes.push_back(
      "Every row is the same: this joint's fatigue model takes its rates from the joint's region "
      "(the three-compartment model's F and R, models/three_compartment_parameters.hpp), not from the "
      "worker's fatigue resistance m, which only the Ma models use.");
}

std::string sigma_label(const char* symbol, double k) {
  if (k == 0.0) return symbol;
  return fmt::format("{}{}{}σ", symbol, k > 0 ? "+" : "−",
                     std::abs(k) == 1.0 ? "" : fmt::format("{:g}", std::abs(k)));
}

// ASCII names of a row or column for CSV and JSON: "S-2sd", "m+1sd".
std::string sigma_key(const char* symbol, double k) { return fmt::format("{}{:+g}sd", symbol, k); }

std::string percent(double fraction) { return fmt::format("{:.1f} %", 100.0 * fraction); }

std::string seconds(double s) { return std::isfinite(s) ? fmt::format("{:.4g}", s) : "∞"; }

// ∞ (not exhausted within the horizon, or an endless MET) is "not_exhausted" in CSV and JSON.
Cell seconds_cell(double s) {
  return std::isfinite(s) ? Cell::number(s, seconds(s)) : Cell::label(seconds(s), kNotExhaustedJson);
}
Cell percent_cell(double fraction) { return Cell::number(fraction, percent(fraction)); }

std::vector<Column> strength_columns(const PercentileGrid& grid, std::string corner, std::string corner_key) {
  std::vector<Column> columns{{std::move(corner), std::move(corner_key)}};
  for (double k : grid.strength_sigmas) columns.push_back({sigma_label("S", k), sigma_key("S", k)});
  return columns;
}

TableSection met_section(const PercentileGrid& grid, bool by_model) {
  TableSection section{"Maximum endurance time of the reference worker", {}, {}};
  std::string note =
      "Paper: table \"Maximum endurance time of shoulder and elbow joints\". Columns: strength S + kσ; rows: "
      "fatigue resistance m̄ + jσ_m; ";
  note += by_model
              ? "MET = the endurance under the task's load history and each joint's fatigue model, seconds "
                "(∞: not exhausted within the evaluation horizon)."
              : "MET = −m·ln f / f (eq. 3), seconds.";
  section.notes.push_back(note);
  for (const JointGrid& j : grid.joints) {
    Table t{fmt::format("grid.met_s.{}", j.label),
            j.label,
            {},
            strength_columns(grid, "MET [s]", "fatigue_resistance"),
            {},
            {}};
    std::vector<Cell> load{Cell::label("relative load f", "relative_load")};
    for (double f : j.relative_load) load.push_back(Cell::number(f, fmt::format("{:.4f}", f)));
    t.add_row(std::move(load), "1");
    for (std::size_t r = 0; r < j.met_s.size(); ++r) {
      std::vector<Cell> row{
          Cell::label(fmt::format("{} = {:.4f} min", sigma_label("m̄", grid.met_resistance_sigmas[r]),
                                  j.met_resistance_min[r]),
                      sigma_key("m", grid.met_resistance_sigmas[r]))};
      for (double met : j.met_s[r]) row.push_back(seconds_cell(met));
      t.add_row(std::move(row), "s");
    }
    note_rows_without_resistance(j, t);
    section.tables.push_back(std::move(t));
  }
  return section;
}

TableSection normalized_section(const PercentileGrid& grid) {
  TableSection section{
      "Normalized strength of the mean worker (m̄, S)",
      {"Paper: table \"Normalized shoulder joint strength in the drilling operation\": HS_i/HS_max, "
       "(HS_i − HS_{i+1})/HS_max (the loss over the step ending at t_i) and (HS_max − HS_i)/HS_max."},
      {}};
  Table t{"grid.normalized_strength", "", {}, {{"Time [s]", "measure"}}, {}, {}};
  for (double time : grid.time_s)
    t.columns.push_back({fmt::format("{:g}", time), fmt::format("t={:g}s", time)});
  const models::HumanStatusHistory status = mean_worker_status(grid);
  for (std::size_t j = 0; j < status.joint_count(); ++j) {
    const std::string& label = status.joint_names()[j];
    std::vector<Cell> normalized{Cell::label(label + " HS_i/HS_max", label + ".normalized")};
    std::vector<Cell> step{Cell::label(label + " (HS_i − HS_i+1)/HS_max", label + ".step_loss")};
    std::vector<Cell> cumulative{Cell::label(label + " (HS_max − HS_i)/HS_max", label + ".cumulative_loss")};
    for (std::size_t i = 0; i < status.time_count(); ++i) {
      normalized.push_back(percent_cell(status.normalized(i, j)));
      step.push_back(percent_cell(i == 0 ? 0.0 : status.step_loss(i - 1, j)));
      cumulative.push_back(percent_cell(status.cumulative_loss(i, j)));
    }
    t.add_row(std::move(normalized), "fraction");
    t.add_row(std::move(step), "fraction");
    t.add_row(std::move(cumulative), "fraction");
  }
  section.tables.push_back(std::move(t));
  return section;
}

TableSection reduction_section(const PercentileGrid& grid, bool by_model) {
  TableSection section{
      fmt::format("Strength reduction at the end of the task ({:g} s)", grid.duration_s), {}, {}};
  std::string note =
      by_model ? "Paper: table \"Normalized torque strength reduction\": (HS_max − HS_T)/HS_max from each "
                 "joint's fatigue model under the task's load history (recovery included). A cell "
               : "Paper: table \"Normalized torque strength reduction\": (HS_max − HS_T)/HS_max = "
                 "1 − exp(−f·T/m). A cell ";
  note +=
      "reads \"fails at t s\" where the worker cannot sustain the task (MET < T); the value the paper prints "
      "there, the reduction had the load been held to T, follows in brackets.";
  section.notes.push_back(note);
  for (const JointGrid& j : grid.joints) {
    Table t{fmt::format("grid.reduction_at_end.{}", j.label),          j.label, {},
            strength_columns(grid, "reduction", "fatigue_resistance"), {},      {}};
    for (std::size_t r = 0; r < j.reduction_at_end.size(); ++r) {
      std::vector<Cell> row{Cell::label(sigma_label("m̄", grid.reduction_resistance_sigmas[r]),
                                        sigma_key("m", grid.reduction_resistance_sigmas[r]))};
      for (std::size_t c = 0; c < j.reduction_at_end[r].size(); ++c) {
        const auto& cell = j.reduction_at_end[r][c];
        row.push_back(cell ? percent_cell(*cell)
                           : Cell::label(fmt::format("fails at {} s ({})", seconds(j.reduction_met_s[r][c]),
                                                     percent(j.reduction_if_held[r][c])),
                                         kExhaustedJson)
                                 .flag());
      }
      t.add_row(std::move(row), "fraction");
    }
    note_rows_without_resistance(j, t);
    section.tables.push_back(std::move(t));
  }
  return section;
}

TableSection population_section(const PopulationSummary& p, double duration_s, bool by_model) {
  std::string quantiles = fmt::format("Quantiles: {}", p.quantile_method);
  if (p.quantile_rank_error_bound > 0.0)
    quantiles += fmt::format(", rank error ≤ {:.3g} %", 100 * p.quantile_rank_error_bound);
  TableSection section{fmt::format("Population: {} workers", p.workers), {quantiles + "."}, {}};
  section.notes.push_back(
      "Exhausted workers are reported as exhausted, never as a strength: a worker exhausted by t ranks below "
      "every HS(t)/HS_max, and a percentile whose type-7 lower rank falls among them reads \"exhausted\" "
      "(CSV and JSON `exhausted`); otherwise it is the type-7 HS(t) at that rank. Exhaustion is absorbing: a "
      "worker exhausted by t counts as exhausted at every later time, the rests of a schedule included "
      "(ma_recovery recovers only the workers not yet exhausted).");
  for (const JointPopulation& j : p.joints) {
    Table t{fmt::format("population.{}", j.label),
            j.label,
            {fmt::format("Cannot sustain {:g} s: **{}** of the workers ({}).", duration_s,
                         percent(j.fraction_not_sustaining), j.not_sustaining)},
            {{"", "quantity"}, {"mean", "mean"}, {"SD", "sd"}, {"95 % CI of mean", "mean_ci95"}},
            {},
            {}};
    for (std::size_t i = 0; i < engine::kReportPercentiles.size(); ++i)
      t.columns.push_back({percentile_key(i), percentile_key(i)});
    // Under a schedule or another model, the moments cover the workers exhausted within the horizon.
    const std::string met_label =
        by_model ? fmt::format("MET [s] (moments: n = {} exhausted)", j.met_s.count) : std::string("MET [s]");
    const auto ci = [](const engine::ConfidenceInterval& c, auto shown) {
      return Cell::interval(c.lower, c.upper, fmt::format("{} – {}", shown(c.lower), shown(c.upper)));
    };
    std::vector<Cell> met{Cell::label(met_label, "met_s"), seconds_cell(j.met_s.mean),
                          seconds_cell(j.met_s.sd), ci(j.met_s.mean_ci95, seconds)};
    for (double v : j.met_s.percentiles) met.push_back(seconds_cell(v));
    t.add_row(std::move(met), "s");
    const DistributionSummary& r = j.reduction_at_end;
    if (r.count > 0) {
      std::vector<Cell> row{
          Cell::label(fmt::format("reduction at {:g} s (n = {})", duration_s, r.count), "reduction_at_end"),
          percent_cell(r.mean), percent_cell(r.sd), ci(r.mean_ci95, percent)};
      for (double v : r.percentiles) row.push_back(percent_cell(v));
      t.add_row(std::move(row), "fraction");
    }
    for (std::size_t time = 0; time < p.time_s.size(); ++time) {
      std::vector<Cell> row{Cell::label(fmt::format("HS/HS_max at {:g} s ({} exhausted)", p.time_s[time],
                                                    percent(j.fraction_exhausted[time])),
                                        fmt::format("normalized_strength.t={:g}s", p.time_s[time])),
                            Cell::empty(), Cell::empty(), Cell::empty()};
      // NaN: the percentile falls among the exhausted (studies/runs/exhausted_percentiles.hpp).
      for (double v : j.normalized_strength[time])
        row.push_back(std::isnan(v) ? Cell::label("exhausted", kExhaustedJson) : percent_cell(v));
      t.add_row(std::move(row), "fraction");
    }
    section.tables.push_back(std::move(t));
  }
  return section;
}

}  // namespace

Table at_risk_table(const PopulationSummary& p, double duration_s) {
  Table t{"population.at_risk",
          "Workers at risk",
          {},
          {{"joint", "joint"}, {fmt::format("cannot hold {:g} s", duration_s), "not_sustaining"}},
          {},
          {}};
  for (double time : p.time_s)
    t.columns.push_back(
        {fmt::format("exhausted by {:g} s", time), fmt::format("exhausted_by_t={:g}s", time)});
  for (const JointPopulation& j : p.joints) {
    std::vector<Cell> row{Cell::text(j.label), percent_cell(j.fraction_not_sustaining)};
    for (double f : j.fraction_exhausted) row.push_back(percent_cell(f));
    t.add_row(std::move(row), "fraction");
  }
  return t;
}

namespace {

// Percent capable (studies/runs/percent_capable.hpp), only for joints with a published strength, so that
// calibrated studies' outputs do not change.
TableSection capable_section(const std::vector<CapableJoint>& capable) {
  TableSection section{"Percent capable", {}, {}};
  section.notes.push_back(
      "Share of the workers whose published strength at the task posture exceeds the torque the task "
      "requires of them (S > |τ|, as 3DSSPP reports it), with the percentiles of strength and required "
      "torque over the workers.");
  Table t{"population.percent_capable",
          "",
          {},
          {{"joint", "joint"},
           {"action", "action"},
           {"model", "model"},
           {"capable", "fraction_capable"},
           {"strength p5 [N·m]", "strength_p5_nm"},
           {"p50", "strength_p50_nm"},
           {"p95", "strength_p95_nm"},
           {"required p50 [N·m]", "required_torque_p50_nm"},
           {"p95", "required_torque_p95_nm"}},
          {},
          {}};
  const auto torque = [](double nm) { return Cell::number(nm, fmt::format("{:.4g}", nm)); };
  for (const CapableJoint& c : capable)
    t.add_row({Cell::text(c.label), Cell::text(c.action), Cell::text(c.model),
               Cell::number(c.fraction_capable, fmt::format("{:.2f} %", 100.0 * c.fraction_capable)),
               torque(c.strength_p5_nm), torque(c.strength_p50_nm), torque(c.strength_p95_nm),
               torque(c.torque_p50_nm), torque(c.torque_p95_nm)});
  section.tables.push_back(std::move(t));
  return section;
}

// The load history and the fatigue model of each joint, for runs off the paper's closed forms.
std::string fatigue_line(const Study& s) {
  std::string out = "Load: ";
  out += s.task.schedule ? fmt::format("work {:g} s, rest {:g} s, repeated", s.task.schedule->work_s,
                                       s.task.schedule->rest_s)
                         : std::string("the posture held without pause");
  out += fmt::format(" (endurance evaluated up to {:g} s)", endurance_horizon_s(s.task));
  out += ". Fatigue model:";
  for (std::size_t i = 0; i < s.joints.size(); ++i)
    out += fmt::format("{} {} `{}`{}", i == 0 ? "" : ",", s.joints[i].label, s.joints[i].fatigue_model,
                       s.joints[i].recovery_rate_per_min ? fmt::format(" (R = {:g} min⁻¹, set by the study)",
                                                                       *s.joints[i].recovery_rate_per_min)
                                                         : std::string());
  return out + ".";
}

}  // namespace

TableDocument run_document(const RunResult& result) {
  if (result.shift) return shift_document(result);
  const Study& s = result.study;
  TableDocument doc{fmt::format("{}: {}", program_version_line(), s.name), {}, {}};
  if (!s.description.empty()) doc.notes.push_back(s.description);
  doc.notes.push_back(fmt::format("Study `{}`, seed {}, {} workers, {:g} s task reported every {:g} s.",
                                  s.source, s.seed, s.workers, s.task.duration_s,
                                  s.task.reporting_interval_s));
  doc.notes.push_back(fmt::format("Strength: {}", result.strength_provenance));
  // Only when the feet carry the body: the paper's fixed pelvis keeps its output unchanged.
  if (s.task.support == models::BodySupport::standing)
    doc.notes.push_back(
        "Support: standing. The feet carry the body's weight and the loads (ground reactions split between "
        "the feet by the lever rule sideways, the remaining couples in the proportion the body's weight is "
        "shared, `models/ground_reaction.hpp`), so hip, knee and ankle torques are those of a standing "
        "person; without external loads both centres of pressure lie under the body's centre of mass, with "
        "loads that they stay under the feet is not checked.");
  const bool by_model = needs_general_fatigue_path(s);
  if (by_model) doc.notes.push_back(fatigue_line(s));
  doc.sections.push_back(met_section(result.grid, by_model));
  doc.sections.push_back(normalized_section(result.grid));
  doc.sections.push_back(reduction_section(result.grid, by_model));
  doc.sections.push_back(population_section(result.population, s.task.duration_s, by_model));
  if (!result.capable.empty()) doc.sections.push_back(capable_section(result.capable));
  return doc;
}

}  // namespace ergopop::reports
