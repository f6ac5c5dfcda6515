#pragma once
// A second algorithm for the three-compartment model's ideal-gain reduction
// (studies/pipeline/phase_compartment_fatigue.hpp), for the tests of the cycle-by-cycle kernel: each
// segment's closed form c(t) = c* + (c₀ − c*)·e^{−R_eff t}, c* = 1 − F·f/R_eff, segment after segment of the
// expanded history (R_eff = R in work, R·r in rest); exhaustion at the first t with c(t) ≤ f in work, found
// by bisection on the segment where it happens (no crossing formula, no cycle algebra). f = ∞ (a step that
// cannot be held) exhausts at the segment's start.
#include <cmath>
#include <vector>

#include "models/fatigue_model.hpp"
#include "models/three_compartment_parameters.hpp"
#include "studies/pipeline/cycle_reporting.hpp"

namespace ergopop::studies::testing {

struct ReducedOutcome {
  ShiftOutcome outcome;
  std::vector<double> capacity;  // at each reporting time, kExhaustedCapacity once exhausted
};

inline ReducedOutcome reduced_expanded(const std::vector<models::LoadSegment>& history,
                                       const std::vector<double>& times,
                                       const models::ThreeCompartmentParameters& p, double rest_multiplier) {
  ReducedOutcome e{{}, std::vector<double>(times.size(), kExhaustedCapacity)};
  const auto at = [&](double c0, double f, double t) {
    const double rate = f > 0.0 ? p.recovery_rate_per_s : p.recovery_rate_per_s * rest_multiplier;
    const double settles = 1.0 - p.fatigue_rate_per_s * f / rate;
    return settles + (c0 - settles) * std::exp(-rate * t);
  };
  double c = 1.0;
  double start = 0.0;
  std::size_t next_time = 0;
  for (const models::LoadSegment& segment : history) {
    const double f = segment.relative_load;
    if (f > 0.0 && (c <= f || at(c, f, segment.duration_s) <= f)) {
      double lo = 0.0;
      double hi = c <= f ? 0.0 : segment.duration_s;
      for (int i = 0; i < 200 && hi > lo; ++i) {
        const double mid = 0.5 * (lo + hi);
        (at(c, f, mid) <= f ? hi : lo) = mid;
      }
      e.outcome.endurance_s = start + hi;
      for (; next_time < times.size() && times[next_time] <= e.outcome.endurance_s; ++next_time)
        e.capacity[next_time] = times[next_time] == start ? c : at(c, f, times[next_time] - start);
      return e;
    }
    const double end_c = at(c, f, segment.duration_s);
    for (; next_time < times.size() && times[next_time] < start + segment.duration_s; ++next_time)
      e.capacity[next_time] = at(c, f, times[next_time] - start);
    c = end_c;
    start += segment.duration_s;
  }
  for (; next_time < times.size(); ++next_time) e.capacity[next_time] = c;
  return e;
}

}  // namespace ergopop::studies::testing
