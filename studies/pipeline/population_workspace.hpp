#pragma once
// A population run's scratch for one block of workers on one thread (as models::InverseDynamicsWorkspace is
// the body's): everything the per-worker loop writes besides its outputs, allocated once when the block
// starts, so the loop itself allocates nothing (docs/architecture.md, "The per-worker loop allocates
// nothing").
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "engine/shifted_sums.hpp"
#include "models/fatigue_model.hpp"
#include "studies/pipeline/population_evaluator.hpp"
#include "studies/pipeline/static_task_model.hpp"
#include "studies/pipeline/worker_outcome.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {

struct PopulationWorkspace {
  explicit PopulationWorkspace(const PopulationEvaluator& evaluator)
      : history(evaluator.history_size()), capacity(evaluator.time_count()) {}

  // Closed-form evaluator: eight workers' draws and one joint's outcomes at a time, and per joint the
  // block's division-free sums of the endurance and of the capacity at T (engine/shifted_sums.hpp),
  // turned into the tally's moments when the block ends.
  WorkerBatch batch;
  JointOutcomeLanes lanes;
  std::array<engine::ShiftedSums, kMaxReportedJoints> met_sums{};
  std::array<engine::ShiftedSums, kMaxReportedJoints> capacity_at_end_sums{};
  // Load-history evaluators: one worker's draws, the load history of its joint (built per worker from the
  // task's unit history) and its capacity at each reporting time.
  WorkerDraws worker;
  std::vector<models::LoadSegment> history;
  std::vector<double> capacity;
};

}  // namespace ergopop::studies
