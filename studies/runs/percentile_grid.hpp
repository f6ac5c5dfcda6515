#pragma once
// The paper's percentile tables for the study's reference worker: strength columns S + kσ,
// fatigue-resistance rows m̄ + jσ_m (tables "Maximum endurance time of shoulder and elbow joints",
// "Normalized shoulder joint strength", "Normalized torque strength reduction"), evaluated with
// the Ma model's closed forms (eq. 2-3) from the same torques and strengths as the population. Under a
// work-rest schedule or a joint's fatigue_model other than "ma", the same cells come from that model
// (studies/pipeline/joint_fatigue_evaluator.hpp): MET is the endurance under the schedule (∞ when not
// exhausted within the horizon), the reduction at T includes the recovery, HS(t)/HS_max is the model's
// capacity.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "models/human_status.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/input/study.hpp"
#include "studies/pipeline/static_task_model.hpp"

namespace ergopop::studies {

struct JointGrid {
  std::string label;
  std::vector<double> relative_load;             // per strength column, f = |τ| / (S + kσ)
  std::vector<double> strength_nm;               // per strength column
  std::vector<double> met_resistance_min;        // per MET row, m̄ + jσ_m
  std::vector<std::vector<double>> met_s;        // [row][column], seconds
  std::vector<double> reduction_resistance_min;  // per reduction row
  // 1 − F_cem(T)/MVC at the task's end; empty where the worker cannot sustain the task (MET < T).
  std::vector<std::vector<std::optional<double>>> reduction_at_end;
  // The same reduction had the load been held to T regardless (the paper prints some such cells).
  std::vector<std::vector<double>> reduction_if_held;
  std::vector<std::vector<double>> reduction_met_s;  // MET of each reduction cell, seconds
  // HS(t)/HS_max of the mean worker (m̄, S) at each reporting time.
  std::vector<double> normalized_strength;
  double mean_strength_nm = 0.0;  // S, the mean worker's HS_max at this joint
  // False when the joint's fatigue model ignores the fatigue resistance m (the 3CC): every row is the same.
  bool depends_on_resistance = true;
};

struct PercentileGrid {
  std::vector<double> strength_sigmas;
  std::vector<double> met_resistance_sigmas;
  std::vector<double> reduction_resistance_sigmas;
  std::vector<double> time_s;  // reporting times 0, Δ, 2Δ, …, T
  double duration_s = 0.0;
  std::vector<JointGrid> joints;
};

class JointFatigueEvaluator;  // studies/pipeline/joint_fatigue_evaluator.hpp

// Throws std::invalid_argument when a grid row's fatigue resistance m̄ + jσ_m is not > 0.
PercentileGrid build_percentile_grid(const Study& study, const StaticTaskModel& model);
// The same with the joints' evaluators already built (make_joint_fatigue_evaluators); they are used when
// needs_general_fatigue_path(study), and may be empty otherwise.
PercentileGrid build_percentile_grid(const Study& study, const StaticTaskModel& model,
                                     std::span<const JointFatigueEvaluator> evaluators);

// The mean worker's human status HS(t) (paper, section "Human status") over the reporting times,
// one strength per reported joint, for the paper's three measures.
models::HumanStatusHistory mean_worker_status(const PercentileGrid& grid);

}  // namespace ergopop::studies
