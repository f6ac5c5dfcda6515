#pragma once
// One reported joint's fatigue outcome under the study's task, for any model of the registry
// (models/fatigue_model_registry.hpp): given a worker's relative load f and fatigue resistance m, the
// endurance over the task's load history (studies/pipeline/task_load_history.hpp) and the capacity
// F_cem(t)/MVC at the reporting times. Used when a study has a work-rest schedule or a joint's
// fatigue_model is not "ma" (the paper's sustained Ma case keeps its closed forms, worker_outcome.hpp).
//
// How each model is evaluated:
//   "ma", "ma_recovery"   their closed forms per segment, the model built on the stack for the worker's m
//                         (no allocation): exact.
//   "three_compartment", "three_compartment_r"
//                         the 3CC's F, R, r belong to the joint region, not to the worker, so the outcome
//                         depends on f alone: it is integrated (CVODE) once per study at kTableLoads loads
//                         evenly spaced on [0, kTableMaxLoad], and interpolated linearly in f: the capacity,
//                         and the time to exhaustion within the work phase where it happens. Under a schedule
//                         the endurance jumps where exhaustion moves from one work phase to an earlier one
//                         (the rest between them recovers the muscle), so wherever two neighbouring loads
//                         exhaust in different phases (or one never), loads are added between them by
//                         bisection until they are kPhaseResolution apart; a load inside such a last gap
//                         takes the outcome of its upper end (the earlier exhaustion). Loads f ≥ 1 cannot be
//                         held (endurance 0); loads in [kTableMaxLoad, ∞) take the capacity, and below 1 the
//                         endurance, of f = kTableMaxLoad. The interpolation error is bounded by
//                         tests/studies/joint_fatigue_evaluator_test.cpp against direct integration.
// Region of a muscle group for the 3CC (Frey-Law et al. 2012's regions): shoulder → shoulder,
// elbow → elbow, hip/back → trunk (documented choice: the paper's hip/back group loads the trunk
// extensors); "general" has no region and is an error.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "models/fatigue_model.hpp"
#include "models/fatigue_resistance.hpp"
#include "models/ma_recovery_model.hpp"
#include "models/three_compartment_parameters.hpp"
#include "studies/input/study.hpp"
#include "studies/pipeline/static_task_model.hpp"

namespace ergopop::studies {

// Loads at which the 3CC outcome is tabulated, f_k = kTableMaxLoad·k/(kTableLoads − 1).
inline constexpr std::size_t kTableLoads = 257;
// Width in f below which a gap between two loads exhausting in different work phases is not split.
inline constexpr double kPhaseResolution = 1e-5;
// Highest tabulated load. Documented choice: CVODE fails (CV_ILL_INPUT) on the 3CC for some loads above
// 0.994 (models/three_compartment_model.cpp, reported); a load of 0.99 is exhausted within a second
// (tests/studies/joint_fatigue_evaluator_test.cpp), so the loads above it share its outcome.
inline constexpr double kTableMaxLoad = 0.99;

// True when the study needs the evaluator: a schedule, or a joint whose model is not "ma".
[[nodiscard]] bool needs_general_fatigue_path(const Study& study);

// The 3CC region of a muscle group (see above). Throws std::invalid_argument for "general".
[[nodiscard]] models::ThreeCompartmentRegion three_compartment_region_of(models::MuscleGroup group);

class JointFatigueEvaluator {
 public:
  // Built once per study and joint (it allocates; for the 3CC it integrates the table). `times_s`: the
  // reporting times, ascending, within the task. Throws std::invalid_argument for an unknown model name or a
  // muscle group the model has no parameters for; the message starts with `context` (file and joint).
  // `recovery_rate_per_min`: R of "ma_recovery" (min⁻¹); other models ignore it.
  JointFatigueEvaluator(const std::string& context, const std::string& model_name, models::MuscleGroup group,
                        const TaskSpec& task, std::span<const double> times_s,
                        double recovery_rate_per_min = models::kMaRecoveryRatePerMin);

  [[nodiscard]] const std::string& model_name() const { return model_name_; }
  // False for the 3CC, whose F and R belong to the joint's region: its outcome ignores the worker's m.
  [[nodiscard]] bool depends_on_resistance() const { return kind_ != Kind::tabulated; }
  // Segments of the scratch history evaluate() needs.
  [[nodiscard]] std::size_t history_size() const { return unit_history_.size(); }
  [[nodiscard]] std::size_t time_count() const { return times_s_.size(); }
  [[nodiscard]] double horizon_s() const { return horizon_s_; }

  // Endurance in seconds (models::kNeverExhausted if beyond the horizon; 0 when f ≥ 1) and the capacity at
  // each reporting time into capacity_out (size time_count()). `scratch` (size history_size()) is the
  // caller's, one per thread. Allocation-free. Throws std::invalid_argument for m ≤ 0 or f NaN or negative.
  double evaluate(double relative_load, double fatigue_resistance_min, std::span<models::LoadSegment> scratch,
                  std::span<double> capacity_out) const;

 private:
  enum class Kind { ma, ma_recovery, tabulated };
  void build_table(const models::ThreeCompartmentParameters& parameters);
  [[nodiscard]] double evaluate_tabulated(double relative_load, std::span<double> capacity_out) const;
  struct TableNode {
    double load = 0.0;
    double phase = 0.0;     // index of the work phase where exhaustion happens; ∞ if never
    double within_s = 0.0;  // time from that phase's start to exhaustion
  };
  // "ma_recovery" under a schedule: true when the settled cycle stays above the load (closed form), which
  // spares walking every segment of the horizon for the many workers who never fail.
  [[nodiscard]] bool never_exhausted_by_cycles(double relative_load, double fatigue_resistance_min) const;
  // Leading segments that cover the last reporting time: all the capacity needs.
  std::size_t capacity_segments_ = 0;
  [[nodiscard]] TableNode table_node(double relative_load, std::span<double> capacity_out) const;

  std::string model_name_;
  Kind kind_ = Kind::ma;
  double horizon_s_ = 0.0;
  double work_s_ = models::kNeverExhausted;  // the schedule's work phase; ∞ for a sustained hold
  double rest_s_ = 0.0;
  double recovery_rate_per_min_ = models::kMaRecoveryRatePerMin;
  std::vector<models::LoadSegment> unit_history_;
  std::vector<double> times_s_;
  // Tabulated models: the nodes by ascending load and their capacities, [node · time_count() + t].
  models::ThreeCompartmentParameters three_compartment_;
  std::vector<TableNode> table_;
  std::vector<double> table_capacity_;
};

// One evaluator per reported joint of the study, in the order of model.joints(), at the reporting times
// (studies/input/reporting_times.hpp). Built once per run and shared by the percentile grid and
// the population, so the 3CC table is integrated once.
[[nodiscard]] std::vector<JointFatigueEvaluator> make_joint_fatigue_evaluators(const Study& study,
                                                                               const StaticTaskModel& model);

}  // namespace ergopop::studies
