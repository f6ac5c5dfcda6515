#pragma once
// The held closed form (Ma, the posture held; OutcomeForm::decay_rate), a task model of the population run
// (studies/runs/population_run.hpp): eight workers at a time, per joint MET and the decay rate
// (studies/pipeline/worker_outcome.hpp), assembled into a PopulationSummary with HS(t) by
// held_capacity_percentiles' counting sort. Its columns per joint in the outcome store
// (studies/runs/outcome_store.hpp):
//   exact     met_s, and the decay rate signed by whether the worker sustains the task (+rate if MET ≥ T,
//             −rate otherwise; a non-sustaining rate is > 0, so the sign is never lost): the HS(t)
//             percentiles order the magnitudes (every worker), the reduction percentiles the non-negative
//             values, which sort after the non-sustaining workers' negative ones.
//   streamed  met_s, the decay rate of the sustaining workers (reduction at T is an increasing function of
//             it), and per reporting time t a CapacitySketch of HS(t) = exp(−rate·t), kExhaustedCapacity
//             for a worker exhausted by t (MET < t): the same exhausted rule as the exact route, the
//             exhausted below every capacity (studies/runs/capacity_sketch.hpp).
// The driver calls it through the three static functions below, once per run or per block of workers (no
// call per worker): its per-worker loop is inlined in accumulate.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "studies/runs/block_tally.hpp"
#include "studies/runs/outcome_store.hpp"
#include "studies/runs/population_run_context.hpp"
#include "studies/runs/population_summary.hpp"

namespace ergopop::studies {

struct HeldClosedFormTask {
  [[nodiscard]] static std::vector<ColumnSketch> columns(bool exact, std::size_t reporting_times);
  // Workers [first, end) into `tally`, and their columns into run.store (exact) or tally.streamed.
  static void accumulate(PopulationRunContext& run, std::uint64_t first, std::uint64_t end,
                         BlockTally& tally);
  // The selections and the summary from the merged tally (and the store in exact mode).
  [[nodiscard]] static PopulationSummary assemble(const PopulationRunContext& run, const BlockTally& total);
};

}  // namespace ergopop::studies
