#include "reports/study_json.hpp"

#include <cmath>
#include <numbers>

#include "models/joint_table.hpp"

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

namespace {

// A calibrated strength with its calibration; a published one (anderson_2007, harbo_2012) by model and
// action only, since its numbers come from the source.
nlohmann::ordered_json strength_json(const studies::StrengthSpec& s) {
  if (s.model != "calibrated") return {{"model", s.model}, {"action", s.action}};
  return {{"model", s.model},
          {"action", s.action},
          {"relative_load_at_mean", s.relative_load_at_mean},
          {"cv", s.cv},
          {"female_ratio", s.female_ratio}};
}

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

// Joints with a non-zero value, by name, in degrees (or deg/s, deg/s²).
nlohmann::ordered_json joint_map_deg(const models::JointVector& values_rad) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (int j = 0; j < models::kJointCount; ++j)
    if (values_rad(j) != 0.0) out[std::string(models::joint_name(j))] = values_rad(j) * kDegreesPerRadian;
  return out;
}

nlohmann::ordered_json vector3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::ordered_json anthropometry_json(const AnthropometryLaw& law) {
  if (law.fixed()) return {{"stature_m", law.stature_mean_m}, {"mass_kg", std::exp(law.mass_log_mean)}};
  return {{"set", law.set},
          {"stature_mean_m", law.stature_mean_m},
          {"stature_sd_m", law.stature_sd_m},
          {"mass_log_mean_ln_kg", law.mass_log_mean},
          {"mass_log_sd", law.mass_log_sd},
          {"stature_log_mass_correlation", law.correlation}};
}

}  // namespace

nlohmann::ordered_json study_to_json(const Study& study) {
  nlohmann::ordered_json loads = nlohmann::ordered_json::array();
  for (const LoadSpec& load : study.task.state.loads)
    loads.push_back({{"point", load.point},
                     {"force_n", vector3(load.force_world_n)},
                     {"moment_nm", vector3(load.moment_world_nm)}});
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  for (const OutcomeJointSpec& j : study.joints) {
    nlohmann::ordered_json resistance = {
        {"mean", j.resistance.mean_min}, {"sd", j.resistance.sd_min}, {"lower", j.resistance.lower_min}};
    resistance["upper"] = std::isfinite(j.resistance.upper_min)
                              ? nlohmann::ordered_json(j.resistance.upper_min)
                              : nlohmann::ordered_json(nullptr);
    joints.push_back({{"label", j.label},
                      {"joint", j.joint_name},
                      {"muscle_group", j.muscle_group},
                      {"strength", strength_json(j.strength)},
                      {"fatigue_resistance_min", resistance},
                      {"fatigue_model", j.fatigue_model}});
    // Absent: the default R = 2.4 min⁻¹ of models/ma_recovery_model.hpp.
    if (j.recovery_rate_per_min) joints.back()["recovery_rate_per_min"] = *j.recovery_rate_per_min;
  }
  const PopulationSpec& p = study.population;
  nlohmann::ordered_json population = {
      {"female_fraction", p.female_fraction},
      {"reference_body", {{"stature_m", p.reference_stature_m}, {"mass_kg", p.reference_mass_kg}}}};
  if (p.female_fraction < 1.0) population["male"] = anthropometry_json(p.male);
  if (p.female_fraction > 0.0) population["female"] = anthropometry_json(p.female);
  if (!p.strength_correlation.empty())
    population["strength_correlation"] = {{"actions", p.strength_correlation.actions},
                                          {"matrix", p.strength_correlation.matrix}};
  if (p.age_years)
    population["age_years"] = {
        {"male", {{"min", (*p.age_years)[0].min_years}, {"max", (*p.age_years)[0].max_years}}},
        {"female", {{"min", (*p.age_years)[1].min_years}, {"max", (*p.age_years)[1].max_years}}}};
  nlohmann::ordered_json out = {
      {"name", study.name},
      {"description", study.description},
      {"source", study.source},
      {"task",
       {{"duration_s", study.task.duration_s},
        {"reporting_interval_s", study.task.reporting_interval_s},
        {"state",
         {{"posture_deg", joint_map_deg(study.task.state.angle_rad)},
          {"velocity_deg_s", joint_map_deg(study.task.state.velocity_rad_s)},
          {"acceleration_deg_s2", joint_map_deg(study.task.state.acceleration_rad_s2)},
          {"loads", loads}}}}},
      {"population", population},
      {"joints", joints},
      {"grid",
       {{"strength_sigmas", study.grid.strength_sigmas},
        {"met_resistance_sigmas", study.grid.met_resistance_sigmas},
        {"reduction_resistance_sigmas", study.grid.reduction_resistance_sigmas}}},
      {"workers", study.workers},
      {"seed", study.seed}};
  if (study.task.schedule)
    out["task"]["schedule"] = {{"work_s", study.task.schedule->work_s},
                               {"rest_s", study.task.schedule->rest_s}};
  // Absent: the paper's fixed pelvis.
  if (study.task.support == models::BodySupport::standing) out["task"]["support"] = "standing";
  if (study.validation) {
    const ValidationSpec& v = *study.validation;
    out["validation"] = {{"joint", v.joint},
                         {"cohort_size", v.cohort_size},
                         {"cohorts", v.cohorts},
                         {"measured",
                          {{"source", v.measured.source},
                           {"reduction_mean", v.measured.reduction_mean},
                           {"reduction_sd", v.measured.reduction_sd},
                           {"reduction_min", v.measured.reduction_min},
                           {"reduction_max", v.measured.reduction_max},
                           {"not_sustaining", v.measured.not_sustaining}}}};
  }
  return out;
}

}  // namespace ergopop::reports
