#include "studies/runs/population_summary.hpp"

#include <cmath>

namespace ergopop::studies {

DistributionSummary moments_summary(const engine::RunningStats& stats) {
  DistributionSummary d;
  d.count = stats.count();
  if (d.count == 0) return d;
  d.mean = stats.mean();
  d.sd = stats.sd();
  d.min = stats.min();
  d.max = stats.max();
  if (d.count >= 2 && std::isfinite(d.sd)) d.mean_ci95 = engine::mean_confidence_interval(stats);
  return d;
}

}  // namespace ergopop::studies
