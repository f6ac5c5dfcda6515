#pragma once
// A published strength model reduced, once per study, to what the per-worker loop needs: for one joint
// action, sex and posture (angle, speed), the person's mean strength and its between-person SD as a function
// of age, stature and mass only, evaluated without allocation or exceptions.
//
//   mean = constant + per_year·age + per_m·H + per_kg·M + level(age)·factor(age)·H·M + passive(age)
//   sd   = sd_constant + level_sd(age)·factor(age)·H·M
//
// Harbo 2012 (models/harbo_2012_strength.hpp) fills the linear terms and sd_constant (its residual SD).
// Anderson 2007 (models/anderson_2007_strength.hpp) fills the product term, per age group: the level c1
// (mean and SD) times g·angle factor·velocity factor, plus the group's passive torque (reported apart, as
// the active and passive parts); a worker's strength mixes the two groups around their age with weights
// linear in age (models::anderson_2007_age_blend), every term together. Its total is bounded above by
//   cap = cap_constant + cap_per_year·age + cap_per_m·H + cap_per_kg·M
// Harbo 2012's prediction for the same person and action plus three residual SDs (the torque 99.87 % of
// persons of that sex, age, stature and mass stay below in Harbo's sample): the measured maximal torques
// that keep an exponential passive term from giving a strength no one has measured.
// harbo_2012_angle (the composite) fills the linear terms and sd_constant with Harbo's, each multiplied by a
// single-subject torque–angle shape s(θ) normalised to 1 at Harbo's test angle
// (models/single_subject_torque_angle.hpp): the population level and spread are Harbo's, only the angle
// dependence is one subject's.
#include <array>
#include <cstddef>
#include <limits>
#include <string_view>

#include "models/anderson_2007_strength.hpp"
#include "models/joint_strength.hpp"
#include "models/sex.hpp"

namespace ergopop::models {

enum class PublishedStrengthSource { anderson_2007, harbo_2012, harbo_2012_angle };

// How many of Harbo 2012's residual SDs above its prediction Anderson 2007's total strength is bounded at.
inline constexpr double kAnderson2007CapResidualSds = 3.0;

inline constexpr std::string_view kHarbo2012AngleCitation =
    "Harbo, Brincks & Andersen 2012 isometric regression (level and residual SD) x single-subject shape "
    "(Jackson 2010 / Kentel 2011): one person's torque-angle curve, read in RBDL "
    "addons/muscle/Millard2016TorqueMuscle.cc (GymnastWholeBody), normalised to 1 at Harbo's test angle";

// "anderson_2007", "harbo_2012" or "harbo_2012_angle", the names study files use.
std::string_view to_string(PublishedStrengthSource source);

struct PublishedStrengthParts {
  double active_mean_nm = 0.0;
  double active_sd_nm = 0.0;
  double passive_nm = 0.0;
  double cap_nm = std::numeric_limits<double>::infinity();  // bound on the total (Anderson 2007)
  [[nodiscard]] StrengthEstimate total() const { return {active_mean_nm + passive_nm, active_sd_nm, cap_nm}; }
};

struct PublishedStrengthLaw {
  PublishedStrengthSource source = PublishedStrengthSource::harbo_2012;
  // Linear terms (Harbo 2012): N·m, N·m per year, per metre, per kilogram; residual SD (N·m).
  double constant_nm = 0.0;
  double per_year_nm = 0.0;
  double per_m_nm = 0.0;
  double per_kg_nm = 0.0;
  double sd_constant_nm = 0.0;
  // harbo_2012_angle: the shape factor s(θ) the linear terms and SD above were multiplied by (1 otherwise).
  double shape_factor = 1.0;
  // Product term (Anderson 2007), per age group: g·angle factor·velocity factor (m/s², times c1·H·M gives
  // N·m) and the passive torque (N·m); the level c1 at the groups' mid-ages.
  bool has_level = false;
  std::array<double, kAnderson2007AgeGroups> factor_m_s2{};
  std::array<double, kAnderson2007AgeGroups> passive_nm{};
  std::array<double, kAnderson2007AgeGroups> level_mean{};
  std::array<double, kAnderson2007AgeGroups> level_sd{};
  // Bound on the total (has_cap): N·m, N·m per year, per metre, per kilogram.
  bool has_cap = false;
  double cap_constant_nm = 0.0;
  double cap_per_year_nm = 0.0;
  double cap_per_m_nm = 0.0;
  double cap_per_kg_nm = 0.0;

  // The bound for a person (+∞ without has_cap, never below 0). Allocation- and exception-free.
  [[nodiscard]] double cap_at(double age_years, double stature_m, double mass_kg) const noexcept;

  // The person's strength, active and passive. Allocation- and exception-free.
  [[nodiscard]] PublishedStrengthParts parts(double age_years, double stature_m,
                                             double mass_kg) const noexcept;
  [[nodiscard]] StrengthEstimate at(double age_years, double stature_m, double mass_kg) const noexcept {
    return parts(age_years, stature_m, mass_kg).total();
  }
};

// Anderson 2007 for `action` at the anatomical angle (rad) and anatomical rate (rad/s) of the joint the
// action moves; the rate is turned into the action's shortening speed (positive for a flexion action when
// the joint flexes, for an extension action when it extends). Throws std::invalid_argument for an action the
// table does not have.
PublishedStrengthLaw anderson_2007_law(JointAction action, Sex sex, double angle_rad, double rate_rad_s);

// Harbo 2012's equation for `action` (models::harbo_2012_equation_for), posture-independent. Throws
// std::invalid_argument for an action the article did not test.
PublishedStrengthLaw harbo_2012_law(JointAction action, Sex sex);

// Harbo 2012's isometric equation for `action` times the single-subject shape s(θ) at the anatomical angle
// (rad) of the joint the action moves, s(Harbo's test angle) = 1. Throws std::invalid_argument for an action
// without an isometric Harbo equation at a stated angle or without a shape (only elbow flexion has both).
PublishedStrengthLaw harbo_2012_angle_law(JointAction action, Sex sex, double angle_rad);

// The body joint (right side) whose anatomical angle harbo_2012_angle evaluates the shape at, e.g.
// "right_elbow_flexion"; "" for an action the composite does not cover.
std::string_view harbo_2012_angle_joint(JointAction action);

// The law of `source` for `action`, as above.
PublishedStrengthLaw published_strength_law(PublishedStrengthSource source, JointAction action, Sex sex,
                                            double angle_rad, double rate_rad_s);

// Parses "anderson_2007", "harbo_2012" or "harbo_2012_angle"; throws std::invalid_argument otherwise.
PublishedStrengthSource parse_published_strength_source(std::string_view name);

// +1 when positive anatomical angles are the action's own direction (flexion, dorsiflexion, abduction),
// −1 for the opposite actions (extension, plantarflexion, adduction).
double action_direction(JointAction action);

// The source's citation and what the law does with it, for reports.
std::string_view published_strength_provenance(PublishedStrengthSource source);

}  // namespace ergopop::models
