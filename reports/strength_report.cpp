#include "reports/strength_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "models/anderson_2007_strength.hpp"
#include "models/harbo_2012_strength.hpp"
#include "models/single_subject_torque_angle.hpp"

namespace ergopop::reports {

namespace {

constexpr std::string_view kNotes =
    "harbo_2012 strengths hold at the source's test condition whatever the posture (no angle dependence); "
    "harbo_2012_angle = harbo_2012 x a single-subject shape (Jackson 2010 / Kentel 2011), one person's "
    "torque-angle curve normalised to 1 at Harbo's test angle: the level and spread are Harbo's, the angle "
    "dependence one subject's; "
    "anderson_2007 eccentric contractions are given the isometric strength, only the passive term that "
    "assists the action is added, and the total is bounded by cap_nm (Harbo 2012's prediction for the "
    "person + 3 residual SDs); mean_nm, sd_nm and p5/p50/p95 are of one quantity: the person's group's "
    "normal law N(active + passive, active SD) floored at 0 and bounded by cap_nm, as runs use it; "
    "active_nm and passive_nm are the unbounded parts.";

bool is_composite(const studies::CapableJoint& c) { return c.model == "harbo_2012_angle"; }

}  // namespace

std::string render_strength_table(const models::Person& person,
                                  const std::vector<models::PersonStrengthRow>& rows) {
  std::string out =
      fmt::format("# Published joint strength: {}, {:.0f} years, {:.3f} m, {:.1f} kg\n\n",
                  models::to_string(person.sex), person.age_years, person.stature_m, person.mass_kg);
  out += fmt::format("{:<21} {:<16} {:>9} {:>8} {:>8} {:>8} {:>8} {:>9} {:>9} {:>10} {:>9} {:>9}  {}\n",
                     "action", "model", "mean_nm", "sd_nm", "p5_nm", "p50_nm", "p95_nm", "cap_nm",
                     "active_nm", "passive_nm", "angle_deg", "rate_deg_s", "condition");
  for (const models::PersonStrengthRow& r : rows) {
    const std::string cap = std::isfinite(r.cap_nm) ? fmt::format("{:.1f}", r.cap_nm) : std::string("-");
    out += fmt::format(
        "{:<21} {:<16} {:>9.1f} {:>8.1f} {:>8.1f} {:>8.1f} {:>8.1f} {:>9} {:>9.1f} {:>10.2f} {:>9.1f} "
        "{:>10.1f}  {}{}\n",
        models::to_string(r.action), models::to_string(r.source), r.mean_nm, r.sd_nm, r.p5_nm, r.p50_nm,
        r.p95_nm, cap, r.active_mean_nm, r.passive_nm, r.angle_deg, r.rate_deg_s, r.condition,
        r.inside_sample ? "" : " [outside the article's sample ranges]");
  }
  out += fmt::format("\nSources: {}.\n{}.\n{}.\nNotes: {}\n", models::kAnderson2007Citation,
                     models::kHarbo2012Citation, models::kHarbo2012AngleCitation, kNotes);
  return out;
}

std::string render_strength_json(const models::Person& person,
                                 const std::vector<models::PersonStrengthRow>& rows) {
  nlohmann::ordered_json root;
  root["person"] = {{"sex", models::to_string(person.sex)},
                    {"age_years", person.age_years},
                    {"stature_m", person.stature_m},
                    {"mass_kg", person.mass_kg}};
  nlohmann::ordered_json actions = nlohmann::ordered_json::object();
  for (const models::PersonStrengthRow& r : rows) {
    nlohmann::ordered_json entry = {
        {"model", models::to_string(r.source)},
        {"mean_nm", r.mean_nm},
        {"sd_nm", r.sd_nm},
        {"p5_nm", r.p5_nm},
        {"p50_nm", r.p50_nm},
        {"p95_nm", r.p95_nm},
        {"strength_bounds", std::isfinite(r.cap_nm) ? "floored at 0, capped at cap_nm" : "floored at 0"},
        {"active_mean_nm", r.active_mean_nm},
        {"active_sd_nm", r.active_sd_nm},
        {"passive_nm", r.passive_nm},
        {"joint", r.joint},
        {"angle_deg", r.angle_deg},
        {"rate_deg_s", r.rate_deg_s},
        {"condition", r.condition},
        {"inside_sample", r.inside_sample}};
    if (std::isfinite(r.cap_nm)) entry["cap_nm"] = r.cap_nm;
    if (r.source == models::PublishedStrengthSource::harbo_2012_angle)
      entry["shape"] = std::string(models::kSingleSubjectShapeLabel);
    actions[std::string(models::to_string(r.action))].push_back(std::move(entry));
  }
  root["actions"] = std::move(actions);
  root["sources"] = {std::string(models::kAnderson2007Citation), std::string(models::kHarbo2012Citation),
                     std::string(models::kHarbo2012AngleCitation)};
  root["notes"] = std::string(kNotes);
  return root.dump(2) + "\n";
}

std::string render_study_strength_table(const studies::Study& study,
                                        const std::vector<studies::CapableJoint>& joints) {
  std::string out =
      fmt::format("# Published joint strength of the population of study `{}` ({} workers, seed {})\n\n",
                  study.name, study.workers, study.seed);
  if (joints.empty())
    return out + "No joint of this study has a published strength (calibrated strengths only).\n";
  out += fmt::format("{:<10} {:<21} {:<16} {:>9} {:>8} {:>8} {:>8} {:>8} {:>12} {:>9}\n", "joint", "action",
                     "model", "mean_nm", "sd_nm", "p5_nm", "p50_nm", "p95_nm", "required_p50", "capable");
  for (const studies::CapableJoint& c : joints)
    out +=
        fmt::format("{:<10} {:<21} {:<16} {:>9.1f} {:>8.1f} {:>8.1f} {:>8.1f} {:>8.1f} {:>12.2f} {:>8.2f}%\n",
                    c.label, c.action, c.model, c.strength_mean_nm, c.strength_sd_nm, c.strength_p5_nm,
                    c.strength_p50_nm, c.strength_p95_nm, c.torque_p50_nm, 100.0 * c.fraction_capable);
  out += study.task.phases.empty()
             ? "\nEach worker's strength at the task posture for their sex, age, stature and mass (type-7 "
               "percentiles over the workers); capable = share with strength > the torque the task requires "
               "of them.\n"
             : "\nEach worker's strength and required torque at their worst step of the cycle (the largest "
               "torque/strength) for their sex, age, stature and mass (type-7 percentiles over the workers); "
               "capable = share with strength > torque at every step.\n";
  if (std::any_of(joints.begin(), joints.end(), is_composite))
    out += fmt::format(
        "harbo_2012_angle: Harbo 2012's level and spread x {}, normalised to 1 at Harbo's test "
        "angle.\n",
        models::kSingleSubjectShapeLabel);
  return out;
}

std::string render_study_strength_json(const studies::Study& study,
                                       const std::vector<studies::CapableJoint>& joints) {
  nlohmann::ordered_json root = {{"study", study.name}, {"workers", study.workers}, {"seed", study.seed}};
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const studies::CapableJoint& c : joints)
    out[c.label] = {{"action", c.action},
                    {"model", c.model},
                    {"strength_mean_nm", c.strength_mean_nm},
                    {"strength_sd_nm", c.strength_sd_nm},
                    {"strength_p5_nm", c.strength_p5_nm},
                    {"strength_p50_nm", c.strength_p50_nm},
                    {"strength_p95_nm", c.strength_p95_nm},
                    {"required_torque_p50_nm", c.torque_p50_nm},
                    {"fraction_capable", c.fraction_capable}};
  for (const studies::CapableJoint& c : joints)
    if (is_composite(c)) out[c.label]["shape"] = std::string(models::kSingleSubjectShapeLabel);
  root["joints"] = std::move(out);
  return root.dump(2) + "\n";
}

}  // namespace ergopop::reports
