#include "studies/input/reporting_times.hpp"

#include <algorithm>
#include <cmath>

namespace ergopop::studies {

namespace {
// Relative slack on T, so that a last multiple of Δ that equals T up to rounding is T itself.
constexpr double kTimeTolerance = 1e-9;

// The regular grid 0, Δ, 2Δ, … T.
std::vector<double> regular_times(const TaskSpec& task) {
  std::vector<double> times;
  for (long i = 0;; ++i) {
    const double t = static_cast<double>(i) * task.reporting_interval_s;
    if (t > task.duration_s * (1 + kTimeTolerance)) break;
    times.push_back(t);
  }
  if (task.duration_s - times.back() > task.duration_s * kTimeTolerance) times.push_back(task.duration_s);
  return times;
}

bool is_cycle_end(double t, double cycle_s) {
  const double cycles = t / cycle_s;
  return std::abs(cycles - std::round(cycles)) <= kTimeTolerance * std::max(1.0, cycles);
}

}  // namespace

std::vector<double> reporting_times(const TaskSpec& task) {
  std::vector<double> times = regular_times(task);
  // Only where the grid falls on the cycles' ends (Δ a whole number of cycles): there each regular time is a
  // cycle's recovered end, and the cycle's trough and its first cycles are what the grid hides.
  if (!task.has_phases() || task.cycle_repeat < 2 || times.size() < 2 ||
      !is_cycle_end(task.reporting_interval_s, task.cycle_s))
    return times;
  // A repeated cycle: the ends of cycles 1, 2, 5, 10, 20, 50, … before the first regular time, where the
  // weakest workers exhaust.
  const double first_regular = times[1];
  for (double k = 1.0; k * task.cycle_s < first_regular * (1 - kTimeTolerance); k *= 10.0)
    for (double m : {1.0, 2.0, 5.0})
      if (m * k * task.cycle_s < first_regular * (1 - kTimeTolerance)) times.push_back(m * k * task.cycle_s);
  // A cycle that ends in a rest: the end of its work, just before that rest, beside every reported cycle end,
  // so that the capacity is reported at the cycle's trough as well as after its recovery.
  const TaskPhase& last = task.phases.back();
  if (last.kind == TaskPhase::Kind::rest && last.duration_s < task.cycle_s) {
    const std::size_t count = times.size();
    for (std::size_t i = 0; i < count; ++i)
      if (times[i] > 0.0 && is_cycle_end(times[i], task.cycle_s)) times.push_back(times[i] - last.duration_s);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace ergopop::studies
