#pragma once
// One worker's fatigue at one joint over a whole task of phases (studies/pipeline/phase_task_model.hpp)
// under "three_compartment" or "three_compartment_r" (models/three_compartment_model.hpp), without expanding
// the shift and without integrating the 3CC per worker: the cycle kernel (studies/pipeline/phase_kernel.hpp)
// with the 3CC's ideal-gain reduction as its step law (studies/pipeline/compartment_step_law.hpp). The
// reduction, its proof and its error against the full model: docs/phase_kernel.md.
#include <span>
#include <string>

#include "studies/input/study.hpp"
#include "studies/pipeline/compartment_step_law.hpp"
#include "studies/pipeline/phase_kernel.hpp"
#include "studies/pipeline/phase_step_strength.hpp"
#include "studies/pipeline/phase_task_model.hpp"

namespace ergopop::studies {

// Whether `fatigue_model` is one this evaluator runs ("three_compartment", "three_compartment_r").
[[nodiscard]] bool is_three_compartment(const std::string& fatigue_model);

extern template class PhaseKernel<CompartmentStepLaw>;

class PhaseCompartmentFatigueEvaluator : public PhaseKernel<CompartmentStepLaw> {
 public:
  // For the joints of `study` whose fatigue model is a 3CC (the others are left to PhaseFatigueEvaluator and
  // must not be evaluated here). Throws InputError naming the joint when its muscle group has no 3CC region.
  // `model` must outlive this.
  PhaseCompartmentFatigueEvaluator(const Study& study, const PhaseTaskModel& model,
                                   std::span<const double> times_s);

  // Joint j runs under a 3CC here.
  [[nodiscard]] bool evaluates(std::size_t j) const { return laws_[j].defined(); }

  // Joint j of a worker drawn by the sampler (PhaseKernel::evaluate).
  using PhaseKernel<CompartmentStepLaw>::evaluate;
  // The same for a worker of strength `strength_nm` and body factors `body` (phase_task_model.hpp).
  ShiftOutcome evaluate(std::size_t j, const TorqueCoefficients& body, double strength_nm,
                        std::span<CycleProbe> probes, std::span<double> capacity_out) const noexcept {
    return evaluate_body(j, body, strength_nm, {}, probes, capacity_out);
  }
  // The same for a worker whose strength changes with the step (an anderson_2007 joint,
  // PhaseTaskModel::step_strength).
  ShiftOutcome evaluate(std::size_t j, const TorqueCoefficients& body, const WorkerStepStrength& strength,
                        std::span<CycleProbe> probes, std::span<double> capacity_out) const noexcept {
    return evaluate_body(j, body, strength, {}, probes, capacity_out);
  }
};

}  // namespace ergopop::studies
