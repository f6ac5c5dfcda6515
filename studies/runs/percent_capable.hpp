#pragma once
// Percent capable, as 3DSSPP reports it: for each reported joint whose strength is published (anderson_2007,
// harbo_2012), the share of the population whose strength at the task posture exceeds the torque the task
// requires of them (S_i > |τ_i|, each worker with their own strength and torque), with the 5th, 50th and
// 95th percentile strengths and required torques. Computed over the same workers and draws as the run
// (studies/pipeline/worker_sampler.hpp), one worker after another: the result does not depend on threads.
// Calibrated joints are not listed: their strength is set from the task, not measured.
//
// A task of phases (percent_capable_over_cycle): a worker is capable at a joint when they can hold every
// step of the cycle, i.e. S > |τ| at their worst step (the largest f = |τ|/S over the loaded steps,
// PhaseFatigueEvaluator::relative_load); the strength and required torque listed are those of that worst
// step (for a strength that does not change with the posture, the worker's one strength).
#include <cstdint>
#include <string>
#include <vector>

#include "studies/input/study.hpp"
#include "studies/pipeline/phase_fatigue.hpp"
#include "studies/pipeline/static_task_model.hpp"

namespace ergopop::studies {

struct CapableJoint {
  std::string label;
  std::string action;
  std::string model;
  double fraction_capable = 0.0;  // of the workers, S_i > |τ_i|
  double strength_mean_nm = 0.0;  // mean and SD of S_i over the workers
  double strength_sd_nm = 0.0;
  double strength_p5_nm = 0.0;  // type-7 percentiles of S_i over the workers
  double strength_p50_nm = 0.0;
  double strength_p95_nm = 0.0;
  double torque_p50_nm = 0.0;  // median |τ_i|
  double torque_p95_nm = 0.0;
};

// Workers counted: the first min(workers, kCapableWorkerLimit) of the run (two doubles per worker and joint
// are stored for the exact percentiles).
inline constexpr std::uint64_t kCapableWorkerLimit = 20'000'000;

// Empty when no joint has a published strength.
std::vector<CapableJoint> percent_capable(const Study& study, const StaticTaskModel& model,
                                          std::uint64_t workers);
std::vector<CapableJoint> percent_capable_over_cycle(const Study& study, const PhaseFatigueEvaluator& phases,
                                                     std::uint64_t workers);

}  // namespace ergopop::studies
