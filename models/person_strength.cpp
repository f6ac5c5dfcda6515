#include "models/person_strength.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "models/anderson_2007_strength.hpp"
#include "models/harbo_2012_strength.hpp"
#include "models/single_subject_torque_angle.hpp"
#include "models/strength_moments.hpp"

namespace ergopop::models {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// The right-side joint whose anatomical angle Anderson 2007's angle is (models/anderson_2007_strength.hpp).
std::string_view anderson_joint(JointAction action) {
  switch (action) {
    case JointAction::hip_flexion:
    case JointAction::hip_extension:
      return "right_hip_flexion";
    case JointAction::knee_flexion:
    case JointAction::knee_extension:
      return "right_knee_flexion";
    default:
      return "right_ankle_dorsiflexion";
  }
}

void fill_spread(PersonStrengthRow& row) {
  const StrengthEstimate law{row.active_mean_nm + row.passive_nm, row.active_sd_nm, row.cap_nm};
  const StrengthMoments moments = clamped_strength_moments(law);
  row.mean_nm = moments.mean_nm;
  row.sd_nm = moments.sd_nm;
  row.p5_nm = strength_at_percentile(law, z_from_percentile(5.0));
  row.p50_nm = strength_at_percentile(law, 0.0);
  row.p95_nm = strength_at_percentile(law, z_from_percentile(95.0));
}

}  // namespace

std::vector<PersonStrengthRow> person_strengths(const Person& person, const JointVector& angle_rad,
                                                const JointVector& rate_rad_s) {
  if (!std::isfinite(person.stature_m) || person.stature_m <= 0.0 || !std::isfinite(person.mass_kg) ||
      person.mass_kg <= 0.0)
    throw std::invalid_argument("strength of a person needs a positive stature and mass");
  std::vector<PersonStrengthRow> rows;
  for (JointAction action : kAnderson2007Actions) {
    PersonStrengthRow row;
    row.action = action;
    row.source = PublishedStrengthSource::anderson_2007;
    row.joint = std::string(anderson_joint(action));
    const int j = joint_index(row.joint);
    const double angle = angle_rad(j);
    const double rate = rate_rad_s(j);
    row.angle_deg = angle * kDegPerRad;
    row.rate_deg_s = rate * kDegPerRad;
    row.condition =
        "angle and rate of the posture; 18-25/55-65/>65 groups mixed linearly in age; one-sided passive; "
        "bounded by Harbo 2012 + 3 RSD";
    const PublishedStrengthParts parts = anderson_2007_law(action, person.sex, angle, rate)
                                             .parts(person.age_years, person.stature_m, person.mass_kg);
    row.active_mean_nm = parts.active_mean_nm;
    row.active_sd_nm = parts.active_sd_nm;
    row.passive_nm = parts.passive_nm;
    row.cap_nm = parts.cap_nm;
    fill_spread(row);
    rows.push_back(std::move(row));
  }
  for (const HarboEquation& e : harbo_2012_equations()) {
    PersonStrengthRow row;
    row.action = e.action;
    row.source = PublishedStrengthSource::harbo_2012;
    row.angle_deg = e.test_angle_deg;
    row.rate_deg_s = e.speed_deg_s;
    row.condition = std::string(e.condition);
    const HarboPrediction p =
        harbo_2012_predict(e, person.sex, person.age_years, person.stature_m, person.mass_kg);
    row.active_mean_nm = p.mean_nm;
    row.active_sd_nm = p.sd_nm;
    row.inside_sample =
        harbo_2012_inside_sample(person.sex, person.age_years, person.stature_m, person.mass_kg);
    fill_spread(row);
    rows.push_back(std::move(row));
  }
  // The composite, for the actions it covers, at the angle of the posture's right-side joint.
  for (const HarboEquation& e : harbo_2012_equations()) {
    const std::string_view joint = harbo_2012_angle_joint(e.action);
    if (e.mode != HarboTestMode::isometric || joint.empty()) continue;
    PersonStrengthRow row;
    row.action = e.action;
    row.source = PublishedStrengthSource::harbo_2012_angle;
    row.joint = std::string(joint);
    const double angle = angle_rad(joint_index(row.joint));
    row.angle_deg = angle * kDegPerRad;
    row.condition = "Harbo " + std::string(e.condition) + " x " + std::string(kSingleSubjectShapeLabel) +
                    " at the posture's angle";
    const PublishedStrengthParts parts = harbo_2012_angle_law(e.action, person.sex, angle)
                                             .parts(person.age_years, person.stature_m, person.mass_kg);
    row.active_mean_nm = parts.active_mean_nm;
    row.active_sd_nm = parts.active_sd_nm;
    row.inside_sample =
        harbo_2012_inside_sample(person.sex, person.age_years, person.stature_m, person.mass_kg);
    fill_spread(row);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace ergopop::models
