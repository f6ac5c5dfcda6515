#pragma once
// One worker's fatigue at one joint over a whole task of phases (studies/pipeline/phase_task_model.hpp),
// under "ma" or "ma_recovery": the cycle kernel (studies/pipeline/phase_kernel.hpp) with Ma's step law
// (studies/pipeline/ma_step_law.hpp). One pass over the cycle gives its affine map c ↦ A·c + B, its critical
// capacity and the map to every reporting offset; the exhausted cycle follows in closed form
// (models::first_exhausted_cycle), one exact pass inside it finds the time (τ* = 60·m·ln(c₀/f)/f in the
// exhausting step), and every reported capacity is read off the maps (studies/pipeline/cycle_reporting.hpp).
// How: docs/phase_kernel.md.
#include <span>

#include "studies/input/study.hpp"
#include "studies/pipeline/ma_step_law.hpp"
#include "studies/pipeline/phase_kernel.hpp"
#include "studies/pipeline/phase_step_strength.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

extern template class PhaseKernel<MaStepLaw>;

class PhaseFatigueEvaluator : public PhaseKernel<MaStepLaw> {
 public:
  // `times_s`: the reporting times (studies/input/reporting_times.hpp). `model` must outlive this.
  PhaseFatigueEvaluator(const Study& study, const PhaseTaskModel& model, std::span<const double> times_s);

  // Joint j of a worker drawn by the sampler (PhaseKernel::evaluate).
  using PhaseKernel<MaStepLaw>::evaluate;

  // The same for a worker of strength `strength_nm`, fatigue resistance `resistance_min` and body factors
  // `body` (phase_task_model.hpp, body_factors): the route the tests hold against the expanded history.
  ShiftOutcome evaluate(std::size_t j, const TorqueCoefficients& body, double strength_nm,
                        double resistance_min, std::span<CycleProbe> probes,
                        std::span<double> capacity_out) const noexcept {
    return evaluate_body(j, body, strength_nm, MaStepLaw::worker(resistance_min), probes, capacity_out);
  }

  // The same for a worker whose strength changes with the step (an anderson_2007 joint,
  // PhaseTaskModel::step_strength): the route the tests hold against the expanded history.
  ShiftOutcome evaluate(std::size_t j, const TorqueCoefficients& body, const WorkerStepStrength& strength,
                        double resistance_min, std::span<CycleProbe> probes,
                        std::span<double> capacity_out) const noexcept {
    return evaluate_body(j, body, strength, MaStepLaw::worker(resistance_min), probes, capacity_out);
  }

  // The relative load f = |τ|/S of `worker` at joint j in loaded step `step`, as the kernel computes it (∞
  // when the strength is not positive).
  [[nodiscard]] double relative_load(std::size_t j, std::size_t step,
                                     const WorkerDraws& worker) const noexcept;
};

}  // namespace ergopop::studies
