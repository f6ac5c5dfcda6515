#pragma once
// The work–rest answer of a task of phases (task.work_rest_target): the smallest rest appended to every
// cycle such that at least population_share of the workers are not exhausted and keep at least
// strength_fraction of their strength at every reported joint at the end of the task; equivalently, for a
// shift, the largest number of cycles per hour. More rest per cycle raises the capacity at the end
// (recovery, and fewer cycles in a shift), so the share meeting the target grows with the rest and
// bisection over the same workers (the same seed) finds it.
//
// The search reuses the prepared task: each rest it tries extends the study's task model by that rest
// (PhaseTaskModel's rested constructor: no torque basis is recomputed), it takes the share without added
// rest from the run run_study has made, and it counts only whether each worker meets the target, with
// nothing stored, selected or summarised. A rest appended to the cycle changes nothing in the pass over the
// prepared cycle's steps: the run without added rest keeps every worker's cycle map and critical capacity
// (studies/runs/rested_cycles_task.hpp), and each rest tried is counted from them
// (count_meeting_target_after_rest): the rest's map, the closed form over the cycles, the pass up to the
// shift's cut end only when that end falls inside the prepared cycle, and the exact pass of an exhausted
// cycle (reused from the prepared pass when that cycle starts at full capacity). The counts are bitwise those
// over the whole cycle. Every worker is counted at every rest tried: a worker's own outcome is not monotone
// in the rest (the shift's end cuts the last cycle at another offset for each rest, in its work or in its
// rest, and under a model with recovery less rest before the cut end can leave more capacity at it), so no
// worker's answer can be carried from one rest to the next without changing the shares the bisection
// follows. When the kept cycles do not fit (keeps_prepared_cycles), each rest is counted over the whole
// cycle (count_meeting_target).
#include <cstdint>

#include "engine/run_options.hpp"
#include "studies/input/study.hpp"
#include "studies/pipeline/phase_task_evaluators.hpp"
#include "studies/runs/rested_cycles_task.hpp"
#include "studies/runs/work_rest_answer.hpp"

namespace ergopop::studies {

// The study with `rest_s` of rest appended to its cycle (none when 0): the shift keeps its length, a fixed
// number of cycles keeps its count.
Study with_rest_per_cycle(const Study& study, double rest_s);

// Whether the search keeps every worker's prepared cycle at each of `joints` joints (the values fit under
// kExactValueLimit, studies/runs/outcome_store.hpp).
[[nodiscard]] bool keeps_prepared_cycles(std::uint64_t workers, std::size_t joints);

// The answer for study.task.work_rest_target (which must be set) over `workers` workers, from the prepared
// `task` (PhaseTaskEvaluators(study)), the count of them meeting the target without added rest
// (ShiftSummary::meeting_target of the run over `task`) and the prepared cycles that run kept
// (run_shift_population's `prepared`; nullptr: each rest is counted over the whole cycle). The bracket is
// narrowed to max(0.1 s, 0.5 % of the cycle); no rest above 8 cycles' length is tried.
// WorkRestAnswer::runs counts the rests tried, the one without added rest included.
WorkRestAnswer search_work_rest(const Study& study, const PhaseTaskEvaluators& task, std::uint64_t workers,
                                std::uint64_t meeting_without_rest, const PreparedCycles* prepared,
                                const engine::RunOptions& options);

// The same from the study alone, over `workers` workers (the task prepared and evaluated without added rest
// here).
WorkRestAnswer search_work_rest(const Study& study, std::uint64_t workers, const engine::RunOptions& options);

}  // namespace ergopop::studies
