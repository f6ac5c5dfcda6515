#include "reports/study_provenance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include <ergopop/version.hpp>

#include "models/anthropometric_population.hpp"
#include "models/joint_table.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/pipeline/task_load_history.hpp"

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

std::string anthropometry(const AnthropometryLaw& law) {
  if (law.fixed())
    return fmt::format("fixed: {:.3f} m, {:.1f} kg", law.stature_mean_m, std::exp(law.mass_log_mean));
  return fmt::format(
      "stature N({:.3f}, {:.3f}) m, mass lognormal (median {:.1f} kg, log SD {:.3f}), correlation of stature "
      "and "
      "log mass {:g}{}{}",
      law.stature_mean_m, law.stature_sd_m, std::exp(law.mass_log_mean), law.mass_log_sd, law.correlation,
      law.correlation == models::kAssumedStatureMassCorrelation
          ? " (an assumption: no published coefficient confirmed, docs/sources.md)"
          : " (set by the study)",
      law.set.empty() ? "" : fmt::format(" (fitted to the set `{}`)", law.set));
}

void add(Table& t, const std::string& what, const std::string& value) {
  t.add_row({Cell::text(what), Cell::text(value)});
}

}  // namespace

Table study_table(const Study& s, const std::string& strength_provenance, const std::string& population) {
  Table t{"study", "The study", {}, {{"", "item"}, {"value", "value"}}, {}, {}};
  add(t, "ergopop version", kVersion);
  add(t, "source commit", kSourceCommit);
  add(t, "study", s.name);
  add(t, "read from", s.source);
  add(t, "seed", fmt::format("{}", s.seed));
  add(t, "simulated", population);
  add(t, "task duration",
      fmt::format("{:g} s, reported every {:g} s", s.task.duration_s, s.task.reporting_interval_s));
  add(t, "load history",
      s.task.schedule
          ? fmt::format("work {:g} s, rest {:g} s, repeated; endurance evaluated up to {:g} s",
                        s.task.schedule->work_s, s.task.schedule->rest_s, endurance_horizon_s(s.task))
          : std::string("the posture held without pause"));
  std::string posture;
  for (int j = 0; j < models::kJointCount; ++j)
    if (s.task.state.angle_rad(j) != 0.0)
      posture += fmt::format("{}{} {:g}°", posture.empty() ? "" : ", ", models::joint_name(j),
                             s.task.state.angle_rad(j) * kDegreesPerRadian);
  add(t, "posture (anatomical angles)", posture.empty() ? "standing, arms hanging" : posture);
  std::string loads;
  for (const LoadSpec& l : s.task.state.loads)
    loads +=
        fmt::format("{}{}: force ({:g}, {:g}, {:g}) N, moment ({:g}, {:g}, {:g}) N·m",
                    loads.empty() ? "" : "; ", l.point, l.force_world_n.x(), l.force_world_n.y(),
                    l.force_world_n.z(), l.moment_world_nm.x(), l.moment_world_nm.y(), l.moment_world_nm.z());
  add(t, "loads (world axes: X forward, Y left, Z up)", loads.empty() ? "none" : loads);
  if (s.task.support == models::BodySupport::standing)
    add(t, "support", "standing: the feet carry the body and the loads (ground reactions)");
  add(t, "women in the population", fmt::format("{:g} %", 100.0 * s.population.female_fraction));
  add(t, "men's stature and mass", anthropometry(s.population.male));
  if (s.population.female_fraction > 0.0)
    add(t, "women's stature and mass", anthropometry(s.population.female));
  add(t, "reference worker (calibration, posture figure, grids)",
      fmt::format("{:.3f} m, {:.1f} kg, male", s.population.reference_stature_m,
                  s.population.reference_mass_kg));
  const StrengthCorrelation& c = s.population.strength_correlation;
  std::string correlation = "none: every joint action's strength independent (as the paper's tables)";
  if (!c.empty()) {
    correlation.clear();
    for (std::size_t i = 0; i < c.actions.size(); ++i)
      for (std::size_t k = i + 1; k < c.actions.size(); ++k)
        correlation += fmt::format("{}{} – {}: {:g}", correlation.empty() ? "" : "; ", c.actions[i],
                                   c.actions[k], c.matrix[i][k]);
  }
  add(t, "strength correlation between joint actions", correlation);
  if (!strength_provenance.empty()) add(t, "strength", strength_provenance);
  return t;
}

