#pragma once
// The rule every population output follows for HS(t)/HS_max (studies/SCHEMA.md, "Tasks over time"): exhausted
// workers are reported as exhausted, never as a strength, since the fatigue model stops being valid at
// exhaustion. A worker exhausted by t ranks below every capacity at t; a report percentile whose type-7 lower
// rank ⌊(n − 1)p⌋ (engine/type7_quantiles.hpp) falls among the `exhausted` lowest of n is NaN ("exhausted" in
// the outputs), otherwise the capacity of the non-exhausted workers at that rank.
#include <cstdint>
#include <limits>

#include "engine/report_percentiles.hpp"
#include "engine/type7_quantiles.hpp"

namespace ergopop::studies {

[[nodiscard]] inline engine::ReportQuantiles with_exhausted(engine::ReportQuantiles values, std::uint64_t n,
                                                            std::uint64_t exhausted) noexcept {
  if (n == 0) return values;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (engine::type7_point(n, engine::kReportPercentiles[i]).low_rank < exhausted)
      values[i] = std::numeric_limits<double>::quiet_NaN();
  return values;
}

}  // namespace ergopop::studies
