#pragma once
// Lower-limb maximum voluntary joint torque as a function of joint angle and angular velocity, for men and
// women in three age groups: Anderson D.E., Madigan M.L. & Nussbaum M.A. (2007), "Maximum voluntary joint
// torque as a function of joint angle and angular velocity: model development and application to the lower
// limb", J Biomech 40(14):3105–3113, Table 3 (mean and SD of every parameter over the subjects of a group;
// 34 subjects: 14 aged 18–25, 14 aged 55–65, 6 over 65).
//
// The table was read in the rigid-body dynamics library RBDL (rbdl/rbdl, addons/muscle/
// Millard2016TorqueMuscle.cc, arrays Anderson2007Table3Mean and Anderson2007Table3Std, which say they carry
// Table 3 row by row), together with its description of the model (addons/muscle/
// TorqueMuscleFunctionFactory.{h,cc}). The numbers are the article's; the code is this project's.
//
// The model, for one joint action (torques positive in the action's own direction):
//   active  = c1·m·g·h · max(0, cos(c2·(θ − c3))) · v(ω)       (peak isometric c1·m·g·h at θ = c3)
//   v(ω)    = (2·c4·c5 + ω·(c5 − 3·c4)) / (2·c4·c5 + ω·(2·c5 − 4·c4))   for concentric ω ≥ 0, clamped at 0
//             (v(c4) = 0.75 and v(c5) = 0.5 exactly: c4 and c5 are the speeds, rad/s, of 75 % and 50 % of
//             the isometric torque; v reaches 0 at ω_max = 2·c4·c5/(3·c4 − c5) when c5 < 3·c4)
//   passive = b1·e^(k1·θ) + b2·e^(k2·θ)                          (N·m, not scaled by m·g·h)
// with m the body mass (kg), h the stature (m), g = 9.81 m/s², θ in rad, ω in rad/s.
//
// Angle zero and sign (derived, not read: RBDL gives the convention only in a figure): θ = 0 is the
// anatomical standing posture and positive θ is hip flexion, knee flexion and ankle dorsiflexion, the body
// model's anatomical angles (models/joint_table.cpp) one for one. The table itself supports this reading:
// the hip extensors peak at c3 = 53° of flexion and the hip flexors at −12° (in extension), the knee
// extensors at 65° of flexion, the knee flexors at 30°, the plantarflexors at 23° of dorsiflexion, the
// dorsiflexors at −11° (plantarflexed); and each passive term is negative (resists the action) where the
// antagonist is stretched: knee extension at θ = 0 gets −6.25 N·m, ankle plantarflexion gains
// 0.967·e^(6.09·θ) in dorsiflexion. Anderson's "ankle extension" is plantarflexion, "ankle flexion"
// dorsiflexion.
//
// What is not used: Anderson's eccentric velocity term with c6. RBDL notes that it falls to large negative
// values at fast eccentric speeds and does not print it; an eccentric (lengthening, ω < 0) contraction is
// therefore given the isometric torque, v = 1, a conservative choice (eccentric strength exceeds isometric).
//
// Passive term: only the one-sided term that assists the action (the exponential with b > 0), as RBDL builds
// Anderson's passive curve (TorqueMuscleFunctionFactory::createAnderson2007PassiveTorqueAngleCurve keeps
// "the positive side of the curve", the passive torque of the action's own stretched tissues); the other
// term, which resists the action, is the opposite action's passive curve with the sign turned, and is not
// subtracted. Subtracting it made strength negative past about 60° of hip flexion (hip flexion at 80°: 55 N·m
// active against −1822 N·m passive), an exponential far outside any measured passive hip moment.
//
// Bound: the exponential assisting term grows without limit, so every total strength is bounded by the
// measured maximal torques of another source (models::PublishedStrengthLaw, cap_*): Harbo 2012's predicted
// peak torque of the same person plus three residual SDs (models/harbo_2012_strength.hpp).
//
// Between-worker spread: the SD of the level parameter c1 (the other parameters at their group means).
// Age (one rule for every parameter): Table 3 has three groups with a gap from 26 to 54 years. A person's
// strength is the age-weighted mean of the strengths the two groups around their age give (level, shape and
// passive terms of each group together; weights linear in age between the groups' mid-ages 21.5 and 60
// years, and between 60 and an assumed mid-age of 70 for the "over 65" group; the nearest group's alone
// outside 21.5–70). Strength is therefore continuous in age. This project's assumption (docs/sources.md).
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "models/joint_strength.hpp"
#include "models/sex.hpp"

