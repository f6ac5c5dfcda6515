#include "models/published_strength_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "models/anderson_2007_domain.hpp"
#include "models/harbo_2012_domain.hpp"
#include "models/harbo_2012_strength.hpp"
#include "models/single_subject_torque_angle.hpp"

namespace ergopop::models {

std::string_view to_string(PublishedStrengthSource source) {
  switch (source) {
    case PublishedStrengthSource::anderson_2007:
      return "anderson_2007";
    case PublishedStrengthSource::harbo_2012:
      return "harbo_2012";
    case PublishedStrengthSource::harbo_2012_angle:
      return "harbo_2012_angle";
  }
  return "harbo_2012";
}

PublishedStrengthSource parse_published_strength_source(std::string_view name) {
  if (name == "anderson_2007") return PublishedStrengthSource::anderson_2007;
  if (name == "harbo_2012") return PublishedStrengthSource::harbo_2012;
  if (name == "harbo_2012_angle") return PublishedStrengthSource::harbo_2012_angle;
  throw std::invalid_argument("unknown published strength model '" + std::string(name) +
                              "': expected anderson_2007, harbo_2012 or harbo_2012_angle");
}

double action_direction(JointAction action) {
  switch (action) {
    case JointAction::shoulder_extension:
    case JointAction::shoulder_adduction:
    case JointAction::elbow_extension:
    case JointAction::torso_extension:
    case JointAction::hip_extension:
    case JointAction::knee_extension:
    case JointAction::ankle_plantarflexion:
    case JointAction::wrist_extension:
      return -1.0;
    default:
      return 1.0;
  }
}

namespace {

// Harbo 2012's age terms are evaluated inside its subjects' ages (models/harbo_2012_domain.hpp).
double harbo_age(double age_years) {
  return std::clamp(age_years, kHarbo2012YoungestAgeYears, kHarbo2012OldestAgeYears);
}

}  // namespace

double PublishedStrengthLaw::cap_at(double age_years, double stature_m, double mass_kg) const noexcept {
  if (!has_cap) return std::numeric_limits<double>::infinity();
  const double cap_nm = cap_constant_nm + cap_per_year_nm * harbo_age(age_years) + cap_per_m_nm * stature_m +
                        cap_per_kg_nm * mass_kg;
  return cap_nm > 0.0 ? cap_nm : 0.0;
}

PublishedStrengthParts PublishedStrengthLaw::parts(double age_years, double stature_m,
                                                   double mass_kg) const noexcept {
  PublishedStrengthParts out;
  out.active_mean_nm =
      constant_nm + per_year_nm * harbo_age(age_years) + per_m_nm * stature_m + per_kg_nm * mass_kg;
  out.active_sd_nm = sd_constant_nm;
  out.cap_nm = cap_at(age_years, stature_m, mass_kg);
  if (!has_level) return out;
  const Anderson2007AgeBlend blend = anderson_2007_age_blend(age_years);
  const double body_kg_m = stature_m * mass_kg;
  for (const auto& [g, w] :
       {std::pair{blend.lower, 1.0 - blend.upper_weight}, std::pair{blend.upper, blend.upper_weight}}) {
    out.active_mean_nm += w * level_mean[g] * factor_m_s2[g] * body_kg_m;
    out.active_sd_nm += w * level_sd[g] * factor_m_s2[g] * body_kg_m;
    out.passive_nm += w * passive_nm[g];
  }
  return out;
}

PublishedStrengthLaw anderson_2007_law(JointAction action, Sex sex, double angle_rad, double rate_rad_s) {
  if (!anderson_2007_has(action))
    throw std::invalid_argument(
        "strength model anderson_2007 has no data for '" + std::string(to_string(action)) +
        "': it covers hip, knee and ankle flexion and extension (and plantar/dorsiflexion)");
  PublishedStrengthLaw law;
  law.source = PublishedStrengthSource::anderson_2007;
  law.has_level = true;
  const double shortening_rad_s = action_direction(action) * rate_rad_s;
  // Outside the angles Anderson's curves are given over, the range's edge (models/anderson_2007_domain.hpp).
  const double angle_in_range_rad = anderson_2007_angle_in_range(action, angle_rad);
  for (std::size_t g = 0; g < kAnderson2007AgeGroups; ++g) {
    const auto group = static_cast<Anderson2007AgeGroup>(g);
    const Anderson2007Parameters mean = *anderson_2007_mean(action, sex, group);
    law.factor_m_s2[g] = kAnderson2007GravityM_S2 * anderson_2007_angle_factor(mean, angle_in_range_rad) *
                         anderson_2007_velocity_factor(mean, shortening_rad_s);
    law.passive_nm[g] = anderson_2007_passive_nm(mean, angle_in_range_rad);
    law.level_mean[g] = mean.c1;
    law.level_sd[g] = anderson_2007_sd(action, sex, group)->c1;
  }
  // The bound: Harbo 2012's equation for the action (isometric where the article has one) + 3 residual SDs.
  const HarboEquation bound = *harbo_2012_equation_for(action);
  const HarboCoefficients& c = bound.by_sex[static_cast<std::size_t>(sex_index(sex))];
  law.has_cap = true;
  law.cap_constant_nm = c.intercept_nm + kAnderson2007CapResidualSds * c.residual_sd_nm;
  law.cap_per_year_nm = c.per_year_nm;
  law.cap_per_m_nm = c.per_m_nm;
  law.cap_per_kg_nm = c.per_kg_nm;
  return law;
}

PublishedStrengthLaw harbo_2012_law(JointAction action, Sex sex) {
  const std::optional<HarboEquation> equation = harbo_2012_equation_for(action);
  if (!equation)
    throw std::invalid_argument(
        "strength model harbo_2012 has no data for '" + std::string(to_string(action)) +
        "': Harbo, Brincks & Andersen 2012 tested shoulder abduction and adduction, elbow, "
        "wrist, hip and knee flexion and extension, ankle dorsi- and plantarflexion");
  const HarboCoefficients& c = equation->by_sex[static_cast<std::size_t>(sex_index(sex))];
  PublishedStrengthLaw law;
  law.source = PublishedStrengthSource::harbo_2012;
  law.constant_nm = c.intercept_nm;
  law.per_year_nm = c.per_year_nm;
  law.per_m_nm = c.per_m_nm;
  law.per_kg_nm = c.per_kg_nm;
  law.sd_constant_nm = c.residual_sd_nm;
  return law;
}

PublishedStrengthLaw harbo_2012_angle_law(JointAction action, Sex sex, double angle_rad) {
  const std::optional<HarboEquation> equation = harbo_2012_equation_for(action);
  const std::optional<TorqueAngleShape> shape = single_subject_shape_for(action);
  // The shape is normalised at Harbo's test angle, so the equation must be an isometric one at a stated
  // angle: an isokinetic peak over a range of motion has no single angle to normalise at.
  if (!equation || equation->mode != HarboTestMode::isometric || !shape)
    throw std::invalid_argument(
        "strength model harbo_2012_angle has no data for '" + std::string(to_string(action)) +
        "': it needs an isometric Harbo 2012 equation at a stated angle and a single-subject torque-angle "
        "shape, which only elbow_flexion has (shoulder abduction/adduction: no shape in the source; elbow "
        "and wrist extension: isokinetic only; wrist: the body model has no wrist joint)");
  PublishedStrengthLaw law = harbo_2012_law(action, sex);
  law.source = PublishedStrengthSource::harbo_2012_angle;
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  law.shape_factor = normalised_torque_angle_factor(*shape, angle_rad, equation->test_angle_deg * kRadPerDeg);
  law.constant_nm *= law.shape_factor;
  law.per_year_nm *= law.shape_factor;
  law.per_m_nm *= law.shape_factor;
  law.per_kg_nm *= law.shape_factor;
  law.sd_constant_nm *= law.shape_factor;
  return law;
}

std::string_view harbo_2012_angle_joint(JointAction action) {
  const std::optional<TorqueAngleShape> shape = single_subject_shape_for(action);
  return shape ? shape->body_joint : std::string_view{};
}

PublishedStrengthLaw published_strength_law(PublishedStrengthSource source, JointAction action, Sex sex,
                                            double angle_rad, double rate_rad_s) {
  switch (source) {
    case PublishedStrengthSource::anderson_2007:
      return anderson_2007_law(action, sex, angle_rad, rate_rad_s);
    case PublishedStrengthSource::harbo_2012_angle:
      return harbo_2012_angle_law(action, sex, angle_rad);
    case PublishedStrengthSource::harbo_2012:
      break;
  }
  return harbo_2012_law(action, sex);
}

std::string_view published_strength_provenance(PublishedStrengthSource source) {
  switch (source) {
    case PublishedStrengthSource::anderson_2007:
      return kAnderson2007Citation;
    case PublishedStrengthSource::harbo_2012_angle:
      return kHarbo2012AngleCitation;
    case PublishedStrengthSource::harbo_2012:
      break;
  }
  return kHarbo2012Citation;
}

}  // namespace ergopop::models
