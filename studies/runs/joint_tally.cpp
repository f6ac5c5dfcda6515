#include "studies/runs/joint_tally.hpp"

#include <cmath>

#include "engine/running_stats.hpp"

namespace ergopop::studies {

namespace {

// The moments of 1 − c from those of c: mean and bounds mirror, the SD is unchanged.
DistributionSummary mirrored_moments(const engine::RunningStats& capacity) {
  DistributionSummary d;
  d.count = capacity.count();
  if (d.count == 0) return d;
  d.mean = 1.0 - capacity.mean();
  d.sd = capacity.sd();
  d.min = 1.0 - capacity.max();
  d.max = 1.0 - capacity.min();
  if (d.count >= 2 && std::isfinite(d.sd)) {
    const engine::ConfidenceInterval c = engine::mean_confidence_interval(capacity);
    d.mean_ci95 = {1.0 - c.upper, 1.0 - c.lower};
  }
  return d;
}

}  // namespace

void JointTally::merge(const JointTally& other) {
  met_s.merge(other.met_s);
  end_outcome.merge(other.end_outcome);
  not_sustaining += other.not_sustaining;
  for (std::size_t t = 0; t < exhausted.size(); ++t) exhausted[t] += other.exhausted[t];
}

void summarise_tally(const JointTally& tally, EndOutcome end_kind, std::uint64_t workers,
                     JointPopulation& out) {
  const auto share = [workers](std::uint64_t count) {
    return static_cast<double>(count) / static_cast<double>(workers);
  };
  out.met_s = moments_summary(tally.met_s);
  out.reduction_at_end = end_kind == EndOutcome::capacity ? mirrored_moments(tally.end_outcome)
                                                          : moments_summary(tally.end_outcome);
  out.not_sustaining = tally.not_sustaining;
  out.fraction_not_sustaining = share(tally.not_sustaining);
  out.fraction_exhausted.clear();
  for (std::uint64_t count : tally.exhausted) out.fraction_exhausted.push_back(share(count));
}

}  // namespace ergopop::studies
