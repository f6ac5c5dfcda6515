// JSON rendering of a run; the schema is documented in studies/SCHEMA.md.
#include <cmath>

#include <nlohmann/json.hpp>

#include "reports/percentile_names.hpp"
#include "reports/run_report.hpp"
#include "reports/study_json.hpp"

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

namespace {

using Json = nlohmann::ordered_json;

// JSON has no infinity or NaN (studies/SCHEMA.md, "The JSON result"): an endless MET (zero load) is written
// "not_exhausted", an exhausted HS(t) percentile (NaN, studies/runs/exhausted_percentiles.hpp) "exhausted".
Json number(double value) {
  if (std::isnan(value)) return kExhaustedJson;
  return std::isfinite(value) ? Json(value) : Json(kNotExhaustedJson);
}

Json distribution_json(const DistributionSummary& d) {
  Json out = {{"count", d.count}};
  if (d.count == 0) return out;
  out["mean"] = number(d.mean);
  out["sd"] = number(d.sd);
  out["mean_ci95"] = {number(d.mean_ci95.lower), number(d.mean_ci95.upper)};
  out["min"] = number(d.min);
  out["max"] = number(d.max);
  for (std::size_t i = 0; i < d.percentiles.size(); ++i) out[percentile_key(i)] = number(d.percentiles[i]);
  return out;
}

Json grid_json(const PercentileGrid& grid) {
  Json out = {{"strength_sigmas", grid.strength_sigmas},
              {"met_resistance_sigmas", grid.met_resistance_sigmas},
              {"reduction_resistance_sigmas", grid.reduction_resistance_sigmas},
              {"duration_s", grid.duration_s}};
  Json relative_load, strength, met_m, met, red_m, reduction, held;
  Json normalized = {{"time_s", grid.time_s}};
  for (const JointGrid& j : grid.joints) {
    relative_load[j.label] = j.relative_load;
    strength[j.label] = j.strength_nm;
    met_m[j.label] = j.met_resistance_min;
    met[j.label] = j.met_s;
    red_m[j.label] = j.reduction_resistance_min;
    Json rows = Json::array();
    for (const auto& row : j.reduction_at_end) {
      Json cells = Json::array();
      // No value: the worker of that cell is exhausted before the end of the task.
      for (const auto& cell : row) cells.push_back(cell ? Json(*cell) : Json(kExhaustedJson));
      rows.push_back(cells);
    }
    reduction[j.label] = rows;
    held[j.label] = j.reduction_if_held;
    normalized[j.label] = j.normalized_strength;
  }
  out["relative_load"] = relative_load;
  out["strength_nm"] = strength;
  out["met_resistance_min"] = met_m;
  out["met_s"] = met;
  out["normalized_strength"] = normalized;
  out["reduction_resistance_min"] = red_m;
  out["reduction_at_end"] = reduction;
  out["reduction_if_held"] = held;
  return out;
}

Json population_json(const PopulationSummary& p) {
  Json out = {{"workers", p.workers},
              {"quantile_method", p.quantile_method},
              {"quantile_rank_error_bound", p.quantile_rank_error_bound},
              {"time_s", p.time_s}};
  for (const JointPopulation& j : p.joints) {
    Json normalized;
    for (std::size_t i = 0; i < engine::kReportPercentiles.size(); ++i) {
      Json per_time = Json::array();
      for (const PercentileValues& at_t : j.normalized_strength) per_time.push_back(number(at_t[i]));
      normalized[percentile_key(i)] = per_time;
    }
    out[j.label] = {
        {"met_s", distribution_json(j.met_s)}, {"reduction_at_end", distribution_json(j.reduction_at_end)},
        {"not_sustaining", j.not_sustaining},  {"fraction_not_sustaining", j.fraction_not_sustaining},
        {"normalized_strength", normalized},   {"fraction_exhausted", j.fraction_exhausted}};
  }
  return out;
}

}  // namespace

std::string render_json(const RunResult& result) {
  Json out = result_header(result.study);
  out["strength_provenance"] = result.strength_provenance;
  out["grid"] = grid_json(result.grid);
  out["population"] = population_json(result.population);
  // Only for published strengths (studies/runs/percent_capable.hpp): calibrated studies' JSON is unchanged.
  if (!result.capable.empty()) {
    Json capable = Json::object();
    for (const CapableJoint& c : result.capable)
      capable[c.label] = {{"action", c.action},
                          {"model", c.model},
                          {"fraction_capable", c.fraction_capable},
                          {"strength_p5_nm", c.strength_p5_nm},
                          {"strength_p50_nm", c.strength_p50_nm},
                          {"strength_p95_nm", c.strength_p95_nm},
                          {"required_torque_p50_nm", c.torque_p50_nm},
                          {"required_torque_p95_nm", c.torque_p95_nm}};
    out["percent_capable"] = std::move(capable);
  }
  return out.dump(2) + "\n";
}

}  // namespace ergopop::reports
