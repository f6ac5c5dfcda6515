#pragma once
// What a population over a task of phases is evaluated with, built once per study and shared by every run
// of it (a work–rest search extends it by each rest it tries): the task model
// (studies/pipeline/phase_task_model.hpp), the reporting times, the cycle kernel under both step laws (Ma's,
// studies/pipeline/phase_fatigue.hpp, and the 3CC's, studies/pipeline/phase_compartment_fatigue.hpp) and the
// PopulationEvaluator that picks one per joint. The members refer to one another: not copyable nor movable.
#include <vector>

#include "studies/input/reporting_times.hpp"
#include "studies/input/study.hpp"
#include "studies/pipeline/phase_compartment_fatigue.hpp"
#include "studies/pipeline/phase_fatigue.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/population_evaluator.hpp"

namespace ergopop::studies {

struct PhaseTaskEvaluators {
  // Throws InputError for what a task of phases cannot run (phase_task_model.hpp,
  // phase_compartment_fatigue.hpp).
  explicit PhaseTaskEvaluators(const Study& study)
      : model(study),
        times(reporting_times(study.task)),
        ma(study, model, times),
        compartment(study, model, times),
        population(ma, compartment) {}
  // The same for `rested`, the study of `prepared` with a rest of rest_s > 0 appended to its cycle
  // (studies/runs/work_rest_search.hpp): the task model extends prepared's instead of being rebuilt.
  PhaseTaskEvaluators(const Study& rested, const PhaseTaskModel& prepared, double rest_s)
      : model(prepared, rested, rest_s),
        times(reporting_times(rested.task)),
        ma(rested, model, times),
        compartment(rested, model, times),
        population(ma, compartment) {}
  PhaseTaskEvaluators(const PhaseTaskEvaluators&) = delete;
  PhaseTaskEvaluators& operator=(const PhaseTaskEvaluators&) = delete;

  const PhaseTaskModel model;
  const std::vector<double> times;
  const PhaseFatigueEvaluator ma;
  const PhaseCompartmentFatigueEvaluator compartment;
  const PopulationEvaluator population;
};

}  // namespace ergopop::studies
