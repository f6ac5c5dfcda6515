#include "studies/input/study_parser.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <Eigen/Core>

#include "distributions/correlated_normals.hpp"
#include "models/anthropometric_population.hpp"
#include "models/fatigue_model_registry.hpp"
#include "models/fatigue_resistance.hpp"
#include "models/joint_strength.hpp"
#include "models/joint_table.hpp"
#include "motion/csv_motion_file.hpp"
#include "motion/input_limits.hpp"
#include "motion/motion_file.hpp"
#include "studies/input/anthropometry_ranges.hpp"
#include "studies/input/builtin_studies.hpp"
#include "studies/input/input_error.hpp"
#include "studies/input/published_strength_input.hpp"
#include "studies/input/study_echo_yaml.hpp"
#include "studies/input/task_state_yaml.hpp"
#include "studies/input/yaml_input.hpp"

namespace ergopop::studies {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr unsigned long long kMaxWorkers = 10'000'000'000ULL;
// Longest task a study may describe: a working week, far beyond any static hold.
constexpr double kMaxDurationS = 7 * 24 * 3600.0;

// The range of a study's Ma recovery rate R, min⁻¹ [choice]: from a recovery time constant of 1000 min to one
// of 0.6 s, wide around the default 2.4 (docs/sources.md, "Input limits").
constexpr double kMinRecoveryRatePerMin = 1e-3;
constexpr double kMaxRecoveryRatePerMin = 100.0;

// At most this many reporting times (duration_s / reporting_interval_s): a week reported every 10 s.
constexpr long long kMaxReportingTimes = 60'000;
// At most this many σ per list of the percentile grid.
constexpr std::size_t kMaxGridSigmas = 100;

// Largest mean fatigue resistance a study may give, in minutes: 50 times the largest published mean.
constexpr double kMaxFatigueResistanceMin = 100.0;

// A key present where the run would ignore it is an error, not silence: the user meant something by it.
void refuse_without_effect(const YamlInput& in, const YAML::Node& node, const std::string& what,
                           const std::string& why) {
  if (node) in.fail(node, what + " has no effect: " + why + "; remove it");
}

AnthropometryLaw parse_anthropometry(const YamlInput& in, const YAML::Node& node, const std::string& what,
                                     models::Sex sex) {
  AnthropometryLaw law;
  if (node.IsMap() && node["set"]) {
    in.require_map(node, what, {"set", "stature_mass_correlation"});
    law.set = in.text(node["set"], "set");
    try {
      const models::SexAnthropometry& data = models::for_sex(models::anthropometric_set(law.set), sex);
      const models::NormalFit stature = models::normal_fit(data.stature_m);
      const models::LognormalFit mass = models::lognormal_fit(data.mass_kg);
      law.stature_mean_m = stature.mean;
      law.stature_sd_m = stature.sd;
      law.mass_log_mean = mass.log_mean;
      law.mass_log_sd = mass.log_sd;
    } catch (const std::invalid_argument& e) {
      in.fail(node["set"], e.what());
    }
    law.correlation = models::kAssumedStatureMassCorrelation;
    if (node["stature_mass_correlation"])
      law.correlation =
          in.number_in(node["stature_mass_correlation"], "stature_mass_correlation", -0.99, 0.99);
    return law;
  }
  in.require_map(node, what, {"stature_m", "mass_kg"});
  law.stature_mean_m =
      in.number_in(in.required(node, "stature_m"), "stature_m", kMinStature_m, kMaxStature_m);
  law.mass_log_mean =
      std::log(in.number_in(in.required(node, "mass_kg"), "mass_kg", kMinMass_kg, kMaxMass_kg));
  return law;
}

// population.strength_correlation: {actions: [names], matrix: [[rows]]}, checked entry by entry and
// for positive definiteness (a Cholesky factor must exist to sample it).
StrengthCorrelation parse_strength_correlation(const YamlInput& in, const YAML::Node& node) {
  const std::string what = "population.strength_correlation";
  in.require_map(node, what, {"actions", "matrix"});
  StrengthCorrelation c;
  const YAML::Node actions = in.required(node, "actions");
  if (!actions.IsSequence() || actions.size() < 2)
    in.fail(actions, what + ".actions: expected a list of at least two joint actions");
  for (const YAML::Node& a : actions) {
    const std::string name = in.text(a, what + ".actions");
    try {
      (void)models::parse_joint_action(name);
    } catch (const std::invalid_argument& e) {
      in.fail(a, e.what());
    }
    if (std::find(c.actions.begin(), c.actions.end(), name) != c.actions.end())
      in.fail(a, what + ".actions: '" + name + "' is listed twice");
    c.actions.push_back(name);
  }
  const YAML::Node matrix = in.required(node, "matrix");
  const std::size_t n = c.actions.size();
  if (!matrix.IsSequence() || matrix.size() != n)
    in.fail(matrix, what + ".matrix: expected " + std::to_string(n) + " rows, one per action");
  Eigen::MatrixXd r(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const YAML::Node row = matrix[i];
    if (!row.IsSequence() || row.size() != n)
      in.fail(row, what + ".matrix: expected row " + std::to_string(i + 1) + " to hold " + std::to_string(n) +
                       " correlations");
    std::vector<double>& values = c.matrix.emplace_back();
    for (std::size_t j = 0; j < n; ++j) {
      values.push_back(in.number_in(row[j], what + ".matrix", -1.0, 1.0));
      r(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = values.back();
    }
  }
  try {
    (void)distributions::CorrelatedNormals(r);
  } catch (const std::invalid_argument& e) {
    in.fail(matrix, what + ": " + e.what());
  }
  return c;
}

// Every action of the correlation must be one a joint of the study samples.
void check_correlated_actions_sampled(const YamlInput& in, const YAML::Node& population,
                                      const PopulationSpec& p, const std::vector<OutcomeJointSpec>& joints) {
  for (std::size_t i = 0; i < p.strength_correlation.actions.size(); ++i) {
    const std::string& action = p.strength_correlation.actions[i];
    const bool sampled = std::any_of(joints.begin(), joints.end(),
                                     [&](const OutcomeJointSpec& j) { return j.strength.action == action; });
    if (!sampled)
      in.fail(
          population["strength_correlation"]["actions"][i],
          "population.strength_correlation: no joint of the study has the strength action '" + action + "'");
  }
}

PopulationSpec parse_population(const YamlInput& in, const YAML::Node& node) {
  in.require_map(
      node, "population",
      {"female_fraction", "male", "female", "reference_body", "strength_correlation", "age_years"});
  PopulationSpec p;
  if (node["female_fraction"])
    p.female_fraction = in.number_in(node["female_fraction"], "female_fraction", 0.0, 1.0);
  if (p.female_fraction < 1.0)
    p.male = parse_anthropometry(in, in.required(node, "male"), "population.male", models::Sex::male);
  else
    refuse_without_effect(in, node["male"], "population.male", "female_fraction is 1 (no men)");
  if (p.female_fraction > 0.0)
    p.female = parse_anthropometry(in, in.required(node, "female"), "population.female", models::Sex::female);
  else
    refuse_without_effect(in, node["female"], "population.female", "female_fraction is 0 (no women)");
  const YAML::Node ref = in.required(node, "reference_body");
  in.require_map(ref, "population.reference_body", {"stature_m", "mass_kg"});
  p.reference_stature_m =
      in.number_in(in.required(ref, "stature_m"), "stature_m", kMinStature_m, kMaxStature_m);
  p.reference_mass_kg = in.number_in(in.required(ref, "mass_kg"), "mass_kg", kMinMass_kg, kMaxMass_kg);
  if (node["strength_correlation"])
    p.strength_correlation = parse_strength_correlation(in, node["strength_correlation"]);
  if (node["age_years"]) p.age_years = parse_age_years(in, node["age_years"], p.female_fraction);
  return p;
}

StrengthSpec parse_strength(const YamlInput& in, const YAML::Node& node, bool has_women) {
  in.require_map(node, "strength", {"model", "action", "relative_load_at_mean", "cv", "female_ratio"});
  StrengthSpec s;
  s.model = in.text(in.required(node, "model"), "strength.model");
  if (is_published_strength_model(s.model)) return parse_published_strength(in, node, s.model);
  s.action = in.text(in.required(node, "action"), "strength.action");
  // Chaffin's (1999) equations, the paper's source, could not be confirmed (docs/models.md).
  if (s.model == "chaffin_1999")
    in.fail(
        node["model"],
        "strength model 'chaffin_1999' is not available: the coefficients of Chaffin, Andersson & Martin's "
        "equations could not be confirmed in any readable source; expected calibrated, anderson_2007, "
        "harbo_2012 or harbo_2012_angle");
  if (s.model != "calibrated")
    in.fail(node["model"], "unknown strength model '" + s.model +
                               "'; expected calibrated, anderson_2007, harbo_2012 or harbo_2012_angle");
  s.relative_load_at_mean =
      in.number_in(in.required(node, "relative_load_at_mean"), "relative_load_at_mean", 1e-6, 1.0);
  s.cv = in.number_in(in.required(node, "cv"), "cv", 0.0, 0.5);
  if (has_women)
    s.female_ratio = in.number_in(in.required(node, "female_ratio"), "female_ratio", 0.1, 1.5);
  else
    refuse_without_effect(in, node["female_ratio"], "strength.female_ratio", "the population has no women");
  return s;
}

FatigueResistanceLaw parse_resistance(const YamlInput& in, const YAML::Node& node, const std::string& group,
                                      const YAML::Node& group_node) {
  FatigueResistanceLaw law;
  if (!node) {
    // The paper's table "Fatigue resistance m̄ for different muscle groups" is the default.
    try {
      const models::FatigueResistance r =
          models::default_fatigue_resistance(models::parse_muscle_group(group));
      law.mean_min = r.mean_min;
      law.sd_min = r.sd_min;
    } catch (const std::invalid_argument& e) {
      in.fail(group_node, e.what());
    }
    return law;
  }
  in.require_map(node, "fatigue_resistance_min", {"mean", "sd", "lower", "upper"});
  const YAML::Node mean = in.required(node, "mean");
  law.mean_min = in.positive(mean, "fatigue_resistance_min.mean");
  if (law.mean_min > kMaxFatigueResistanceMin)
    in.fail(mean,
            "fatigue_resistance_min.mean " + mean.Scalar() + " min is not plausible: the published " +
                "means are 0.4 to 2 min (the paper's table) and the library's regressions stay below 10; " +
                "expected at most " + std::to_string(static_cast<int>(kMaxFatigueResistanceMin)));
  law.sd_min =
      in.number_in(in.required(node, "sd"), "fatigue_resistance_min.sd", 0.0, kMaxFatigueResistanceMin);
  if (node["lower"])
    law.lower_min = in.number_in(node["lower"], "fatigue_resistance_min.lower", 0.0, law.mean_min);
  if (node["upper"])
    law.upper_min = in.number_in(node["upper"], "fatigue_resistance_min.upper", law.mean_min, kInfinity);
  return law;
}

// The joint, its strength action and its muscle group must be names the models know; checked here so that
// the error names the line (the pipeline would otherwise refuse them without a place).
void check_joint_names(const YamlInput& in, const YAML::Node& node, const OutcomeJointSpec& spec) {
  try {
    (void)models::joint_index(spec.joint_name);
  } catch (const std::invalid_argument& e) {
    in.fail(node["joint"], "joint '" + spec.label + "': " + e.what());
  }
  try {
    (void)models::parse_joint_action(spec.strength.action);
  } catch (const std::invalid_argument& e) {
    in.fail(node["strength"]["action"], "joint '" + spec.label + "': " + e.what());
  }
  try {
    (void)models::parse_muscle_group(spec.muscle_group);
  } catch (const std::invalid_argument& e) {
    in.fail(node["muscle_group"], "joint '" + spec.label + "': " + e.what());
  }
}

std::vector<OutcomeJointSpec> parse_joints(const YamlInput& in, const YAML::Node& node, bool has_women) {
  if (!node.IsSequence() || node.size() == 0) in.fail(node, "expected joints to be a non-empty list");
  std::vector<OutcomeJointSpec> joints;
  for (const YAML::Node& j : node) {
    in.require_map(j, "a joint",
                   {"label", "joint", "muscle_group", "strength", "fatigue_resistance_min", "fatigue_model",
                    "recovery_rate_per_min"});
    OutcomeJointSpec spec;
    spec.source_location = in.location_of(j);
    spec.label = in.name(in.required(j, "label"), "label");
    spec.joint_name = in.text(in.required(j, "joint"), "joint");
    const YAML::Node group = in.required(j, "muscle_group");
    spec.muscle_group = in.text(group, "muscle_group");
    spec.strength = parse_strength(in, in.required(j, "strength"), has_women);
    check_joint_names(in, j, spec);
    spec.resistance = parse_resistance(in, j["fatigue_resistance_min"], spec.muscle_group, group);
    if (const YAML::Node model = j["fatigue_model"]) {
      spec.fatigue_model = in.text(model, "fatigue_model");
      const auto& names = models::kFatigueModelNames;
      if (std::find(names.begin(), names.end(), spec.fatigue_model) == names.end()) {
        std::string valid;
        for (std::string_view n : names) valid += (valid.empty() ? "" : ", ") + std::string(n);
        in.fail(model, "unknown fatigue model '" + spec.fatigue_model + "'; expected one of: " + valid);
      }
    }
    if (const YAML::Node rate = j["recovery_rate_per_min"]) {
      if (spec.fatigue_model != models::MaRecoveryModel::kName)
        in.fail(rate, "recovery_rate_per_min has no effect unless fatigue_model is ma_recovery");
      spec.recovery_rate_per_min =
          in.number_in(rate, "recovery_rate_per_min", kMinRecoveryRatePerMin, kMaxRecoveryRatePerMin);
    }
    for (const OutcomeJointSpec& earlier : joints)
      if (earlier.label == spec.label) in.fail(j["label"], "duplicate joint label '" + spec.label + "'");
    joints.push_back(std::move(spec));
  }
  return joints;
}

std::vector<double> parse_sigmas(const YamlInput& in, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() == 0)
    in.fail(node, "expected " + what + " to be a non-empty list of numbers");
  if (node.size() > kMaxGridSigmas)
    in.fail(node, what + ": " + std::to_string(node.size()) + " entries; expected at most " +
                      std::to_string(kMaxGridSigmas) + " (the paper's tables have 3 to 5)");
  std::vector<double> values;
  for (const YAML::Node& v : node) values.push_back(in.number_in(v, what, -4.0, 4.0));
  return values;
}

GridSpec parse_grid(const YamlInput& in, const YAML::Node& node) {
  GridSpec g;
  if (!node) return g;
  in.require_map(node, "grid", {"strength_sigmas", "met_resistance_sigmas", "reduction_resistance_sigmas"});
  if (node["strength_sigmas"])
    g.strength_sigmas = parse_sigmas(in, node["strength_sigmas"], "strength_sigmas");
  if (node["met_resistance_sigmas"])
    g.met_resistance_sigmas = parse_sigmas(in, node["met_resistance_sigmas"], "met_resistance_sigmas");
  if (node["reduction_resistance_sigmas"])
    g.reduction_resistance_sigmas =
        parse_sigmas(in, node["reduction_resistance_sigmas"], "reduction_resistance_sigmas");
  return g;
}

// Every row of the percentile grid must have a fatigue resistance m̄ + jσ > 0 for every joint; refused at the
// σ's line with the joint's label (the grid builder could only say which joint).
std::string compact(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

void check_grid_resistances(const YamlInput& in, const YAML::Node& root, const Study& s) {
  const YAML::Node grid = root["grid"];
  const auto check = [&](const std::vector<double>& sigmas, const char* key) {
    for (std::size_t i = 0; i < sigmas.size(); ++i)
      for (const OutcomeJointSpec& joint : s.joints) {
        const double m = joint.resistance.mean_min + sigmas[i] * joint.resistance.sd_min;
        if (!(m > 0.0)) {
          const YAML::Node at = grid && grid[key] ? grid[key][i] : root;
          in.fail(at, std::string("grid.") + key + ": the row m̄ " + compact(sigmas[i]) + "σ of joint '" +
                          joint.label + "' has fatigue resistance " + compact(m) + " min (m̄ " +
                          compact(joint.resistance.mean_min) + ", σ " + compact(joint.resistance.sd_min) +
                          " min); expected every row > 0");
        }
      }
  };
  check(s.grid.met_resistance_sigmas, "met_resistance_sigmas");
  check(s.grid.reduction_resistance_sigmas, "reduction_resistance_sigmas");
}

ValidationSpec parse_validation(const YamlInput& in, const YAML::Node& node,
                                const std::vector<OutcomeJointSpec>& joints) {
  in.require_map(node, "validation", {"joint", "cohort_size", "cohorts", "measured"});
  ValidationSpec v;
  const YAML::Node joint = in.required(node, "joint");
  v.joint = in.text(joint, "validation.joint");
  if (std::none_of(joints.begin(), joints.end(),
                   [&](const OutcomeJointSpec& j) { return j.label == v.joint; }))
    in.fail(joint, "validation.joint '" + v.joint + "' is not the label of one of the study's joints");
  v.cohort_size = in.count(in.required(node, "cohort_size"), "cohort_size", 2, 1'000'000);
  v.cohorts = in.count(in.required(node, "cohorts"), "cohorts", 1, 100'000'000);
  const YAML::Node m = in.required(node, "measured");
  in.require_map(
      m, "validation.measured",
      {"source", "reduction_mean", "reduction_sd", "reduction_min", "reduction_max", "not_sustaining"});
  v.measured.source = in.text(in.required(m, "source"), "measured.source");
  v.measured.reduction_mean = in.number_in(in.required(m, "reduction_mean"), "reduction_mean", 0.0, 1.0);
  v.measured.reduction_sd = in.number_in(in.required(m, "reduction_sd"), "reduction_sd", 0.0, 1.0);
  v.measured.reduction_min = in.number_in(in.required(m, "reduction_min"), "reduction_min", 0.0, 1.0);
  v.measured.reduction_max =
      in.number_in(in.required(m, "reduction_max"), "reduction_max", v.measured.reduction_min, 1.0);
  const YAML::Node mean = m["reduction_mean"];
  if (v.measured.reduction_mean < v.measured.reduction_min ||
      v.measured.reduction_mean > v.measured.reduction_max)
    in.fail(mean, "validation.measured.reduction_mean " + mean.Scalar() + " lies outside [reduction_min, " +
                      "reduction_max] = [" + m["reduction_min"].Scalar() + ", " +
                      m["reduction_max"].Scalar() +
                      "]; a mean cannot exceed the maximum or fall below the minimum of the same cohort");
  v.measured.not_sustaining = in.count(in.required(m, "not_sustaining"), "not_sustaining", 0, v.cohort_size);
  // Bhatia & Davis (2000, Am. Math. Monthly 107:353): values in [min, max] with mean μ have a variance of at
  // most (max − μ)(μ − min); a sample SD of n values (n − 1 in the denominator) at most √(n/(n − 1)) times
  // that.
  const double sustaining = std::max(2.0, static_cast<double>(v.cohort_size - v.measured.not_sustaining));
  const double largest_sd =
      std::sqrt((v.measured.reduction_max - v.measured.reduction_mean) *
                (v.measured.reduction_mean - v.measured.reduction_min) * sustaining / (sustaining - 1.0));
  if (v.measured.reduction_sd > largest_sd)
    in.fail(m["reduction_sd"], "validation.measured.reduction_sd " + m["reduction_sd"].Scalar() +
                                   " is more than values in [reduction_min, reduction_max] with mean " +
                                   "reduction_mean can spread (at most " + std::to_string(largest_sd) +
                                   " for " + std::to_string(static_cast<long long>(sustaining)) +
                                   " sustaining workers)");
  return v;
}

// The reporting interval over a task of t.duration_s, with the cap on the number of reporting times.
void parse_reporting_interval(const YamlInput& in, const YAML::Node& node, TaskSpec& t) {
  const YAML::Node interval = in.required(node, "reporting_interval_s");
  t.reporting_interval_s = in.number_in(interval, "reporting_interval_s", 1e-3, t.duration_s);
  if (t.duration_s / t.reporting_interval_s > kMaxReportingTimes)
    in.fail(interval, "reporting_interval_s " + interval.Scalar() + " makes " +
                          std::to_string(static_cast<long long>(t.duration_s / t.reporting_interval_s)) +
                          " reporting times over duration_s; expected at most " +
                          std::to_string(kMaxReportingTimes) + " (every reported time is stored per worker)");
}

// A held state with the posture file's keys; rates and accelerations would be silently ignored (the held
// posture's torques are static).
TaskState parse_held_state(const YamlInput& in, const YAML::Node& state, const std::string& what,
                           const std::string& why) {
  TaskState held = parse_task_state(state, in.file_name());
  if (state.IsMap()) {
    refuse_without_effect(in, state["velocity_deg_s"], what + ".velocity_deg_s", why);
    refuse_without_effect(in, state["acceleration_deg_s2"], what + ".acceleration_deg_s2", why);
  }
  return held;
}

// A path written in the study file, relative to the study file's folder (a built-in study: the current
// folder).
std::string relative_to_study(const YamlInput& in, const std::string& path) {
  const std::filesystem::path written(path);
  if (written.is_absolute() || in.file_name().rfind("built-in:", 0) == 0) return path;
  return (std::filesystem::path(in.file_name()).parent_path() / written).string();
}

// motion.loads: loads the study adds to the clip's own on the frames from from_s to to_s (clip time, both
// ends included), e.g. a part held in a BVH recording, which carries no loads.
void add_study_loads(const YamlInput& in, const YAML::Node& windows, motion::MotionClip& clip) {
  if (!windows.IsSequence())
    in.fail(windows, "motion.loads must be a list of {from_s, to_s, loads: [{point, force_n, moment_nm}]}");
  if (clip.loads.empty()) clip.loads.resize(clip.frame_count());
  for (const YAML::Node& window : windows) {
    in.require_map(window, "motion.loads entry", {"from_s", "to_s", "loads"});
    const double from_s =
        in.number_in(in.required(window, "from_s"), "from_s", clip.time_s.front(), clip.time_s.back());
    const double to_s = in.number_in(in.required(window, "to_s"), "to_s", from_s, clip.time_s.back());
    YAML::Node held;  // the posture file's loads list, read by its own parser (line numbers kept)
    held["loads"] = in.required(window, "loads");
    const TaskState state = parse_task_state(held, in.file_name());
    for (std::size_t i = 0; i < clip.frame_count(); ++i)
      if (clip.time_s[i] >= from_s && clip.time_s[i] <= to_s)
        clip.loads[i].insert(clip.loads[i].end(), state.loads.begin(), state.loads.end());
  }
}

// Whether `path` names something, a broken or looping symlink included: what it is, if it is no regular file,
// is the reader's to say (motion/regular_file.hpp). The error_code forms: a symlink loop makes the throwing
// ones raise a raw filesystem_error.
bool names_something(const std::string& path) {
  std::error_code ignored;
  return std::filesystem::exists(path, ignored) || std::filesystem::is_symlink(path, ignored);
}

std::shared_ptr<const MotionPhase> parse_motion_phase(const YamlInput& in, const YAML::Node& node) {
  in.require_map(node, "motion",
                 {"file", "sg_window", "sg_order", "bvh_unit", "bvh_up", "bvh_mapping", "loads"});
  auto phase = std::make_shared<MotionPhase>();
  const YAML::Node file = in.required(node, "file");
  phase->file = relative_to_study(in, in.text(file, "motion.file"));
  // A built-in study's clip is compiled in beside it (builtin_studies.hpp), so it runs from any directory.
  const BuiltinClip* builtin = nullptr;
  if (in.file_name().rfind("built-in:", 0) == 0) {
    for (const BuiltinClip& clip : builtin_clips())
      if (clip.path == phase->file) builtin = &clip;
    if (builtin == nullptr)
      in.fail(file, "built-in study: no compiled-in clip '" + phase->file + "' (studies/clips/*.csv)");
    phase->file = "built-in:" + phase->file;
  } else if (!names_something(phase->file)) {
    in.fail(file, "motion file '" + phase->file + "' does not exist (paths are relative to the study file)");
  }
  if (node["sg_window"])
    phase->smoother.window_frames = static_cast<int>(in.count(node["sg_window"], "sg_window", 3, 1001));
  if (node["sg_order"])
    phase->smoother.order = static_cast<int>(in.count(node["sg_order"], "sg_order", 2, 6));
  motion::BvhOptions bvh;
  // They shape the fit of a BVH file's angles; with a CSV they would be ignored silently.
  for (const char* key : {"bvh_unit", "bvh_up", "bvh_mapping"})
    if (node[key] && !motion::is_bvh_file_name(phase->file))
      in.fail(node[key], std::string("motion.") + key + " applies to a .bvh motion file; '" + phase->file +
                             "' is not one");
  try {
    if (node["bvh_unit"]) bvh.unit_m = motion::parse_bvh_unit_m(in.text(node["bvh_unit"], "bvh_unit"));
    if (node["bvh_up"]) bvh.up = motion::parse_bvh_up(in.text(node["bvh_up"], "bvh_up"));
  } catch (const std::invalid_argument& e) {
    in.fail(node, e.what());
  }
  if (node["bvh_mapping"])
    bvh.mapping_file = relative_to_study(in, in.text(node["bvh_mapping"], "bvh_mapping"));
  // The motion readers name the motion file and its line; the smoother's limits name the study's entry.
  try {
    phase->clip = builtin != nullptr ? motion::parse_csv_motion(std::string(builtin->text), phase->file)
                                     : motion::load_motion_file(phase->file, bvh);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  try {
    phase->rates = motion::joint_rates(phase->clip, phase->smoother);
  } catch (const std::invalid_argument& e) {
    in.fail(node, "motion '" + phase->file + "': " + e.what());
  }
  if (phase->clip.frame_count() < 2)
    in.fail(file, "motion file '" + phase->file + "' has one frame; a motion phase needs at least two");
  if (const YAML::Node loads = node["loads"]) add_study_loads(in, loads, phase->clip);
  return phase;
}

TaskPhase parse_phase(const YamlInput& in, const YAML::Node& entry) {
  if (!entry.IsMap() || entry.size() != 1)
    in.fail(entry, "task.phases: expected each phase to be a map of one key: hold, motion or rest");
  const std::string kind = entry.begin()->first.as<std::string>();
  const YAML::Node body = entry.begin()->second;
  TaskPhase phase;
  phase.source_location = in.location_of(entry);
  if (kind == "hold") {
    in.require_map(body, "hold", {"duration_s", "state"});
    phase.kind = TaskPhase::Kind::hold;
    phase.duration_s = in.number_in(in.required(body, "duration_s"), "duration_s", 1e-3, kMaxDurationS);
    phase.state = parse_held_state(in, in.required(body, "state"), "hold.state",
                                   "a held posture's torques are static (a moving state is a motion phase)");
  } else if (kind == "motion") {
    phase.kind = TaskPhase::Kind::motion;
    phase.motion = parse_motion_phase(in, body);
    phase.duration_s = phase.motion->clip.time_s.back() - phase.motion->clip.time_s.front();
  } else if (kind == "rest") {
    in.require_map(body, "rest", {"duration_s"});
    phase.kind = TaskPhase::Kind::rest;
    phase.duration_s = in.number_in(in.required(body, "duration_s"), "duration_s", 1e-3, kMaxDurationS);
  } else {
    in.fail(entry, "task.phases: unknown phase '" + kind + "'; expected hold, motion or rest");
  }
  return phase;
}

// task.phases, task.cycle and task.work_rest_target (studies/SCHEMA.md, "Tasks over time").
void parse_phases(const YamlInput& in, const YAML::Node& node, TaskSpec& t) {
  const YAML::Node phases = node["phases"];
  if (node["duration_s"])
    in.fail(node["duration_s"], "task.duration_s is derived from task.phases and task.cycle; remove it");
  if (node["state"])
    in.fail(node["state"], "task.state and task.phases are exclusive: a held posture is a hold phase");
  if (node["schedule"])
    in.fail(node["schedule"], "task.schedule and task.phases are exclusive: write the rest as a rest phase");
  if (!phases.IsSequence() || phases.size() == 0)
    in.fail(phases, "task.phases: expected a non-empty list of phases (hold, motion, rest)");
  // Bounded before the phases are read: each motion phase holds its clip, its rates and its torques.
  if (phases.size() > motion::kMaxTaskPhases)
    in.fail(phases, "task.phases: " + std::to_string(phases.size()) + " phases; a cycle holds at most " +
                        std::to_string(motion::kMaxTaskPhases) + " (docs/input_limits.md)");
  std::size_t motion_frames = 0;
  for (const YAML::Node& entry : phases) {
    t.phases.push_back(parse_phase(in, entry));
    t.cycle_s += t.phases.back().duration_s;
    if (t.phases.back().motion) motion_frames += t.phases.back().motion->clip.frame_count();
    if (motion_frames > motion::kMaxMotionFrames)
      in.fail(entry, "task.phases: with this phase the run would need the clips, rates and torques of " +
                         std::to_string(motion_frames) + " frames (about " +
                         compact(static_cast<double>(motion_frames) * motion::kBytesPerMotionFrame / 1e9) +
                         " GB), beyond the limit of " + std::to_string(motion::kMaxMotionFrames) +
                         " frames in all the motion phases of a cycle; use shorter or fewer clips");
  }
  if (t.cycle_s > kMaxDurationS)
    in.fail(phases, "task.phases last " + compact(t.cycle_s) + " s; expected at most a week");
  t.duration_s = t.cycle_s;
  if (const YAML::Node cycle = node["cycle"]) {
    in.require_map(cycle, "task.cycle", {"repeat", "shift_s"});
    if (static_cast<bool>(cycle["repeat"]) == static_cast<bool>(cycle["shift_s"]))
      in.fail(cycle, "task.cycle: expected exactly one of repeat (a number of cycles) or shift_s");
    if (cycle["repeat"]) {
      t.cycle_repeat = in.count(cycle["repeat"], "cycle.repeat", 1, 100'000'000);
      t.duration_s = t.cycle_s * static_cast<double>(t.cycle_repeat);
      if (t.duration_s > kMaxDurationS)
        in.fail(cycle["repeat"], "task.cycle.repeat: " + compact(t.duration_s) +
                                     " s of task; expected at most a week (604800 s)");
    } else {
      t.shift = true;
      t.duration_s = in.number_in(cycle["shift_s"], "cycle.shift_s", 1e-3, kMaxDurationS);
      t.cycle_repeat = static_cast<std::uint64_t>(std::ceil(t.duration_s / t.cycle_s - 1e-9));
    }
  }
  if (const YAML::Node target = node["work_rest_target"]) {
    in.require_map(target, "task.work_rest_target", {"population_share", "strength_fraction"});
    WorkRestTarget w;
    w.population_share = in.number_in(in.required(target, "population_share"), "population_share", 1e-6, 1.0);
    w.strength_fraction =
        in.number_in(in.required(target, "strength_fraction"), "strength_fraction", 0.0, 1.0);
    w.source_location = in.location_of(target);
    t.work_rest_target = w;
  }
}

TaskSpec parse_task(const YamlInput& in, const YAML::Node& node) {
  in.require_map(node, "task",
                 {"duration_s", "reporting_interval_s", "state", "schedule", "support", "phases", "cycle",
                  "work_rest_target"});
  TaskSpec t;
  if (const YAML::Node support = node["support"]) {
    const std::string name = in.text(support, "task.support");
    if (name != "pelvis" && name != "standing")
      in.fail(support, "expected task.support pelvis or standing, got '" + name + "'");
    t.support = models::parse_body_support(name);
  }
  if (node["phases"]) {
    parse_phases(in, node, t);
    parse_reporting_interval(in, node, t);
    return t;
  }
  for (const char* key : {"cycle", "work_rest_target"})
    if (node[key])
      in.fail(node[key],
              std::string("task.") + key + " applies to a task of phases (task.phases); remove it");
  t.duration_s = in.number_in(in.required(node, "duration_s"), "duration_s", 1e-3, kMaxDurationS);
  parse_reporting_interval(in, node, t);
  // The run evaluates a held posture (the static torque basis, studies/pipeline/static_task_model.hpp).
  t.state = parse_held_state(in, in.required(node, "state"), "task.state",
                             "a study's task is a held posture and its torques are static");
  if (const YAML::Node schedule = node["schedule"]) {
    in.require_map(schedule, "task.schedule", {"work_s", "rest_s"});
    WorkRestSchedule w;
    w.work_s = in.number_in(in.required(schedule, "work_s"), "work_s", 1e-3, t.duration_s);
    w.rest_s = in.number_in(in.required(schedule, "rest_s"), "rest_s", 0.0, kMaxDurationS);
    t.schedule = w;
  }
  return t;
}

}  // namespace

Study parse_study(const std::string& text, const std::string& source) {
  const YamlInput in(source);
  const YAML::Node root = parse_yaml(text, source);
  in.require_map(
      root, "the study",
      {"name", "description", "task", "population", "joints", "grid", "workers", "seed", "validation"});
  Study s;
  s.source = source;
  s.name = in.name(in.required(root, "name"), "name");
  if (root["description"]) s.description = in.text(root["description"], "description");
  s.task = parse_task(in, in.required(root, "task"));
  s.population = parse_population(in, in.required(root, "population"));
  s.joints = parse_joints(in, in.required(root, "joints"), s.population.female_fraction > 0.0);
  check_correlated_actions_sampled(in, root["population"], s.population, s.joints);
  check_age_given(in, root["population"], s.population, s.joints);
  s.grid = parse_grid(in, root["grid"]);
  check_grid_resistances(in, root, s);
  s.workers = in.count(in.required(root, "workers"), "workers", 1, kMaxWorkers);
  s.seed = in.count(in.required(root, "seed"), "seed", 0, std::numeric_limits<std::uint64_t>::max());
  if (root["validation"] && s.task.has_phases())
    in.fail(root["validation"],
            "validation (a 40-worker-style experiment) applies to a held posture, not to "
            "a task of phases; remove it");
  if (root["validation"]) s.validation = parse_validation(in, root["validation"], s.joints);
  s.echo = echo_of(root);
  return s;
}

Study load_study_file(const std::string& path) { return parse_study(read_text_file(path), path); }

}  // namespace ergopop::studies

namespace ergopop::studies {

Study resolve_study(const std::string& file_or_name) {
  std::error_code ignored;  // a symlink loop: the reader says so (motion/regular_file.hpp)
  if (std::filesystem::exists(file_or_name, ignored) || std::filesystem::is_symlink(file_or_name, ignored))
    return load_study_file(file_or_name);
  std::string names;
  for (const BuiltinStudy& builtin : builtin_studies()) {
    if (builtin.name == file_or_name)
      return parse_study(std::string(builtin.yaml), "built-in:" + file_or_name);
    names += (names.empty() ? "" : ", ") + std::string(builtin.name);
  }
  throw InputError(file_or_name + ": no such study file, and not a built-in study (" + names + ")");
}

}  // namespace ergopop::studies
