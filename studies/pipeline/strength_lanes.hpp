#pragma once
// The strength policies the cycle kernel of a task of phases is templated over
// (studies/pipeline/phase_kernel.hpp, whatever its step law):
// the relative load f = |τ|/S of a worker at a step, with one strength per worker (calibrated, harbo_2012,
// harbo_2012_angle folded into the terms: f = |τ|·(1/S)), or for anderson_2007 the worker's strength Sₖ at
// that step's angle and rate (studies/pipeline/phase_step_strength.hpp, f = ∞ where Sₖ ≤ 0). Shared so that
// every law reads a worker's strength the same way and the single-strength route keeps its arithmetic.
//
// `Strength` (one worker): relative_load(|τ|, step). `Lanes` (L workers at once): relative_load(l, |τ|,
// step), has_strength(l) (false: the worker has no strength at all, the first load cannot be held) and
// lane(l), lane l's one-worker policy.
#include <array>
#include <cstddef>

#include "models/joint_strength.hpp"
#include "studies/pipeline/phase_step_strength.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

// One strength per worker: f = |τ|·(1/S).
struct SingleStrength {
  double inv_strength_nm = 0.0;
  [[nodiscard]] double relative_load(double torque_abs_nm, std::size_t /*step*/) const noexcept {
    return torque_abs_nm * inv_strength_nm;
  }
};

template <std::size_t L>
struct SingleStrengthLanes {
  std::array<double, L> inv_strength_nm{};
  std::array<bool, L> strong{};  // a lane without strength runs with f = 0, unused
  [[nodiscard]] double relative_load(std::size_t l, double torque_abs_nm,
                                     std::size_t /*step*/) const noexcept {
    return torque_abs_nm * inv_strength_nm[l];
  }
  [[nodiscard]] bool has_strength(std::size_t l) const noexcept { return strong[l]; }
  [[nodiscard]] SingleStrength lane(std::size_t l) const noexcept { return {inv_strength_nm[l]}; }
};

// anderson_2007: each lane's strength at every step (a non-positive one is f = ∞ at that step, not "no
// strength": the worker may hold the steps before it).
template <std::size_t L>
struct StepStrengthLanes {
  std::array<WorkerStepStrength, L> worker{};
  [[nodiscard]] double relative_load(std::size_t l, double torque_abs_nm, std::size_t step) const noexcept {
    return worker[l].relative_load(torque_abs_nm, step);
  }
  [[nodiscard]] bool has_strength(std::size_t /*l*/) const noexcept { return true; }
  [[nodiscard]] const WorkerStepStrength& lane(std::size_t l) const noexcept { return worker[l]; }
};

// One worker's strength as the lanes of a one-lane pass (studies/pipeline/phase_kernel.hpp), the arithmetic
// of a batch's lanes.
[[nodiscard]] inline SingleStrengthLanes<1> one_lane(const SingleStrength& strength) noexcept {
  return {{strength.inv_strength_nm}, {true}};
}
[[nodiscard]] inline StepStrengthLanes<1> one_lane(const WorkerStepStrength& strength) noexcept {
  return {{strength}};
}

// The strength of `worker` for joint `joint` of a study: one value (N·m) at the worker's percentile.
[[nodiscard]] inline double worker_strength_nm(const ReportedJoint& joint,
                                               const WorkerDraws& worker) noexcept {
  return models::strength_at_percentile(
      joint.worker_strength(worker.sex, worker.age_years, worker.stature_m, worker.mass_kg),
      worker.strength_z[joint.action_slot]);
}

// The strength of `worker` at every step for an anderson_2007 joint, from the joint's `table`.
[[nodiscard]] inline WorkerStepStrength worker_step_strength(const StepStrengthTable& table,
                                                             const ReportedJoint& joint,
                                                             const WorkerDraws& worker) noexcept {
  return table.worker(joint.published_law[static_cast<std::size_t>(models::sex_index(worker.sex))],
                      worker.sex, worker.age_years, worker.stature_m, worker.mass_kg,
                      worker.strength_z[joint.action_slot]);
}

// The eight lanes of `batch` for a joint of one strength per worker.
[[nodiscard]] inline SingleStrengthLanes<kWorkerBatch> single_strength_lanes(
    const ReportedJoint& joint, const WorkerBatch& batch) noexcept {
  const DoubleLanes& z = batch.strength_z[joint.action_slot];
  SingleStrengthLanes<kWorkerBatch> strength;
  for (std::size_t l = 0; l < kWorkerBatch; ++l) {
    const double strength_nm = models::strength_at_percentile(
        joint.worker_strength(batch.sex[l], batch.age_years[l], batch.stature_m[l], batch.mass_kg[l]), z[l]);
    strength.strong[l] = strength_nm > 0.0;
    strength.inv_strength_nm[l] = strength.strong[l] ? 1.0 / strength_nm : 0.0;
  }
  return strength;
}

// The eight lanes of `batch` for an anderson_2007 joint, from the joint's `table`.
[[nodiscard]] inline StepStrengthLanes<kWorkerBatch> step_strength_lanes(const StepStrengthTable& table,
                                                                         const ReportedJoint& joint,
                                                                         const WorkerBatch& batch) noexcept {
  const DoubleLanes& z = batch.strength_z[joint.action_slot];
  StepStrengthLanes<kWorkerBatch> strength;
  for (std::size_t l = 0; l < kWorkerBatch; ++l)
    strength.worker[l] =
        table.worker(joint.published_law[static_cast<std::size_t>(models::sex_index(batch.sex[l]))],
                     batch.sex[l], batch.age_years[l], batch.stature_m[l], batch.mass_kg[l], z[l]);
  return strength;
}

// Calls `evaluate(lanes)` with the eight lanes of `batch` at joint `joint` of `model`: a strength per step
// for an anderson_2007 joint (`table`, PhaseTaskModel::step_strength), else one strength per worker; what
// the kernel's evaluate_batch dispatches on.
template <class Evaluate>
void with_strength_lanes(const StepStrengthTable* table, const ReportedJoint& joint, const WorkerBatch& batch,
                         Evaluate&& evaluate) {
  if (table)
    evaluate(step_strength_lanes(*table, joint, batch));
  else
    evaluate(single_strength_lanes(joint, batch));
}

}  // namespace ergopop::studies
