#pragma once
// How much work and memory a study asks for, estimated from the study alone before anything is computed, so
// that a small file cannot ask for hours or for more memory than the machine has (docs/cli.md, "Exit codes").
//
//   N  workers (validate: cohorts × cohort_size), J reported joints, R reporting times,
//   S  load segments over the endurance horizon (10 task durations): 1 for a held posture, 2 per work–rest
//      cycle under a schedule, G grid cells (strength σ × (MET σ + reduction σ) per joint),
//   work    = (N + G) × J × (S + R)                 segment evaluations (closed form or scaled history)
//   3CC     = 257 × S × (joints with a 3CC model)   CVODE segments to tabulate the 3CC outcome
//   memory  = 8 B × N × J × (R + 1) for a load history while N × J × (R + 1) ≤ 5·10⁷ (every worker's
//             endurance and capacities stored: exact quantiles), 8 B × N × J × 2 for a held posture under
//             the Ma closed form while N ≤ 2·10⁷ (studies/runs/population_run.hpp, population_run_is_exact);
//             beyond, the streaming sketches instead, independent of N:
//             Q × J × (2·64 + 1) × 8 B × 4.5·8192, with Q = R + 2 sketches per joint for a load history
//             (endurance, reduction, one per reporting time) and 3 for the closed form, in each of the
//             2·kBlocksPerWave block accumulators reduce_workers keeps at most plus the total, each sketch
//             reserving 4.5·k doubles (engine/quantile_sketch.cpp: level 0, merge scratch, radix keys; an
//             upper bound of what a block of 4096 workers touches);
//             plus 8 B × G × R.
//
// The limits: work ≤ 2·10¹¹ (about an hour on two cores: one core evaluates 3–4·10⁷ per second, measured
// with `ergopop run drilling --workers 2000000 --threads 1`, 1.2 s, and drilling_work_rest at 10⁵ workers,
// 0.5 s), 3CC ≤ 257 × 1000 (about 40 s: the 0.5 s phases, 257 × 3600 segments, took 140 s), memory
// ≤ three quarters of the machine's physical memory.
#include <cstdint>

#include "studies/input/study.hpp"

namespace ergopop::studies {

struct StudySize {
  std::uint64_t workers = 0;
  std::uint64_t joints = 0;
  std::uint64_t reporting_times = 0;
  std::uint64_t load_segments = 0;
  std::uint64_t grid_cells = 0;
  double work = 0.0;                        // segment evaluations
  double three_compartment_segments = 0.0;  // CVODE segments
  double memory_bytes = 0.0;
};

inline constexpr double kMaxWork = 2e11;
inline constexpr double kMaxThreeCompartmentSegments = 257.0 * 1000.0;

// `workers` is the population the run will evaluate (study.workers for run, cohorts × cohort_size for
// validate), after any command-line override.
[[nodiscard]] StudySize estimate_study_size(const Study& study, std::uint64_t workers);

// Throws studies::InputError naming the study, the estimate and the limit it exceeds.
void check_study_size(const Study& study, std::uint64_t workers);

// `validate` keeps every cohort's outcome (studies/runs/validation.hpp: 40 B) and one statistic's column of
// them with its sorted copy (16 B), so its memory grows with the cohorts even where the workers' does not.
// 10⁷ cohorts (0.56 GB) put the 2.5–97.5 % band of a statistic to within 0.02 % of its rank; more add
// nothing a report can show.
inline constexpr std::uint64_t kMaxValidationCohorts = 10'000'000;

// The cohorts against kMaxValidationCohorts, then check_study_size for cohorts × cohort_size workers;
// throws studies::InputError naming the study, what the run would need and the limit.
void check_validation_size(const Study& study);

}  // namespace ergopop::studies
