#pragma once
// The HS(t)/HS_max percentiles of a held posture's closed form (studies/runs/population_run.cpp, exact mode)
// under the exhausted rule, applied exactly (studies/runs/exhausted_percentiles.hpp): at each reporting time
// t the workers exhausted by t (MET < t) rank below every capacity, the others by HS(t) = exp(−rate·t).
//
// HS(t) orders the workers left at t by their decay rate (the higher the rate, the lower HS(t)), so each
// percentile is an order statistic of the rates of those left (MET ≥ t). One counting sort of the workers
// into 2^16 monotone buckets of |rate| serves every time: a bucket's count of those left drops as its
// workers are exhausted, the count passes a wanted rank in one bucket, and the value is selected among that
// bucket's members left. No sort; 14 bytes per worker while it runs, and per reporting time a pass over the
// buckets.
#include <span>
#include <vector>

#include "engine/report_percentiles.hpp"

namespace ergopop::studies {

// met_s and signed_rate: one value per worker (signed_rate's magnitude is the decay rate, its sign ignored);
// times_s ascending. One row per time: NaN where the percentile's type-7 lower rank falls among the
// exhausted.
[[nodiscard]] std::vector<engine::ReportQuantiles> held_capacity_percentiles(
    std::span<const double> met_s, std::span<const double> signed_rate, std::span<const double> times_s);

}  // namespace ergopop::studies
