#pragma once
// The HS(t)/HS_max percentiles of a held posture's closed form (studies/runs/population_run.cpp, exact mode)
// under the exhausted rule, applied exactly (studies/runs/exhausted_percentiles.hpp): at each reporting time
// t the workers exhausted by t (MET < t) rank below every capacity, the others by HS(t) = exp(−rate·t).
//
// HS(t) orders the workers by their decay rate at every t (the higher the rate, the lower HS(t)), so one sort
// by rate serves every reporting time: the workers exhausted by t are taken out of that order (a Fenwick
// tree of who is left, each worker removed once, at the first reporting time past its MET) and a percentile
// reads the non-exhausted worker at its rank among those left. O(n log n) for the sort and the removals,
// O(log n) per percentile and time; 12 bytes per worker while it runs.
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
