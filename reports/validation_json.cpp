// JSON rendering of `ergopop validate`; the keys are listed in studies/runs/validation.hpp's structs:
// {study, seed, workers, ergopop_version, ergopop_source_commit, validation: {joint, cohort_size, cohorts,
//  center, measured_source, pooled: {...}, statistics: {<key>: {measured, cohorts, mean, median, interval_95,
//  fraction_as_far, fraction_at_most, fraction_at_least}}}}. Reductions are fractions; undefined figures are
//  null.
#include <nlohmann/json.hpp>

#include <cmath>

#include "reports/study_json.hpp"
#include "reports/validation_report.hpp"

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

namespace {

using Json = nlohmann::ordered_json;

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json statistic_json(const CohortStatistic& c) {
  return {{"measured", number(c.measured)},
          {"cohorts", c.cohorts},
          {"mean", number(c.mean)},
          {"median", number(c.median)},
          {"interval_95", {number(c.lower_2_5), number(c.upper_97_5)}},
          {"fraction_as_far", number(c.fraction_as_far)},
          {"fraction_at_most", number(c.fraction_at_most)},
          {"fraction_at_least", number(c.fraction_at_least)}};
}

}  // namespace

std::string render_validation_json(const ValidationResult& r) {
  Json statistics = Json::object();
  for (const CohortStatistic& c : r.statistics) statistics[c.key] = statistic_json(c);
  const Json pooled = {{"workers", r.cohorts * r.cohort_size},
                       {"fraction_not_sustaining", number(r.fraction_not_sustaining)},
                       {"expected_not_sustaining_per_cohort",
                        number(static_cast<double>(r.cohort_size) * r.fraction_not_sustaining)},
                       {"reduction_mean", number(r.pooled_reduction_mean)},
                       {"reduction_sd", number(r.pooled_reduction_sd)}};
  const Json validation = {
      {"joint", r.joint},        {"cohort_size", r.cohort_size},         {"cohorts", r.cohorts},
      {"center", "median"},      {"measured_source", r.measured.source}, {"pooled", pooled},
      {"statistics", statistics}};
  // The layout of every run's JSON (reports/study_json.hpp): study echo, seed, workers, program, results.
  Json out = result_header(r.study);
  out["validation"] = validation;
  return out.dump(2) + "\n";
}

}  // namespace ergopop::reports
