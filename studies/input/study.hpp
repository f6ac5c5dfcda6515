#pragma once
// A study as read from its YAML file: the task, the population and what to report.
// Units are SI (s, m, kg); fatigue resistance m in minutes as in the paper.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "models/body_support.hpp"
#include "motion/motion_clip.hpp"
#include "motion/savitzky_golay.hpp"
#include "studies/input/posture_file.hpp"
#include "studies/input/study_echo.hpp"

namespace ergopop::studies {

// Fatigue resistance m of one muscle group: a normal law truncated to [lower_min, upper_min]
// (the paper's hip/back group, 1.9701 ± 1.1476, would otherwise put 4 % of workers below zero).
struct FatigueResistanceLaw {
  double mean_min = 0.0;
  double sd_min = 0.0;
  double lower_min = 0.0;
  double upper_min = std::numeric_limits<double>::infinity();
};

// How a joint's strength is set. "calibrated": the mean strength is such that the reference
// worker's relative load at the task posture equals `relative_load_at_mean`, with coefficient of
// variation `cv` (the paper's drilling table implies both, see models/drilling_calibration.hpp).
// "anderson_2007", "harbo_2012": a published population strength (models/published_strength_law.hpp) that
// depends on the worker's sex, age, stature and mass and, for anderson_2007, on the joint's angle and rate
// in the task posture; "harbo_2012_angle": harbo_2012 times a single-subject torque-angle shape at the
// joint's angle, 1 at Harbo's test angle (elbow flexion only); relative_load_at_mean, cv and female_ratio are
// then unused. "chaffin_1999" (the paper's source) is rejected: its coefficients could not be confirmed.
struct StrengthSpec {
  std::string model;
  std::string action;
  double relative_load_at_mean = 0.0;
  double cv = 0.0;
  // Women's mean strength for this action as a fraction of men's (same CV); required when the
  // population includes women, since the ratio differs between joint actions.
  double female_ratio = 1.0;
};

// One reported joint: the joint whose torque loads it, its muscle group and its laws.
struct OutcomeJointSpec {
  std::string label;
  std::string joint_name;
  std::string muscle_group;
  StrengthSpec strength;
  FatigueResistanceLaw resistance;
  // A name of models::kFatigueModelNames; "ma" (the paper's model) unless the study says otherwise.
  std::string fatigue_model = "ma";
  // "ma_recovery"'s recovery rate R (min⁻¹) when the study sets it; absent: models::kMaRecoveryRatePerMin
  // (2.4, read in a quotation of Ma et al. 2010: an assumption, docs/sources.md).
  std::optional<double> recovery_rate_per_min;
  // "file:line:col" of the joint's entry in the study, so that errors raised after parsing name the place.
  std::string source_location;
};

// Stature and mass of one sex: fixed, or stature normal and mass lognormal (mass is right-skewed:
// a normal law fitted to 3DSSPP's percentiles would put some workers below zero kilograms), with
// a correlation between stature and log mass.
struct AnthropometryLaw {
  std::string set;  // the percentile set it was fitted to (models/anthropometric_population.hpp), or ""
  double stature_mean_m = 0.0;
  double stature_sd_m = 0.0;
  double mass_log_mean = 0.0;  // ln(kg)
  double mass_log_sd = 0.0;
  double correlation = 0.0;
  [[nodiscard]] bool fixed() const { return stature_sd_m == 0.0 && mass_log_sd == 0.0; }
};

// Correlation between the strength z-scores of joint actions of one worker (a strong shoulder tends to
// come with a strong elbow): matrix[i][j] between actions[i] and actions[j], symmetric, unit
// diagonal, positive definite. Actions not listed are independent of all others. Empty: every
// action independent, as the paper's percentile tables treat them.
struct StrengthCorrelation {
  std::vector<std::string> actions;
  std::vector<std::vector<double>> matrix;
  [[nodiscard]] bool empty() const { return actions.empty(); }
};

// A worker's age (years), uniform between min_years and max_years (a workforce, e.g. 20–65), per sex.
// Drawn only when a joint's strength depends on age (a published model).
struct AgeRange {
  double min_years = 0.0;
  double max_years = 0.0;
  [[nodiscard]] double middle_years() const { return 0.5 * (min_years + max_years); }
};

struct PopulationSpec {
  double female_fraction = 0.0;
  // Present when the study has population.age_years: [male, female].
  std::optional<std::array<AgeRange, 2>> age_years;
  AnthropometryLaw male;
  AnthropometryLaw female;
  // The body on which calibrated strengths are anchored (the paper's 50th-percentile male).
  double reference_stature_m = 0.0;
  double reference_mass_kg = 0.0;
  StrengthCorrelation strength_correlation;
};

// Intermittent work: hold the posture for work_s, rest (no load) for rest_s, repeat until the
// task's duration. Absent: the posture is held without pause (the paper's case).
struct WorkRestSchedule {
  double work_s = 0.0;
  double rest_s = 0.0;
};

// A recorded motion read once when the study is parsed: the clip, its Savitzky–Golay rates and
// accelerations, and the file it came from (shared by every copy of the study).
struct MotionPhase {
  std::string file;  // as resolved against the study file's folder
  motion::SavitzkyGolay smoother;
  motion::MotionClip clip;
  motion::JointRates rates;
};

// One phase of a task over time (task.phases): a posture held for duration_s, a recorded motion (its
// duration is the clip's length, last frame time minus first), or a rest without load.
struct TaskPhase {
  enum class Kind { hold, motion, rest };
  Kind kind = Kind::hold;
  double duration_s = 0.0;
  TaskState state;                            // hold
  std::shared_ptr<const MotionPhase> motion;  // motion
  std::string source_location;                // "file:line:col" of the phase's entry
};

// What task.work_rest_target asks: the smallest rest appended to every cycle such that at least
// population_share of the workers keep at least strength_fraction of their strength at the shift's end.
struct WorkRestTarget {
  double population_share = 0.0;
  double strength_fraction = 0.0;
  std::string source_location;
};

struct TaskSpec {
  TaskState state;
  // What carries the body (models/body_support.hpp): the fixed pelvis (the paper's) or the feet.
  models::BodySupport support = models::BodySupport::pelvis;
  double duration_s = 0.0;  // for phases: the whole task (cycles × cycle, or the shift), derived
  double reporting_interval_s = 0.0;
  std::optional<WorkRestSchedule> schedule;
  // A task over time (empty: the held posture above). The phases run `cycles` times, the last of them
  // cut at duration_s when the task is a shift (cycle.shift_s).
  std::vector<TaskPhase> phases;
  double cycle_s = 0.0;  // the phases' total duration
  std::uint64_t cycle_repeat = 1;
  bool shift = false;  // duration_s came from cycle.shift_s
  std::optional<WorkRestTarget> work_rest_target;
  [[nodiscard]] bool has_phases() const { return !phases.empty(); }
};

// The paper's percentile tables: strength columns S + kσ, fatigue-resistance rows m̄ + jσ_m.
struct GridSpec {
  std::vector<double> strength_sigmas{-2, -1, 0, 1, 2};
  std::vector<double> met_resistance_sigmas{-1, 0, 1};
  std::vector<double> reduction_resistance_sigmas{0, 1, 2};
};

// The figures a 40-worker-style experiment reports for one cohort, measured or simulated: the
// strength reduction at the task's end among the workers who sustain it, as fractions (0.537 for
// 53.7 %), and how many did not sustain it.
struct CohortFigures {
  double reduction_mean = 0.0;
  double reduction_sd = 0.0;
  double reduction_min = 0.0;
  double reduction_max = 0.0;
  std::uint64_t not_sustaining = 0;
};

// What an experiment measured on a cohort, to compare a simulated cohort of the same size with.
struct MeasuredCohort : CohortFigures {
  std::string source;
};

// `ergopop validate`: simulate `cohorts` cohorts of `cohort_size` workers and compare each
// statistic's distribution with the measured one.
struct ValidationSpec {
  std::string joint;  // label of the reported joint the experiment measured
  std::uint64_t cohort_size = 0;
  std::uint64_t cohorts = 0;
  MeasuredCohort measured;
};

struct Study {
  std::string name;
  std::string description;
  std::string source;  // the file it was read from, or "built-in:<name>"
  TaskSpec task;
  PopulationSpec population;
  std::vector<OutcomeJointSpec> joints;
  GridSpec grid;
  std::uint64_t workers = 0;
  std::uint64_t seed = 0;
  std::optional<ValidationSpec> validation;
  StudyEcho echo;  // the file's own tree, echoed by the outputs (workers and seed as run)
};

}  // namespace ergopop::studies
