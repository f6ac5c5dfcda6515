#pragma once
// The Monte Carlo population of a held posture (a task of phases has its own driver,
// studies/runs/shift_run.hpp, sharing the JointTally, the capacity sketch and the exact-or-sketch rule
// below): it samples every worker (studies/pipeline/worker_sampler.hpp), hands it to the study's
// PopulationEvaluator (studies/pipeline/population_evaluator.hpp: the Ma closed form eight workers at a time,
// or a load history per worker), and aggregates in three steps:
//   accumulate  in parallel blocks of workers (engine/reduce_workers.hpp): per joint a JointTally
//               (studies/runs/joint_tally.hpp) and every worker's outcome stored at the worker's own index
//               (or, beyond kExactQuantileWorkerLimit closed-form workers or kExactValueLimit
//               load-history values, streaming sketches merged in block order, so that memory no longer
//               grows with the number of workers);
//   select      the order statistics of every reported percentile, all joints and columns in parallel
//               (engine/type7_quantiles.hpp);
//   assemble    the PopulationSummary.
// Each step's result depends on the workers only, never on which thread did what: the same study and seed
// give bitwise the same summary for any thread count. What the summary's fields mean for each outcome
// form is in studies/pipeline/population_evaluator.hpp and studies/SCHEMA.md.
#include <cstdint>

#include "engine/run_options.hpp"
#include "studies/input/study.hpp"
#include "studies/pipeline/population_evaluator.hpp"
#include "studies/pipeline/static_task_model.hpp"
#include "studies/runs/population_summary.hpp"

namespace ergopop::studies {

// Beyond this many closed-form workers the quantiles come from the streaming sketch
// (engine/quantile_sketch.hpp) rather than from every stored outcome (2 doubles per joint and worker).
inline constexpr std::uint64_t kExactQuantileWorkerLimit = 20'000'000;

// Stored outcomes up to which the quantiles of a load history or of a task of phases are exact (doubles,
// 400 MB): workers × joints × the values each worker stores per joint (a load history its endurance and its
// capacity at each reporting time; a task of phases also its cycle of exhaustion,
// studies/runs/shift_run.hpp). Beyond, per joint, a sketch of each of those columns. drilling_work_rest (2
// joints, 7 reporting times) stays exact up to 3 125 000 workers; every shipped and golden case is far below
// it.
inline constexpr std::uint64_t kExactValueLimit = 50'000'000;

// The one exact-or-sketch rule of the stored routes: `workers` workers of `values_per_worker` stored values
// each fit under `exact_value_limit`.
[[nodiscard]] constexpr bool stored_values_fit(std::uint64_t workers, std::uint64_t values_per_worker,
                                               std::uint64_t exact_value_limit) {
  return workers <= exact_value_limit / (values_per_worker > 0 ? values_per_worker : 1);
}

// Whether a run keeps every worker's outcome (exact quantiles, figure histograms) rather than sketches;
// `form` decay_rate or sampled_capacity (a task of phases applies stored_values_fit to its own columns,
// studies/runs/shift_run.hpp).
[[nodiscard]] bool population_run_is_exact(OutcomeForm form, std::uint64_t workers, std::size_t joints,
                                           std::size_t reporting_times,
                                           std::uint64_t load_history_exact_values = kExactValueLimit);

// `figure_histograms`: also fill JointPopulation's histograms (exact mode only; see run_study.hpp).
// `load_history_exact_values`: the stored values beyond which a load history streams (tests lower it to
// compare both routes).
PopulationSummary run_population(const Study& study, const PopulationEvaluator& evaluator,
                                 std::uint64_t workers, const engine::RunOptions& options,
                                 bool figure_histograms = false,
                                 std::uint64_t load_history_exact_values = kExactValueLimit);

// The same with the evaluator the study calls for: the closed form for a held posture under the Ma model,
// else the load histories of make_joint_fatigue_evaluators (studies/pipeline/joint_fatigue_evaluator.hpp).
PopulationSummary run_population(const Study& study, const StaticTaskModel& model, std::uint64_t workers,
                                 const engine::RunOptions& options);

}  // namespace ergopop::studies
