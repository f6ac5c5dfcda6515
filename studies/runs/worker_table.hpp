#pragma once
// Every worker's draws and outcome at each reported joint of a held posture, as columns: what a user of the
// Python module (python/, docs/python.md) asks their own questions of (risk against stature or age). The
// workers are those of `ergopop run` with the same study and seed: the same sampler
// (studies/pipeline/worker_sampler.hpp) and evaluator (studies/pipeline/population_evaluator.hpp) as the
// population driver, the closed form eight workers at a time as there, so each column holds the values the
// driver's tables are percentiles of (held to that in tests/studies/runs/worker_table_test.cpp).
// A second pass over the workers, beside the driver's: the driver keeps no per-worker draws, and its stored
// outcomes are freed once selected.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/run_options.hpp"
#include "studies/input/study.hpp"

namespace ergopop::studies {

// workers × (4 + 6 × joints) values at most (8 B each: 400 MB); beyond, make_worker_table refuses.
inline constexpr std::uint64_t kWorkerTableValueLimit = 50'000'000;

struct WorkerTable {
  std::uint64_t workers = 0;
  std::vector<std::string> joints;  // the reported joints' labels, the study's order
  // Per worker, index = worker.
  std::vector<std::uint8_t> female;  // 1 female, 0 male
  std::vector<double> age_years;     // 0 when no joint's strength depends on age (not drawn)
  std::vector<double> stature_m;
  std::vector<double> mass_kg;
  // Per joint j and worker i at [j · workers + i].
  std::vector<double> strength_z;              // the z-score of the joint's action strength
  std::vector<double> fatigue_resistance_min;  // m of the joint's muscle group
  std::vector<double> relative_load;           // f = |τ| / S
  std::vector<double> endurance_s;  // MET (closed form); under a load history +inf if never exhausted
  // 1 − HS(T)/HS_max at the task's duration T for a worker who sustains the task; NaN for one who does not
  // (the table's reduction_at_end covers the sustaining workers only).
  std::vector<double> reduction_at_end;
  std::vector<std::uint8_t> exhausted;  // endurance < T: the workers counted in not_sustaining

  [[nodiscard]] std::span<const double> column(const std::vector<double>& values, std::size_t joint) const {
    return std::span<const double>(values).subspan(joint * workers, workers);
  }
};

// The table of `workers` workers of `study` (its seed). `options`: threads, progress and cancel, as a run's.
// Throws std::invalid_argument for a task of phases (not yet tabulated per worker) and studies::InputError
// beyond kWorkerTableValueLimit.
WorkerTable make_worker_table(const Study& study, std::uint64_t workers, const engine::RunOptions& options);

}  // namespace ergopop::studies
