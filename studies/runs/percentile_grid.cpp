#include "studies/runs/percentile_grid.hpp"

#include <cmath>
#include <stdexcept>

#include "models/ma_fatigue.hpp"
#include "studies/input/input_error.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"

namespace ergopop::studies {

namespace {

// Tolerance when deciding whether the last reporting step lands on T.

std::vector<double> resistances(const FatigueResistanceLaw& law, const std::vector<double>& sigmas,
                                const std::string& label) {
  std::vector<double> m;
  for (double j : sigmas) {
    const double value = law.mean_min + j * law.sd_min;
    if (!(value > 0.0))
      throw InputError("grid row m̄ " + std::to_string(j) + "σ of joint '" + label +
                       "' has fatigue resistance " + std::to_string(value) + " min; it must be > 0");
    m.push_back(value);
  }
  return m;
}

// The cells of one joint by its fatigue model under the task's load history (a schedule or a model other
// than the paper's): MET becomes the endurance under that history (∞ beyond its horizon), the reduction
// is 1 − capacity(T), the mean worker's HS(t)/HS_max its capacity at the reporting times.
void fill_by_model(JointGrid& g, const JointFatigueEvaluator& model, double duration_s, double mean_load,
                   double mean_resistance_min) {
  std::vector<models::LoadSegment> history(model.history_size());
  std::vector<double> capacity(model.time_count());
  for (double m : g.met_resistance_min) {
    auto& row = g.met_s.emplace_back();
    for (double f : g.relative_load) row.push_back(model.evaluate(f, m, history, capacity));
  }
  for (double m : g.reduction_resistance_min) {
    auto& held = g.reduction_if_held.emplace_back();
    auto& sustained = g.reduction_at_end.emplace_back();
    auto& met_row = g.reduction_met_s.emplace_back();
    for (double f : g.relative_load) {
      const double met = model.evaluate(f, m, history, capacity);
      const double r = 1.0 - capacity.back();
      held.push_back(r);
      met_row.push_back(met);
      sustained.push_back(met >= duration_s ? std::optional<double>(r) : std::nullopt);
    }
  }
  (void)model.evaluate(mean_load, mean_resistance_min, history, capacity);
  g.normalized_strength = capacity;
  g.depends_on_resistance = model.depends_on_resistance();
}

}  // namespace

PercentileGrid build_percentile_grid(const Study& study, const StaticTaskModel& model) {
  if (!needs_general_fatigue_path(study)) return build_percentile_grid(study, model, {});
  return build_percentile_grid(study, model, make_joint_fatigue_evaluators(study, model));
}

PercentileGrid build_percentile_grid(const Study& study, const StaticTaskModel& model,
                                     std::span<const JointFatigueEvaluator> evaluators) {
  PercentileGrid grid;
  grid.strength_sigmas = study.grid.strength_sigmas;
  grid.met_resistance_sigmas = study.grid.met_resistance_sigmas;
  grid.reduction_resistance_sigmas = study.grid.reduction_resistance_sigmas;
  grid.time_s = reporting_times(study.task);
  grid.duration_s = study.task.duration_s;
  const double duration_s = study.task.duration_s;
  const bool by_model = needs_general_fatigue_path(study);

  for (std::size_t index = 0; index < model.joints().size(); ++index) {
    const ReportedJoint& joint = model.joints()[index];
    const FatigueResistanceLaw& law = model.resistance_laws()[joint.group_slot];
    const models::StrengthEstimate& strength = joint.strength[models::sex_index(models::Sex::male)];
    JointGrid g;
    g.label = joint.label;
    for (double k : grid.strength_sigmas) {
      const double s = models::strength_at_percentile(strength, k);
      g.strength_nm.push_back(s);
      g.relative_load.push_back(std::abs(joint.reference_torque_nm) / s);
    }
    g.met_resistance_min = resistances(law, grid.met_resistance_sigmas, joint.label);
    g.reduction_resistance_min = resistances(law, grid.reduction_resistance_sigmas, joint.label);
    g.mean_strength_nm = strength.mean_nm;
    const double f_mean = std::abs(joint.reference_torque_nm) / strength.mean_nm;
    if (by_model) {
      fill_by_model(g, evaluators[index], duration_s, f_mean, law.mean_min);
      grid.joints.push_back(std::move(g));
      continue;
    }
    for (double m : g.met_resistance_min) {
      auto& row = g.met_s.emplace_back();
      for (double f : g.relative_load) row.push_back(models::ma::met_s(f, m));
    }
    for (double m : g.reduction_resistance_min) {
      auto& held = g.reduction_if_held.emplace_back();
      auto& sustained = g.reduction_at_end.emplace_back();
      auto& met_row = g.reduction_met_s.emplace_back();
      for (double f : g.relative_load) {
        const double r = models::ma::reduction_after(f, duration_s, m);
        const double met = models::ma::met_s(f, m);
        held.push_back(r);
        met_row.push_back(met);
        sustained.push_back(met >= duration_s ? std::optional<double>(r) : std::nullopt);
      }
    }
    for (double t : grid.time_s)
      g.normalized_strength.push_back(1.0 - models::ma::reduction_after(f_mean, t, law.mean_min));
    grid.joints.push_back(std::move(g));
  }
  return grid;
}

models::HumanStatusHistory mean_worker_status(const PercentileGrid& grid) {
  std::vector<std::string> labels;
  std::vector<double> mvc_nm;
  std::vector<double> capacities(grid.time_s.size() * grid.joints.size());
  for (std::size_t j = 0; j < grid.joints.size(); ++j) {
    labels.push_back(grid.joints[j].label);
    mvc_nm.push_back(grid.joints[j].mean_strength_nm);
    for (std::size_t t = 0; t < grid.time_s.size(); ++t)
      capacities[t * grid.joints.size() + j] = grid.joints[j].normalized_strength[t];
  }
  return models::HumanStatusHistory::from_capacities(std::move(labels), mvc_nm, grid.time_s, capacities);
}

}  // namespace ergopop::studies
