#include "studies/pipeline/phase_compartment_fatigue.hpp"

#include <stdexcept>
#include <vector>

#include "models/three_compartment_model.hpp"
#include "models/three_compartment_parameters.hpp"
#include "studies/input/input_error.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"

namespace ergopop::studies {

namespace {

// Each joint's law: the 3CC region's parameters for a 3CC joint, none for the others.
std::vector<CompartmentStepLaw> compartment_laws(const Study& study, const PhaseTaskModel& model) {
  std::vector<CompartmentStepLaw> laws(model.joint_count());
  for (std::size_t j = 0; j < model.joint_count(); ++j) {
    const OutcomeJointSpec& spec = study.joints[j];
    if (!is_three_compartment(spec.fatigue_model)) continue;
    const ReportedJoint& reported = model.strengths().joints()[j];
    models::ThreeCompartmentParameters parameters;
    try {
      // The held route's regions (joint_fatigue_evaluator.hpp): the parameters are the region's.
      parameters = models::three_compartment_parameters(
          three_compartment_region_of(model.strengths().groups()[reported.group_slot]));
    } catch (const std::invalid_argument& e) {
      throw InputError(spec.source_location + ": joint '" + spec.label + "': fatigue_model '" +
                       spec.fatigue_model + "': " + e.what());
    }
    const double rest_recovery_per_s =
        parameters.recovery_rate_per_s *
        (spec.fatigue_model == models::ThreeCompartmentModel::kNameWithRestMultiplier
             ? parameters.rest_recovery_multiplier
             : 1.0);
    laws[j] = CompartmentStepLaw(parameters.fatigue_rate_per_s, parameters.recovery_rate_per_s,
                                 rest_recovery_per_s, model.segments(j), model.step_duration_s());
  }
  return laws;
}

}  // namespace

template class PhaseKernel<CompartmentStepLaw>;

bool is_three_compartment(const std::string& fatigue_model) {
  return fatigue_model == models::ThreeCompartmentModel::kName ||
         fatigue_model == models::ThreeCompartmentModel::kNameWithRestMultiplier;
}

PhaseCompartmentFatigueEvaluator::PhaseCompartmentFatigueEvaluator(const Study& study,
                                                                   const PhaseTaskModel& model,
                                                                   std::span<const double> times_s)
    : PhaseKernel<CompartmentStepLaw>(study.task.duration_s, model, times_s, compartment_laws(study, model)) {
}

}  // namespace ergopop::studies
