#pragma once
// The work–rest answer of a task of phases (task.work_rest_target): the smallest rest appended to every
// cycle such that at least population_share of the workers are not exhausted and keep at least
// strength_fraction of their strength at every reported joint at the end of the task; equivalently, for a
// shift, the largest number of cycles per hour. More rest per cycle can only raise every worker's capacity
// at the end (recovery, and fewer cycles in a shift), so the share meeting the target is monotone in the
// rest and bisection over population runs of the same seed (the same workers each time) finds it.
#include <cstdint>

#include "engine/run_options.hpp"
#include "studies/input/study.hpp"
#include "studies/runs/shift_summary.hpp"

namespace ergopop::studies {

// The study with `rest_s` of rest appended to its cycle (none when 0): the shift keeps its length, a fixed
// number of cycles keeps its count.
Study with_rest_per_cycle(const Study& study, double rest_s);

// The answer for study.task.work_rest_target (which must be set), over `workers` workers. The bracket is
// narrowed to max(0.1 s, 0.5 % of the cycle); no rest above 8 cycles' length is tried.
WorkRestAnswer search_work_rest(const Study& study, std::uint64_t workers, const engine::RunOptions& options);

}  // namespace ergopop::studies
