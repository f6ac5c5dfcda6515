#include "studies/pipeline/task_load_history.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "models/work_rest_cycle.hpp"

namespace ergopop::studies {

double endurance_horizon_s(const TaskSpec& task) { return kEnduranceHorizonTaskDurations * task.duration_s; }

std::vector<models::LoadSegment> unit_load_history(const TaskSpec& task) {
  const double horizon_s = endurance_horizon_s(task);
  if (!(std::isfinite(horizon_s) && horizon_s > 0.0))
    throw std::invalid_argument("task duration_s must be finite and > 0, got " +
                                std::to_string(task.duration_s));
  if (!task.schedule) return {{horizon_s, 1.0}};
  const WorkRestSchedule& s = *task.schedule;
  if (!(s.work_s > 0.0) || !(s.rest_s >= 0.0))
    throw std::invalid_argument("task.schedule needs work_s > 0 and rest_s >= 0 (s), got work_s " +
                                std::to_string(s.work_s) + ", rest_s " + std::to_string(s.rest_s));
  const auto cycles = static_cast<std::size_t>(std::ceil(horizon_s / (s.work_s + s.rest_s)));
  std::vector<models::LoadSegment> history = models::work_rest_cycles(s.work_s, 1.0, s.rest_s, cycles);
  // Cut at the horizon: drop whole phases past it, shorten the one it falls in.
  double start_s = 0.0;
  std::size_t kept = 0;
  while (kept < history.size() && start_s < horizon_s) {
    models::LoadSegment& segment = history[kept];
    if (start_s + segment.duration_s > horizon_s) segment.duration_s = horizon_s - start_s;
    start_s += segment.duration_s;
    ++kept;
  }
  history.resize(kept);
  return history;
}

}  // namespace ergopop::studies
