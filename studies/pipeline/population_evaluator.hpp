#pragma once
// How the population runs evaluate one worker at each reported joint of a study: the seam where a kind of
// task plugs into the population driver (studies/runs/population_run.hpp), which samples the workers, hands
// them here and aggregates what comes back.
// Three outcome forms:
//
//   closed form (OutcomeForm::decay_rate) — the posture held without pause under the Ma model, the paper's
//       case: an outcome is the endurance MET and the decay rate f/m, HS(t)/HS_max = exp(−rate·t)
//       (studies/pipeline/worker_outcome.hpp). Evaluated eight workers at a time (evaluate_batch); the
//       driver stores two numbers per worker and joint and derives every HS(t) percentile from the rate.
//       Endurance moments cover every worker.
//   load history (OutcomeForm::sampled_capacity) — a work–rest schedule, or any joint whose fatigue model
//       is not "ma" (ma_recovery, the three-compartment table): one worker at a time through the joint's
//       JointFatigueEvaluator (evaluate_worker), which gives the endurance over the task's load history
//       (∞ when not exhausted within its horizon) and the capacity at each reporting time. Endurance
//       moments cover the workers exhausted within the horizon.
//
//   phases (OutcomeForm::phases) — a task of phases (holds, motions, rests, repeated over a shift): eight
//       workers at a time through each joint's kernel, studies/pipeline/phase_fatigue.hpp under "ma" and
//       "ma_recovery", studies/pipeline/phase_compartment_fatigue.hpp under the three-compartment models,
//       which give the endurance, the cycle of exhaustion and the capacity at each reporting time
//       (kExhaustedCapacity once exhausted); the driver stores or streams them into a ShiftSummary.
//       studies/pipeline/phase_task_evaluators.hpp builds the set once per study.
//
// The three forms share the one driver, each with its own columns and summary.
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/pipeline/phase_compartment_fatigue.hpp"
#include "studies/pipeline/phase_fatigue.hpp"
#include "studies/pipeline/static_task_model.hpp"
#include "studies/pipeline/worker_outcome.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

enum class OutcomeForm { decay_rate, sampled_capacity, phases };

class PopulationEvaluator {
 public:
  // The held posture under the Ma model's closed forms. `model` must outlive the evaluator.
  explicit PopulationEvaluator(const StaticTaskModel& model)
      : model_(&model), form_(OutcomeForm::decay_rate) {}
  // The load histories of `histories`, one per joint of `model`, in its order (both must outlive the
  // evaluator). Throws std::invalid_argument when the counts differ.
  PopulationEvaluator(const StaticTaskModel& model, std::span<const JointFatigueEvaluator> histories);
  // A task of phases: each joint under `compartment` when that kernel evaluates it (a three-compartment
  // model), else under `phases` (both must outlive the evaluator and share the task model).
  PopulationEvaluator(const PhaseFatigueEvaluator& phases,
                      const PhaseCompartmentFatigueEvaluator& compartment)
      : model_(&phases.model().strengths()),
        form_(OutcomeForm::phases),
        phases_(&phases),
        compartment_(&compartment) {}

  [[nodiscard]] OutcomeForm form() const noexcept { return form_; }
  [[nodiscard]] const StaticTaskModel& model() const noexcept { return *model_; }
  [[nodiscard]] std::size_t joint_count() const noexcept { return model_->joints().size(); }
  // Scratch sizes of studies/pipeline/population_workspace.hpp (0 for the closed form).
  [[nodiscard]] std::size_t history_size() const noexcept;
  [[nodiscard]] std::size_t time_count() const noexcept;
  // Phases: the evaluator (nullptr for the other forms).
  [[nodiscard]] const PhaseFatigueEvaluator* phases() const noexcept { return phases_; }

  // Phases, eight workers at a time (PhaseFatigueEvaluator::evaluate_batch or
  // PhaseCompartmentFatigueEvaluator::evaluate_batch, by joint j's fatigue model). Allocation-free.
  void evaluate_shift_batch(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                            std::span<CycleProbe> probes, std::span<double> capacity_out,
                            std::span<ShiftOutcome> out, std::span<std::uint64_t> capable_per_step = {},
                            std::span<PreparedCycle> prepared_out = {}) const noexcept {
    if (compartment_->evaluates(j))
      compartment_->evaluate_batch(j, batch, lanes, probes, capacity_out, out, capable_per_step,
                                   prepared_out);
    else
      phases_->evaluate_batch(j, batch, lanes, probes, capacity_out, out, capable_per_step, prepared_out);
  }

  // Phases, the work–rest search's route (PhaseKernel::evaluate_batch_after_rest), by joint j's fatigue
  // model. Allocation-free.
  void evaluate_shift_batch_after_rest(std::size_t j, const WorkerBatch& batch, std::size_t lanes,
                                       std::span<const PreparedCycle> prepared, std::span<CycleProbe> probes,
                                       std::span<double> capacity_out,
                                       std::span<ShiftOutcome> out) const noexcept {
    if (compartment_->evaluates(j))
      compartment_->evaluate_batch_after_rest(j, batch, lanes, prepared, probes, capacity_out, out);
    else
      phases_->evaluate_batch_after_rest(j, batch, lanes, prepared, probes, capacity_out, out);
  }

  // Closed form: joint j's endurance and decay rate for the eight workers of `batch`. Allocation-free.
  void evaluate_batch(std::size_t j, const WorkerBatch& batch, JointOutcomeLanes& out) const noexcept {
    evaluate_joint_lanes(model_->joints()[j], batch, out);
  }

  // Load history: joint j's endurance (s) for `worker`, its capacity F_cem(t)/MVC at each reporting time
  // into capacity_out (size time_count()); `history` is the caller's scratch (size ≥ history_size()).
  // Allocation-free.
  [[nodiscard]] double evaluate_worker(std::size_t j, const WorkerDraws& worker,
                                       std::span<models::LoadSegment> history,
                                       std::span<double> capacity_out) const {
    const ReportedJoint& joint = model_->joints()[j];
    const JointFatigueEvaluator& e = histories_[j];
    return e.evaluate(relative_load(joint, worker), worker.resistance_min[joint.group_slot],
                      history.first(e.history_size()), capacity_out);
  }

 private:
  const StaticTaskModel* model_;
  OutcomeForm form_;
  std::span<const JointFatigueEvaluator> histories_;
  const PhaseFatigueEvaluator* phases_ = nullptr;
  const PhaseCompartmentFatigueEvaluator* compartment_ = nullptr;
};

}  // namespace ergopop::studies
