#pragma once
// What the population run counts per reported joint in every block of workers, whatever the evaluator:
// the moments of the endurance and of the end-of-task outcome, the workers who do not sustain the task,
// and how many are exhausted by each reporting time. Blocks are merged in block order
// (engine/reduce_workers.hpp), so the result does not depend on the thread count.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/running_stats.hpp"
#include "studies/runs/population_summary.hpp"

namespace ergopop::studies {

// What JointTally::end_outcome holds, per worker who sustains the task. The closed-form evaluator sums
// the capacity exp(−rate·T), about a third of expm1's cost, and the reduction's moments follow by mirroring
// (the price: an absolute rounding error ~1e-16 in the reduction); the load-history evaluators sum the
// reduction 1 − capacity(T) itself.
enum class EndOutcome { capacity, reduction };

struct JointTally {
  engine::RunningStats met_s;            // the evaluator's endurance moments (see PopulationEvaluator)
  engine::RunningStats end_outcome;      // workers with endurance ≥ T, as EndOutcome says
  std::uint64_t not_sustaining = 0;      // endurance < T
  std::vector<std::uint64_t> exhausted;  // per reporting time t: endurance < t

  explicit JointTally(std::size_t time_count) : exhausted(time_count, 0) {}

  // A worker whose endurance is below T: counted, and at every reporting time past its endurance.
  void add_not_sustaining(double endurance_s, std::span<const double> times_s) noexcept {
    ++not_sustaining;
    for (std::size_t t = 0; t < times_s.size(); ++t) exhausted[t] += endurance_s < times_s[t] ? 1U : 0U;
  }
  void merge(const JointTally& other);
};

// The tally's moments and fractions into `out` (label and percentiles are the caller's): the endurance
// moments, the reduction's (mirrored from the capacity's when end_kind is capacity), the count and
// fraction not sustaining, the fraction exhausted at each reporting time.
void summarise_tally(const JointTally& tally, EndOutcome end_kind, std::uint64_t workers,
                     JointPopulation& out);

}  // namespace ergopop::studies
