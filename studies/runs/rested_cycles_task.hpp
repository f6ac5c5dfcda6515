#pragma once
// The work–rest search's task model of the population run (studies/runs/population_run.hpp,
// studies/runs/work_rest_search.hpp). A rest appended to the cycle changes nothing in the pass over the
// prepared cycle's steps, only the rest's own map, the shift's cut and the reporting probes: so the run
// without added rest keeps every worker's prepared cycle (its map and critical capacity, PhaseKernel's
// PreparedCycle, through PhasesTask), and each
// rest tried counts the workers meeting the target from those (PhaseKernel::evaluate_batch_after_rest: a
// few operations per worker and joint when the shift's cut end and the last reporting time fall in the
// appended rest or at a cycle's start, else the pass up to that probe only; and the exact pass of an
// exhausted cycle), bitwise the count of PhasesTask with nothing stored.
#include <cstdint>
#include <vector>

#include "studies/pipeline/phase_kernel.hpp"
#include "studies/runs/block_tally.hpp"
#include "studies/runs/population_run_context.hpp"

namespace ergopop::studies {

// Every worker's prepared cycle at every joint, joint-major (cycle of worker i at joint j: j·workers + i).
struct PreparedCycles {
  std::uint64_t workers = 0;
  std::vector<PreparedCycle> cycles;
};

struct RestedCyclesTask {
  // Workers [first, end) of the rested task's run meeting its target, from `prepared`, into
  // tally.meeting_target.
  static void count(const PopulationRunContext& run, const PreparedCycles& prepared, std::uint64_t first,
                    std::uint64_t end, BlockTally& tally);
};

}  // namespace ergopop::studies
