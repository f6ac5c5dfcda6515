#pragma once
// A population over a task of phases (PopulationEvaluator of OutcomeForm::phases): every worker sampled by
// the one sampler, evaluated over the whole task by studies/pipeline/phase_fatigue.hpp, and aggregated in
// parallel blocks merged in block order (engine/reduce_workers.hpp), so the same study and seed give the
// same summary for any thread count. Nothing is stored per frame; per worker at most one value per joint
// and reporting time (plus two), and only below kExactValueLimit stored values (the rule of
// studies/runs/population_run.hpp, stored_values_fit): beyond it every
// quantile comes from the streaming sketch (engine/quantile_sketch.hpp), so memory does not grow with the
// number of workers nor with the shift's length.
#include <cstdint>

#include "engine/run_options.hpp"
#include "studies/input/study.hpp"
#include "studies/pipeline/population_evaluator.hpp"
#include "studies/runs/population_run.hpp"
#include "studies/runs/shift_summary.hpp"

namespace ergopop::studies {

// `evaluator` must be of OutcomeForm::phases (std::invalid_argument otherwise). `exact_value_limit`: the
// stored values beyond which the sketch serves (tests lower it to compare both routes).
ShiftSummary run_shift_population(const Study& study, const PopulationEvaluator& evaluator,
                                  std::uint64_t workers, const engine::RunOptions& options,
                                  std::uint64_t exact_value_limit = kExactValueLimit);

// The whole run of a study with task.phases: the task model, the evaluator and the population.
ShiftSummary run_shift_study(const Study& study, std::uint64_t workers, const engine::RunOptions& options);

}  // namespace ergopop::studies
