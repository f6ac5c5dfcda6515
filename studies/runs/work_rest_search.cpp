#include "studies/runs/work_rest_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "studies/runs/outcome_store.hpp"
#include "studies/runs/population_run.hpp"

namespace ergopop::studies {

namespace {
// Upper end of the search, in cycle lengths [choice: a rest eight times the work it follows is beyond any
// practical schedule].
constexpr double kMaxRestCycles = 8.0;
constexpr double kMinTolerance_s = 0.1;
constexpr double kRelativeTolerance = 0.005;
// A PreparedCycle's doubles (studies/pipeline/phase_kernel.hpp).
constexpr std::uint64_t kPreparedCycleValues = sizeof(PreparedCycle) / sizeof(double);

}  // namespace

Study with_rest_per_cycle(const Study& study, double rest_s) {
  Study out = study;
  if (!(rest_s > 0.0)) return out;
  TaskPhase rest;
  rest.kind = TaskPhase::Kind::rest;
  rest.duration_s = rest_s;
  rest.source_location = study.task.work_rest_target ? study.task.work_rest_target->source_location : "";
  out.task.phases.push_back(rest);
  out.task.cycle_s += rest_s;
  if (out.task.shift) {
    out.task.cycle_repeat =
        static_cast<std::uint64_t>(std::ceil(out.task.duration_s / out.task.cycle_s - 1e-9));
  } else {
    out.task.duration_s = out.task.cycle_s * static_cast<double>(out.task.cycle_repeat);
  }
  return out;
}

bool keeps_prepared_cycles(std::uint64_t workers, std::size_t joints) {
  return stored_values_fit(workers, kPreparedCycleValues * joints, kExactValueLimit);
}

WorkRestAnswer search_work_rest(const Study& study, const PhaseTaskEvaluators& task, std::uint64_t workers,
                                std::uint64_t meeting_without_rest, const PreparedCycles* prepared,
                                const engine::RunOptions& options) {
  if (!study.task.work_rest_target) throw std::invalid_argument("search_work_rest: the study has no target");
  const WorkRestTarget& target = *study.task.work_rest_target;
  WorkRestAnswer answer;
  answer.population_share = target.population_share;
  answer.strength_fraction = target.strength_fraction;
  const auto share_of = [workers](std::uint64_t meeting) {
    return workers == 0 ? 0.0 : static_cast<double>(meeting) / static_cast<double>(workers);
  };
  // Each rest from the prepared cycles the run without added rest kept, else over the whole cycle.
  const auto share_at = [&](double rest_s) {
    ++answer.runs;
    const Study rested = with_rest_per_cycle(study, rest_s);
    const PhaseTaskEvaluators rested_task(rested, task.model, rest_s);
    if (prepared == nullptr)
      return share_of(count_meeting_target(rested, rested_task.population, workers, options));
    return share_of(count_meeting_target_after_rest(rested, rested_task.population, *prepared, options));
  };
  ++answer.runs;  // the run without added rest, made by the caller
  const double cycle_s = study.task.cycle_s;
  const double share_without = share_of(meeting_without_rest);
  if (share_without >= target.population_share) {
    answer.found = true;
    answer.needs_no_rest = true;
    answer.share_meeting = share_without;
    answer.cycles_per_hour = 3600.0 / cycle_s;
    return answer;
  }
  answer.max_rest_s = kMaxRestCycles * cycle_s;
  const double share_max = share_at(answer.max_rest_s);
  if (share_max < target.population_share) {
    answer.share_meeting = share_max;
    return answer;
  }
  double low = 0.0;                 // fails
  double high = answer.max_rest_s;  // meets
  double share_high = share_max;
  const double tolerance = std::max(kMinTolerance_s, kRelativeTolerance * cycle_s);
  while (high - low > tolerance) {
    const double middle = 0.5 * (low + high);
    const double share = share_at(middle);
    if (share >= target.population_share) {
      high = middle;
      share_high = share;
    } else {
      low = middle;
    }
  }
  answer.found = true;
  answer.rest_s = high;
  answer.tolerance_s = high - low;
  answer.share_meeting = share_high;
  answer.cycles_per_hour = 3600.0 / (cycle_s + high);
  return answer;
}

WorkRestAnswer search_work_rest(const Study& study, std::uint64_t workers,
                                const engine::RunOptions& options) {
  if (!study.task.work_rest_target) throw std::invalid_argument("search_work_rest: the study has no target");
  const PhaseTaskEvaluators task(study);
  if (!keeps_prepared_cycles(workers, task.population.joint_count()))
    return search_work_rest(study, task, workers,
                            count_meeting_target(study, task.population, workers, options), nullptr, options);
  PreparedCycles prepared;
  const std::uint64_t meeting = count_meeting_target(study, task.population, workers, options, prepared);
  return search_work_rest(study, task, workers, meeting, &prepared, options);
}

}  // namespace ergopop::studies
