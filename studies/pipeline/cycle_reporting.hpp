#pragma once
// What a task of phases evaluated cycle by cycle reports, whatever the fatigue model's step maps: where each
// reporting time falls (its cycle and its offset within the cycle, the distinct offsets being the probes the
// cycle pass maps the capacity to), the shift's whole and cut cycles, and, once a kernel has the cycle's
// affine map and critical start capacity (models/cyclic_capacity.hpp), the outcome: the first exhausted
// cycle in closed form, the exact time within it, the capacity at every reporting time. The base of the
// cycle kernel (studies/pipeline/phase_kernel.hpp), whatever its step law.
//
// Exhausted means the first time the capacity falls to the relative load being held; a worker's capacity
// after that is not reported (the model stops being valid there): capacity_out holds kExhaustedCapacity for
// every reporting time past the endurance.
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "models/cyclic_capacity.hpp"
#include "studies/pipeline/phase_task_model.hpp"

namespace ergopop::studies {

// The capacity cell of a worker exhausted by that reporting time (below every real capacity, which is > 0).
inline constexpr double kExhaustedCapacity = -1.0;

// The map from the cycle's start to one reporting offset, and the critical start capacity up to there.
struct CycleProbe {
  models::AffineCapacityMap map;
  double critical = -std::numeric_limits<double>::infinity();
};

struct ShiftOutcome {
  double endurance_s = std::numeric_limits<double>::infinity();      // ∞: not exhausted within the task
  double exhausted_cycle = std::numeric_limits<double>::infinity();  // 1-based cycle of exhaustion, or ∞
};

class CycleReporting {
 public:
  // A task of `duration_s` repeating `model`'s cycle, reported at `times_s`
  // (studies/input/reporting_times.hpp).
  CycleReporting(double duration_s, const PhaseTaskModel& model, std::span<const double> times_s);

  [[nodiscard]] std::size_t probe_count() const { return probe_offset_s_.size(); }
  [[nodiscard]] std::size_t time_count() const { return time_cycle_.size(); }
  [[nodiscard]] double duration_s() const { return duration_s_; }

 protected:
  // A worker without strength: the first load cannot be held (endurance 0, cycle 1); HS at t = 0 is 1.
  [[nodiscard]] ShiftOutcome no_strength(std::span<double> capacity_out) const noexcept;
  // From the cycle pass (`cycle`: the cycle's map and critical capacity; `probes`: per probe) to the
  // outcome. `exhaustion_in_cycle(c, limit_s)`: the kernel's exact time of exhaustion within a cycle that
  // starts at capacity c and lasts limit_s, or ∞. The capacities from reporting time `first_time` on only
  // (the work–rest search reads the last alone).
  template <typename ExactPass>
  [[nodiscard]] ShiftOutcome outcome(const CycleProbe& cycle, std::span<const CycleProbe> probes,
                                     std::span<double> capacity_out, const ExactPass& exhaustion_in_cycle,
                                     std::size_t first_time = 0) const noexcept;

  double duration_s_ = 0.0;
  double cycle_s_ = 0.0;
  std::uint64_t full_cycles_ = 0;  // cycles that run whole
  double partial_s_ = 0.0;         // the last cycle's length when the shift cuts it, else 0
  // Probes sorted by offset: the offset, the step it falls in; probe of each reporting time and its cycle.
  std::vector<double> probe_offset_s_;
  std::vector<std::size_t> probe_step_;
  std::vector<std::size_t> time_probe_;
  std::vector<std::uint64_t> time_cycle_;
  std::vector<double> times_s_;
  std::size_t end_probe_ = 0;  // the probe at the cut cycle's end (partial_s_ > 0)
};

template <typename ExactPass>
ShiftOutcome CycleReporting::outcome(const CycleProbe& cycle, std::span<const CycleProbe> probes,
                                     std::span<double> capacity_out, const ExactPass& exhaustion_in_cycle,
                                     std::size_t first_time) const noexcept {
  ShiftOutcome out;
  const std::size_t times = time_cycle_.size();
  // The first cycle that starts at or below its critical capacity (the cut last one has its own).
  std::uint64_t n = models::first_exhausted_cycle(cycle.map, cycle.critical, full_cycles_);
  const std::uint64_t cycles = full_cycles_ + (partial_s_ > 0.0 ? 1 : 0);
  if (n == full_cycles_ && partial_s_ > 0.0 &&
      !(models::cycle_start_capacity(cycle.map, n) <= probes[end_probe_].critical))
    n = cycles;
  // The exact pass in that cycle; rounding can put the crossing one cycle later.
  for (std::uint64_t tries = 0; n < cycles && tries < 2; ++n, ++tries) {
    const double limit_s = n == full_cycles_ ? partial_s_ : cycle_s_;
    const double within = exhaustion_in_cycle(models::cycle_start_capacity(cycle.map, n), limit_s);
    if (std::isfinite(within)) {
      out.endurance_s = static_cast<double>(n) * cycle_s_ + within;
      out.exhausted_cycle = static_cast<double>(n + 1);
      break;
    }
  }
  for (std::size_t t = first_time; t < times; ++t) {
    if (out.endurance_s < times_s_[t]) {
      capacity_out[t] = kExhaustedCapacity;
      continue;
    }
    const CycleProbe& probe = probes[time_probe_[t]];
    capacity_out[t] = probe.map(models::cycle_start_capacity(cycle.map, time_cycle_[t]));
  }
  return out;
}

}  // namespace ergopop::studies
