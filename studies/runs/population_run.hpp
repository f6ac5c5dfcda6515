#pragma once
// The Monte Carlo population: every worker through the per-worker pipeline (draws → torques →
// strength → relative load → Ma closed forms), in parallel, reproducibly, into a PopulationSummary.
#include <cstdint>

#include "engine/run_options.hpp"
#include "studies/runs/population_summary.hpp"
#include "studies/pipeline/static_task_model.hpp"
#include "studies/input/study.hpp"

namespace ergopop::studies {

// Beyond this many workers the quantiles come from the streaming sketch (engine/quantile_sketch.hpp)
// rather than from every stored outcome (2 doubles per joint and worker).
inline constexpr std::uint64_t kExactQuantileWorkerLimit = 20'000'000;

PopulationSummary run_population(const Study& study, const StaticTaskModel& model, std::uint64_t workers,
                                 const engine::RunOptions& options);

}  // namespace ergopop::studies
