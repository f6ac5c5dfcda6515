#include "studies/input/reporting_times.hpp"

namespace ergopop::studies {

namespace {
// Relative slack on T, so that a last multiple of Δ that equals T up to rounding is T itself.
constexpr double kTimeTolerance = 1e-9;
}  // namespace

std::vector<double> reporting_times(const TaskSpec& task) {
  std::vector<double> times;
  for (long i = 0;; ++i) {
    const double t = static_cast<double>(i) * task.reporting_interval_s;
    if (t > task.duration_s * (1 + kTimeTolerance)) break;
    times.push_back(t);
  }
  if (task.duration_s - times.back() > task.duration_s * kTimeTolerance) times.push_back(task.duration_s);
  return times;
}

}  // namespace ergopop::studies
