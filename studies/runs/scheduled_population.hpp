#pragma once
// The Monte Carlo population for a task the paper's closed forms do not cover: a work-rest schedule,
// or a joint whose fatigue_model is not "ma". Same draws as run_population (studies/pipeline/worker_sampler.hpp),
// same relative load per worker (studies/pipeline/worker_outcome.hpp), then each joint's model through
// JointFatigueEvaluator; the same PopulationSummary fields:
//   met_s               endurance under the task's load history (∞: not exhausted within the horizon,
//                       studies/pipeline/task_load_history.hpp). Percentiles over every worker (∞ included);
//                       count, mean, sd, CI, min and max over the workers with a finite endurance, so
//                       `count` says how many were exhausted within the horizon.
//   reduction_at_end    1 − capacity(T) of the workers whose endurance is ≥ T.
//   normalized_strength percentiles of the capacity F_cem(t)/MVC at each reporting time.
//   fraction_exhausted  fraction of workers whose endurance is < t.
// Quantiles are exact (Hyndman-Fan type 7): every worker's endurance and capacities are stored at the
// worker's index, so the result is bitwise the same for any thread count.
#include <cstdint>
#include <span>

#include "engine/run_options.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/runs/population_summary.hpp"
#include "studies/pipeline/static_task_model.hpp"
#include "studies/input/study.hpp"

namespace ergopop::studies {

// Stored outcomes (workers × joints × (reporting times + 1) doubles) beyond which the run is refused
// rather than exhaust memory (1.6 GB).
inline constexpr std::uint64_t kScheduledStoredValueLimit = 200'000'000;

// Throws std::runtime_error (naming the study's file) when the outcomes of `workers` workers would exceed
// kScheduledStoredValueLimit.
void check_scheduled_run_size(const Study& study, const StaticTaskModel& model, std::uint64_t workers);

// Use it when needs_general_fatigue_path(study) (studies/pipeline/joint_fatigue_evaluator.hpp).
// Throws std::invalid_argument for a joint whose model has no parameters for its muscle group, and
// std::runtime_error when the outcomes would exceed kScheduledStoredValueLimit.
PopulationSummary run_scheduled_population(const Study& study, const StaticTaskModel& model,
                                           std::uint64_t workers, const engine::RunOptions& options);
// The same with the joints' evaluators already built (make_joint_fatigue_evaluators(study, model)).
PopulationSummary run_scheduled_population(const Study& study, const StaticTaskModel& model,
                                           std::span<const JointFatigueEvaluator> evaluators,
                                           std::uint64_t workers, const engine::RunOptions& options);

}  // namespace ergopop::studies
