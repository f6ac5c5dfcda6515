#include "studies/runs/rested_cycles_task.hpp"

#include <algorithm>
#include <array>
#include <span>

#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

// As PhasesTask::accumulate decides a worker's meeting the target: not exhausted within the task and at
// least the target's fraction of the strength at the last reporting time, at every joint.
void RestedCyclesTask::count(const PopulationRunContext& run, const PreparedCycles& prepared,
                             std::uint64_t first, std::uint64_t end, BlockTally& tally) {
  const std::size_t time_count = run.times.size();
  std::vector<CycleProbe> probes(kWorkerBatch * run.phases->probe_count());
  std::vector<double> capacity(kWorkerBatch * time_count);
  std::array<ShiftOutcome, kWorkerBatch> outcomes;
  WorkerBatch batch;
  const double duration_s = run.phases->duration_s();
  for (std::uint64_t batch_first = first; batch_first < end; batch_first += kWorkerBatch) {
    run.sampler.draw_batch(batch_first, batch);
    const std::size_t lanes = std::min<std::uint64_t>(end - batch_first, kWorkerBatch);
    std::array<bool, kWorkerBatch> meets;
    meets.fill(true);
    for (std::size_t j = 0; j < run.evaluator.joint_count(); ++j) {
      const std::span<const PreparedCycle> cycles(&prepared.cycles[j * prepared.workers + batch_first],
                                                  lanes);
      run.evaluator.evaluate_shift_batch_after_rest(j, batch, lanes, cycles, probes, capacity, outcomes);
      for (std::size_t l = 0; l < lanes; ++l)
        meets[l] = meets[l] && outcomes[l].endurance_s >= duration_s &&
                   capacity[l * time_count + time_count - 1] >= run.target_fraction;
    }
    for (std::size_t l = 0; l < lanes; ++l) tally.meeting_target += meets[l] ? 1U : 0U;
  }
}

}  // namespace ergopop::studies
