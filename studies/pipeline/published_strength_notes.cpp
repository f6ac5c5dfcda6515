#include "studies/pipeline/published_strength_notes.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <vector>

#include "models/anderson_2007_domain.hpp"
#include "models/harbo_2012_domain.hpp"
#include "models/published_strength_law.hpp"

namespace ergopop::studies {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// One loaded state of the joint: its anatomical angle and rate, and how long it lasts.
struct JointState {
  double angle_rad = 0.0;
  double rate_rad_s = 0.0;
  double duration_s = 0.0;
};

std::vector<JointState> loaded_states(const Study& study, int joint) {
  if (!study.task.has_phases())
    return {{study.task.state.angle_rad(joint), study.task.state.velocity_rad_s(joint), 1.0}};
  std::vector<JointState> states;
  for (const TaskPhase& phase : study.task.phases) {
    if (phase.kind == TaskPhase::Kind::rest) continue;
    if (phase.kind == TaskPhase::Kind::hold) {
      states.push_back({phase.state.angle_rad(joint), 0.0, phase.duration_s});
      continue;
    }
    // A motion: frame i's angle and rate over [tᵢ, tᵢ₊₁), as the task model's steps.
    const MotionPhase& motion = *phase.motion;
    for (std::size_t i = 0; i + 1 < motion.clip.frame_count(); ++i)
      states.push_back({motion.clip.angle_rad[i](joint), motion.rates.rate_rad_s[i](joint),
                        motion.clip.time_s[i + 1] - motion.clip.time_s[i]});
  }
  return states;
}

// The reference worker's percentile above which the bound replaces the strength at one state; > 100 when
// it does not (the bound above the mean + 3 SD).
double bound_percentile(const models::PublishedStrengthLaw& law, double age,
                        const PopulationSpec& population) {
  const models::PublishedStrengthParts parts =
      law.parts(age, population.reference_stature_m, population.reference_mass_kg);
  const double unbounded_nm = parts.active_mean_nm + parts.passive_nm;
  if (!(unbounded_nm + 3.0 * parts.active_sd_nm > parts.cap_nm)) return 101.0;
  const double z = parts.active_sd_nm > 0.0 ? (parts.cap_nm - unbounded_nm) / parts.active_sd_nm : 0.0;
  return 50.0 * std::erfc(-z / std::numbers::sqrt2);
}

// Whether the study draws workers of this sex at all.
bool has_workers(const PopulationSpec& population, models::Sex sex) {
  return sex == models::Sex::female ? population.female_fraction > 0.0 : population.female_fraction < 1.0;
}

void join(std::string& notes, const std::string& note) {
  if (note.empty()) return;
  if (!notes.empty()) notes += "; ";
  notes += note;
}

}  // namespace