Table joint_models_table(const Study& s) {
  Table t{"joint_models",
          "Models per reported joint",
          {},
          {{"joint", "label"},
           {"body joint", "joint"},
           {"muscle group", "muscle_group"},
           {"strength", "strength"},
           {"fatigue resistance m [min]", "fatigue_resistance_min"},
           {"fatigue model", "fatigue_model"}},
          {},
          {}};
  for (const OutcomeJointSpec& j : s.joints) {
    const StrengthSpec& st = j.strength;
    std::string strength = fmt::format("{} {}", st.model, st.action);
    if (st.model == "calibrated")
      strength +=
          fmt::format(": relative load {:g} at the mean strength, CV {:g}", st.relative_load_at_mean, st.cv);
    if (s.population.female_fraction > 0.0) strength += fmt::format("; women {:g} × men", st.female_ratio);
    const FatigueResistanceLaw& m = j.resistance;
    std::string law = fmt::format("N({:g}, {:g})", m.mean_min, m.sd_min);
    if (m.sd_min > 0.0)
      law += std::isfinite(m.upper_min) ? fmt::format(" truncated to [{:g}, {:g}]", m.lower_min, m.upper_min)
                                        : fmt::format(" truncated to m > {:g}", m.lower_min);
    t.add_row({Cell::text(j.label), Cell::text(j.joint_name), Cell::text(j.muscle_group),
               Cell::text(strength), Cell::text(law),
               Cell::text(j.recovery_rate_per_min
                              ? fmt::format("{} (R = {:g} min⁻¹)", j.fatigue_model, *j.recovery_rate_per_min)
                              : j.fatigue_model)});
  }
  return t;
}

std::vector<std::string> run_assumptions(const Study& s) {
  std::vector<std::string> out;
  bool calibrated = false;
  for (const OutcomeJointSpec& j : s.joints) calibrated = calibrated || j.strength.model == "calibrated";
  if (calibrated)
    out.emplace_back(
        "Strength is calibrated, not computed from Chaffin, Andersson & Martin's posture equations (their "
        "coefficients could not be confirmed): each joint's mean strength is set so that the reference "
        "worker "
        "carries the study's relative load (`models/drilling_calibration.hpp`, docs/sources.md).");
  out.emplace_back(
      "Fatigue resistance m is a normal law truncated to m > 0 per muscle group, each group drawn "
      "independently "
      "(`models/fatigue_resistance.hpp`).");
  out.emplace_back(
      std::string("Table 1 of the paper is incomplete; how its gaps were completed is stated in "
                  "`models/joint_table.cpp`. ") +
      (s.task.support == models::BodySupport::standing
           ? "Gravity 9.81 m/s² along −Z; the body stands: the feet carry its weight and the loads, split "
             "between the feet by the lever rule sideways, the remaining couples as the body's weight is "
             "shared "
             "(`models/ground_reaction.hpp`); with external loads, whether each centre of pressure stays "
             "under its foot is not checked."
           : "Gravity 9.81 m/s² along −Z; the pelvis is fixed."));
  if (!s.population.male.fixed() || (s.population.female_fraction > 0.0 && !s.population.female.fixed()))
    out.emplace_back(fmt::format(
        "Stature and log mass are correlated at {:g} (men): an assumption, no printed coefficient could be "
        "confirmed (docs/sources.md).",
        s.population.male.correlation));
  if (s.population.female_fraction > 0.0)
    out.emplace_back(
        "Women's strength is a per-action fraction of men's (`female_ratio`, from the study file).");
  if (std::any_of(s.joints.begin(), s.joints.end(),
                  [](const OutcomeJointSpec& j) { return j.strength.model == "harbo_2012_angle"; }))
    out.emplace_back(
        "harbo_2012_angle strengths are Harbo 2012's population level and residual SD times a single-subject "
        "shape (Jackson 2010 / Kentel 2011): one person's torque-angle curve, normalised to 1 at Harbo's "
        "test "
        "angle (`models/single_subject_torque_angle.hpp`); how strength varies with angle across the "
        "population is not known.");
  if (s.population.strength_correlation.empty())
    out.emplace_back("The strengths of different joint actions of one worker are independent.");
  if (needs_general_fatigue_path(s))
    out.emplace_back(
        fmt::format("Off the paper's closed forms (a schedule or another fatigue model): endurance is "
                    "evaluated up to {:g} s "
                    "(∞ beyond); the MET moments cover the workers exhausted within that horizon.",
                    endurance_horizon_s(s.task)));
  bool recovery_default = false;
  std::string recovery_set;
  for (const OutcomeJointSpec& j : s.joints) {
    if (j.fatigue_model != "ma_recovery") continue;
    if (!j.recovery_rate_per_min)
      recovery_default = true;
    else
      recovery_set +=
          fmt::format("{}{} {:g} min⁻¹", recovery_set.empty() ? "" : ", ", j.label, *j.recovery_rate_per_min);
  }
  if (recovery_default)
    out.emplace_back(
        "Ma et al.'s recovery rate R = 2.4 min⁻¹ is read in a quotation of Ma et al. 2010, not in the paper "
        "(`models/ma_recovery_model.hpp`).");
  if (!recovery_set.empty())
    out.emplace_back(
        fmt::format("The Ma recovery rate R is set by the study ({}) instead of the default "
                    "2.4 min⁻¹ (read in a quotation of Ma et al. 2010).",
                    recovery_set));
  return out;
}

}  // namespace ergopop::reports
