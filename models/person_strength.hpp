#pragma once
// Every published strength of one person at one posture, for `ergopop strength`: per joint action and
// source, the strength of the person's group (mean, SD, 5th/50th/95th percentile) with its active and
// passive parts, the angle it was evaluated at and the condition the source measured it in.
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "models/joint_strength.hpp"
#include "models/joint_table.hpp"
#include "models/published_strength_law.hpp"
#include "models/sex.hpp"

namespace ergopop::models {

struct Person {
  Sex sex = Sex::male;
  double age_years = 40.0;
  double stature_m = 0.0;
  double mass_kg = 0.0;
};

struct PersonStrengthRow {
  JointAction action = JointAction::shoulder_flexion;
  PublishedStrengthSource source = PublishedStrengthSource::harbo_2012;
  std::string joint;        // the body joint whose angle and rate were used ("" when posture-independent)
  double angle_deg = 0.0;   // anatomical angle used (anderson_2007, harbo_2012_angle), or the source's test
                            // angle (harbo_2012)
  double rate_deg_s = 0.0;  // anatomical rate used (anderson_2007), or the test speed (harbo_2012 isokinetic)
  std::string condition;    // how the source measured it
  double active_mean_nm = 0.0;
  double active_sd_nm = 0.0;
  double passive_nm = 0.0;
  // The bound on the total (anderson_2007: Harbo 2012's prediction + 3 residual SDs), +∞ without one.
  double cap_nm = std::numeric_limits<double>::infinity();
  // Mean, SD and percentiles of one quantity: the strength N(active + passive, active SD) of the person's
  // group floored at 0 and bounded by cap_nm, as every run uses it (models::strength_at_percentile; mean
  // and SD by models::clamped_strength_moments).
  double mean_nm = 0.0;
  double sd_nm = 0.0;
  double p5_nm = 0.0;  // at z(5 %), z(50 %), z(95 %)
  double p50_nm = 0.0;
  double p95_nm = 0.0;
  bool inside_sample = true;  // harbo_2012: the person lies in the article's sample ranges
};

// The rows for every action each source covers, Anderson 2007 first (lower limb, at the right hip, knee and
// ankle angles and rates of `angle_rad` and `rate_rad_s`, anatomical, Table 1 order), then Harbo 2012, then
// harbo_2012_angle (Harbo's isometric equation times a single-subject shape at the right elbow's angle).
// Throws std::invalid_argument for a non-positive stature or mass.
std::vector<PersonStrengthRow> person_strengths(const Person& person, const JointVector& angle_rad,
                                                const JointVector& rate_rad_s);

}  // namespace ergopop::models