std::string published_strength_notes(const Study& study, const OutcomeJointSpec& spec,
                                     const ReportedJoint& joint) {
  const models::PublishedStrengthSource source = models::parse_published_strength_source(spec.strength.model);
  const models::JointAction action = models::parse_joint_action(spec.strength.action);
  const std::vector<JointState> states = loaded_states(study, joint.joint);
  const bool phases = study.task.has_phases();
  double loaded_s = 0.0;
  for (const JointState& state : states) loaded_s += state.duration_s;
  std::string notes;
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  // The bound, per sex.
  for (models::Sex sex : {models::Sex::male, models::Sex::female}) {
    const std::size_t s = static_cast<std::size_t>(models::sex_index(sex));
    if (!joint.published_law[s].has_cap) continue;
    const double age = study.population.age_years ? (*study.population.age_years)[s].middle_years() : 0.0;
    double lowest = 101.0;
    double bounded_s = 0.0;
    for (const JointState& state : states) {
      const double p = bound_percentile(
          models::published_strength_law(source, action, sex, state.angle_rad, state.rate_rad_s), age,
          study.population);
      lowest = std::min(lowest, p);
      if (p <= 100.0) bounded_s += state.duration_s;
    }
    if (lowest > 100.0) continue;
    out.str("");
    const models::PublishedStrengthLaw& held = joint.published_law[s];
    if (!phases) {
      out << "joint '" << joint.label << "': the bound "
          << held.parts(age, study.population.reference_stature_m, study.population.reference_mass_kg).cap_nm
          << " N·m replaces the strength of the reference " << models::to_string(sex) << " worker above the "
          << lowest << "th percentile";
    } else {
      out << "joint '" << joint.label << "': the bound (Harbo 2012 + 3 SD) replaces the strength of the "
          << "reference " << models::to_string(sex) << " worker in " << 100.0 * bounded_s / loaded_s
          << " % of the cycle's loaded time, above the " << lowest << "th percentile at the lowest";
    }
    join(notes, out.str());
  }
  // Workers outside Harbo 2012's ages (its equations, and the bound on Anderson's strength).
  if (study.population.age_years) {
    for (models::Sex sex : {models::Sex::male, models::Sex::female}) {
      if (!has_workers(study.population, sex)) continue;
      const AgeRange& ages = (*study.population.age_years)[static_cast<std::size_t>(models::sex_index(sex))];
      const double span = ages.max_years - ages.min_years;
      const double below = std::clamp(models::kHarbo2012YoungestAgeYears - ages.min_years, 0.0, span);
      const double above = std::clamp(ages.max_years - models::kHarbo2012OldestAgeYears, 0.0, span);
      const double share = span > 0.0 ? (below + above) / span
                                      : (ages.min_years < models::kHarbo2012YoungestAgeYears ||
                                         ages.min_years > models::kHarbo2012OldestAgeYears);
      if (!(share > 0.0)) continue;
      out.str("");
      out << "joint '" << joint.label << "': " << 100.0 * share << " % of the " << models::to_string(sex)
          << " workers are outside Harbo 2012's ages (15–83 years), whose age term is taken at the edge";
      join(notes, out.str());
    }
  }
  if (source != models::PublishedStrengthSource::anderson_2007) return notes;
  // The angle domain.
  const models::AngleRange range = models::anderson_2007_angle_range(action);
  double outside_s = 0.0;
  double least = INFINITY;
  double most = -INFINITY;
  for (const JointState& state : states) {
    least = std::min(least, state.angle_rad);
    most = std::max(most, state.angle_rad);
    if (state.angle_rad < range.lower_rad || state.angle_rad > range.upper_rad) outside_s += state.duration_s;
  }
  if (outside_s > 0.0) {
    out.str("");
    out << "joint '" << joint.label << "': the angle (" << least * kDegPerRad << "° to " << most * kDegPerRad
        << "°) leaves Anderson 2007's measured range " << range.lower_rad * kDegPerRad << "° to "
        << range.upper_rad * kDegPerRad << "° in " << 100.0 * outside_s / loaded_s << " % of the "
        << (phases ? "cycle's loaded time" : "task") << ", where the law is evaluated at the range's edge";
    join(notes, out.str());
  }
  // Workers younger than Anderson's subjects.
  if (study.population.age_years) {
    for (models::Sex sex : {models::Sex::male, models::Sex::female}) {
      const AgeRange& ages = (*study.population.age_years)[static_cast<std::size_t>(models::sex_index(sex))];
      if (!has_workers(study.population, sex) || !(ages.min_years < models::kAnderson2007YoungestAgeYears))
        continue;
      const double span = ages.max_years - ages.min_years;
      const double share =
          span > 0.0 ? std::min(1.0, (models::kAnderson2007YoungestAgeYears - ages.min_years) / span) : 1.0;
      out.str("");
      out << "joint '" << joint.label << "': " << 100.0 * share << " % of the " << models::to_string(sex)
          << " workers are younger than Anderson 2007's subjects (18 years) and take its 18–25 group";
      join(notes, out.str());
    }
  }
  return notes;
}

}  // namespace ergopop::studies
