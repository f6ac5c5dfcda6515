#include "studies/pipeline/phase_fatigue.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "studies/pipeline/strength_lanes.hpp"

namespace ergopop::studies {

namespace {

std::vector<MaStepLaw> ma_laws(const PhaseTaskModel& model) {
  std::vector<MaStepLaw> laws;
  laws.reserve(model.joint_count());
  for (std::size_t j = 0; j < model.joint_count(); ++j) laws.emplace_back(model.recovery_rate_per_min(j));
  return laws;
}

}  // namespace

template class PhaseKernel<MaStepLaw>;

PhaseFatigueEvaluator::PhaseFatigueEvaluator(const Study& study, const PhaseTaskModel& model,
                                             std::span<const double> times_s)
    : PhaseKernel<MaStepLaw>(study.task.duration_s, model, times_s, ma_laws(model)) {}

double PhaseFatigueEvaluator::relative_load(std::size_t j, std::size_t step,
                                            const WorkerDraws& worker) const noexcept {
  const ReportedJoint& joint = model_->strengths().joints()[j];
  const double torque_abs_nm = std::abs(
      step_torque_nm<1>(*model_, j, step, one_lane(body_factors(worker.stature_m, worker.mass_kg)), 0));
  if (const StepStrengthTable* table = model_->step_strength(j))
    return worker_step_strength(*table, joint, worker).relative_load(torque_abs_nm, step);
  const double strength_nm = worker_strength_nm(joint, worker);
  return strength_nm > 0.0 ? torque_abs_nm / strength_nm : std::numeric_limits<double>::infinity();
}

}  // namespace ergopop::studies
