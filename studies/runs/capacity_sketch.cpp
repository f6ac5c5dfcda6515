#include "studies/runs/capacity_sketch.hpp"

#include <algorithm>
#include <vector>

#include "engine/report_percentiles.hpp"
#include "studies/runs/exhausted_percentiles.hpp"

namespace ergopop::studies {

void CapacitySketch::merge(const CapacitySketch& other) {
  sketch_.merge(other.sketch_);
  least_capacity_ = std::min(least_capacity_, other.least_capacity_);
}

PercentileValues CapacitySketch::percentiles(std::uint64_t workers, std::uint64_t exhausted) const {
  const std::vector<double> quantiles = sketch_.quantiles(engine::kReportPercentiles);  // one sort
  PercentileValues raw{};
  for (std::size_t i = 0; i < raw.size(); ++i)
    raw[i] = quantiles[i] == kExhaustedCapacity && exhausted < workers ? least_capacity_ : quantiles[i];
  return with_exhausted(raw, workers, exhausted);
}

}  // namespace ergopop::studies