namespace ergopop::models {

// One block of Table 3: c1 (dimensionless, torque per m·g·h), c2 (1/rad), c3 (rad), c4, c5 (rad/s), c6
// (dimensionless), b1 (N·m), k1 (1/rad), b2 (N·m), k2 (1/rad).
struct Anderson2007Parameters {
  double c1 = 0.0;
  double c2 = 0.0;
  double c3_rad = 0.0;
  double c4_rad_s = 0.0;
  double c5_rad_s = 0.0;
  double c6 = 0.0;
  double b1_nm = 0.0;
  double k1_per_rad = 0.0;
  double b2_nm = 0.0;
  double k2_per_rad = 0.0;
};

enum class Anderson2007AgeGroup { young_18_to_25, middle_55_to_65, senior_over_65 };
inline constexpr std::size_t kAnderson2007AgeGroups = 3;
inline constexpr std::size_t kAnderson2007ActionCount = 6;

// The six joint actions of Table 3, in the table's order (hip, knee, ankle; extension then flexion).
inline constexpr std::array<JointAction, kAnderson2007ActionCount> kAnderson2007Actions = {
    JointAction::hip_extension, JointAction::hip_flexion,          JointAction::knee_extension,
    JointAction::knee_flexion,  JointAction::ankle_plantarflexion, JointAction::ankle_dorsiflexion,
};

// Standard gravity as RBDL's scaling of Table 3 uses it (m/s²).
inline constexpr double kAnderson2007GravityM_S2 = 9.81;

// Mid-ages (years) of the age groups for the mixing in age: 18–25 and 55–65 from the group bounds;
// 70 for "over 65" is an assumption (the article's group has no upper bound in RBDL's description).
inline constexpr std::array<double, kAnderson2007AgeGroups> kAnderson2007GroupMidAgeYears = {21.5, 60.0,
                                                                                             70.0};

// Table 3 entry for `action` (one of kAnderson2007Actions), sex and age group: the parameters' means, or
// their SDs. std::nullopt for an action the table does not have.
std::optional<Anderson2007Parameters> anderson_2007_mean(JointAction action, Sex sex,
                                                         Anderson2007AgeGroup group);
std::optional<Anderson2007Parameters> anderson_2007_sd(JointAction action, Sex sex,
                                                       Anderson2007AgeGroup group);

[[nodiscard]] bool anderson_2007_has(JointAction action);

// The two age groups whose strengths a person of `age_years` mixes, and the weight of the upper one
// (0 at or below its lower group's mid-age, 1 at the upper's; lower = upper outside 21.5–70 years).
struct Anderson2007AgeBlend {
  std::size_t lower = 0;
  std::size_t upper = 0;
  double upper_weight = 0.0;
};
Anderson2007AgeBlend anderson_2007_age_blend(double age_years) noexcept;

// cos(c2·(θ − c3)) clamped at 0, dimensionless.
double anderson_2007_angle_factor(const Anderson2007Parameters& p, double angle_rad);
// v(ω) above: 1 for ω ≤ 0 (isometric and eccentric), the concentric factor clamped at 0 otherwise.
double anderson_2007_velocity_factor(const Anderson2007Parameters& p, double velocity_rad_s);
// The assisting terms of b1·e^(k1·θ) + b2·e^(k2·θ) (those with b > 0, see above), N·m, ≥ 0.
double anderson_2007_passive_nm(const Anderson2007Parameters& p, double angle_rad);

// The strength of one person (sex, age, stature, mass) for one action at one angle and speed: the active
// part's mean and SD over the person's group (from c1's mean and SD), and the passive part, which the
// article gives without spread; the two age groups around the person mixed as described above. No bound.
struct Anderson2007Strength {
  double active_mean_nm = 0.0;
  double active_sd_nm = 0.0;
  double passive_nm = 0.0;
  // Total voluntary strength before the bound: active + passive.
  [[nodiscard]] double total_mean_nm() const { return active_mean_nm + passive_nm; }
};

// Throws std::invalid_argument for an action the table does not have or a non-positive stature or mass.
Anderson2007Strength anderson_2007_strength(JointAction action, Sex sex, double age_years, double stature_m,
                                            double mass_kg, double angle_rad, double velocity_rad_s);

// The level c1 (mean, SD) mixed in age as described above.
struct Anderson2007Level {
  double mean = 0.0;
  double sd = 0.0;
};
Anderson2007Level anderson_2007_level(JointAction action, Sex sex, double age_years);

inline constexpr std::string_view kAnderson2007Citation =
    "Anderson, Madigan & Nussbaum 2007, J Biomech 40:3105, Table 3 (read in RBDL, "
    "addons/muscle/Millard2016TorqueMuscle.cc); age groups mixed linearly in age, one-sided passive term "
    "(assumption); total bounded by Harbo 2012 + 3 "
    "residual SDs";

}  // namespace ergopop::models
