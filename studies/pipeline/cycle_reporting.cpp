#include "studies/pipeline/cycle_reporting.hpp"

#include <algorithm>

namespace ergopop::studies {

namespace {

// Relative slack on times, so that a reporting time that is a whole number of cycles up to rounding falls at
// the start of that cycle.
constexpr double kTimeTolerance = 1e-9;

}  // namespace

CycleReporting::CycleReporting(double duration_s, const PhaseTaskModel& model,
                               std::span<const double> times_s)
    : duration_s_(duration_s), cycle_s_(model.cycle_s()), times_s_(times_s.begin(), times_s.end()) {
  const double cycles = duration_s_ / cycle_s_;
  full_cycles_ = static_cast<std::uint64_t>(std::floor(cycles + kTimeTolerance));
  partial_s_ = duration_s_ - static_cast<double>(full_cycles_) * cycle_s_;
  if (partial_s_ <= duration_s_ * kTimeTolerance) partial_s_ = 0.0;
  // Each reporting time's cycle and offset; the distinct offsets become probes.
  std::vector<double> offsets;
  std::vector<std::uint64_t> cycle_of;
  for (double t : times_s_) {
    std::uint64_t q = static_cast<std::uint64_t>(std::floor(t / cycle_s_ + kTimeTolerance));
    double r = t - static_cast<double>(q) * cycle_s_;
    if (r < cycle_s_ * kTimeTolerance) r = 0.0;
    if (q > full_cycles_) q = full_cycles_;
    offsets.push_back(r);
    cycle_of.push_back(q);
  }
  std::vector<double> sorted = offsets;
  sorted.push_back(partial_s_);
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  probe_offset_s_ = sorted;
  const std::vector<double>& start = model.step_start_s();
  for (double r : probe_offset_s_) {
    const auto after = std::upper_bound(start.begin(), start.end() - 1, r);
    probe_step_.push_back(after == start.begin() ? 0 : static_cast<std::size_t>(after - start.begin()) - 1);
  }
  const auto probe_of = [this](double r) {
    return static_cast<std::size_t>(std::lower_bound(probe_offset_s_.begin(), probe_offset_s_.end(), r) -
                                    probe_offset_s_.begin());
  };
  for (std::size_t t = 0; t < offsets.size(); ++t) {
    time_probe_.push_back(probe_of(offsets[t]));
    time_cycle_.push_back(cycle_of[t]);
  }
  end_probe_ = probe_of(partial_s_);
}

ShiftOutcome CycleReporting::no_strength(std::span<double> capacity_out) const noexcept {
  ShiftOutcome out;
  out.endurance_s = 0.0;
  out.exhausted_cycle = 1.0;
  for (std::size_t t = 0; t < time_cycle_.size(); ++t)
    capacity_out[t] = times_s_[t] > 0.0 ? kExhaustedCapacity : 1.0;
  return out;
}

}  // namespace ergopop::studies
