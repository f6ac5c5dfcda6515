#pragma once
// The load history a study's task puts on one joint, as a piecewise-constant relative load for the
// fatigue models (models/fatigue_model.hpp): the posture held without pause, or the work-rest schedule
// (hold work_s, rest rest_s, repeat), over an evaluation horizon longer than the task so that the
// endurance of most workers who outlast the task is still found.
#include <span>
#include <vector>

#include "models/fatigue_model.hpp"
#include "studies/input/study.hpp"

namespace ergopop::studies {

// The horizon is this many task durations. Documented choice: the fatigue models only report an
// endurance within the history they are given, so an endurance beyond 10·T is reported as never
// exhausted (∞); the paper's 180 s task then resolves METs up to 30 min. Reductions, HS(t) and the
// fractions exhausted only need t ≤ T and do not depend on it.
inline constexpr double kEnduranceHorizonTaskDurations = 10.0;

[[nodiscard]] double endurance_horizon_s(const TaskSpec& task);

// The history with relative load 1 in every work phase and 0 in every rest, covering exactly
// [0, endurance_horizon_s(task)]: one segment without a schedule; otherwise the cycles of the schedule,
// the last phase cut at the horizon. Built once per study; scale it per worker with scale_history.
[[nodiscard]] std::vector<models::LoadSegment> unit_load_history(const TaskSpec& task);

// out[i] = unit[i] with its load multiplied by relative_load. Allocation-free; sizes must match.
inline void scale_history(std::span<const models::LoadSegment> unit, double relative_load,
                          std::span<models::LoadSegment> out) noexcept {
  for (std::size_t i = 0; i < unit.size(); ++i)
    out[i] = {unit[i].duration_s, unit[i].relative_load * relative_load};
}

}  // namespace ergopop::studies
