#pragma once
// Where Anderson, Madigan & Nussbaum 2007 (models/anderson_2007_strength.hpp) is evaluated: its angles and
// its subjects' ages.
//
// The article's Results, as quoted in a secondary compilation of joint-strength sources (docs/sources.md; the
// article itself, PMC6820133, could not be opened here): angles positive in flexion (dorsiflexion at the
// ankle), 0 rad the anatomical position, which is this project's convention; the dynamometer's approximate
// ranges of motion: hip −0.5 to 1.3 rad (−29° to 74°), knee 0 to 1.8 rad (0° to 103°), ankle −0.6 to
// 0.5 rad (−34° to 29°; the dynamometer, not the subjects, limited plantarflexion). Outside its range a
// joint's law is evaluated at the range's edge (the angle clamped), so neither the cosine nor the passive
// exponential is followed past the data; the run notes say which joints and how much of the task or cycle
// were outside (studies/pipeline/published_strength_notes.hpp).
//
// Velocity: no domain is imposed. The same source quotes the test speeds, 60 and 120 °/s at the hip and 75
// and 150 °/s at the knee, each with a free "high speed" trial whose speed is not given; RBDL notes that
// eccentric data were not collected at the higher speeds, and the eccentric term is not used here (v = 1
// for ω ≤ 0); the concentric factor falls to 0 at the model's own ω_max and is clamped there.
//
// Age: the subjects were 18–25 (14), 55–65 (14) and over 65 (6) years, an equal number of men and women in
// each group (RBDL's description of the data set, Millard2016TorqueMuscle.h, and the same source); no upper
// age is stated. A worker younger than 18 is outside the data: the law takes the youngest group's
// parameters (the age mixing's nearest-group rule below its mid-age 21.5 years) and the run notes say what
// share of the workers that is.
#include <string_view>

#include "models/joint_strength.hpp"

namespace ergopop::models {

// One joint's angle range (anatomical, rad): [lower, upper].
struct AngleRange {
  double lower_rad = 0.0;
  double upper_rad = 0.0;
};

// The range of `action`'s joint (one of the Anderson 2007 actions; hip, knee or ankle).
AngleRange anderson_2007_angle_range(JointAction action);

// `angle_rad` clamped to anderson_2007_angle_range(action).
double anderson_2007_angle_in_range(JointAction action, double angle_rad);

// The youngest age (years) of Anderson's subjects.
inline constexpr double kAnderson2007YoungestAgeYears = 18.0;

}  // namespace ergopop::models
