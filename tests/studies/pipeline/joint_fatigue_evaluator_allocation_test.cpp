// The per-worker call of the scheduled population, JointFatigueEvaluator::evaluate, must not allocate
// (docs/architecture.md, "The per-worker loop allocates nothing"), for the closed-form models and the 3CC
// table alike. This program replaces the global operator new, which is why it is a test file of its own.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "studies/input/reporting_times.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"

#include "tests/support/counting_operator_new.hpp"

namespace ergopop::studies {
namespace {

TEST(JointFatigueEvaluatorAllocation, EvaluateDoesNotAllocate) {
  TaskSpec task;
  task.duration_s = 180;
  task.reporting_interval_s = 30;
  task.schedule = WorkRestSchedule{30, 10};
  const std::vector<double> times = reporting_times(task);
  for (const char* name : {"ma", "ma_recovery", "three_compartment_r"}) {
    const JointFatigueEvaluator e("test", name, models::MuscleGroup::shoulder, task, times);
    std::vector<models::LoadSegment> scratch(e.history_size());
    std::vector<double> capacity(e.time_count());
    double sum = 0;
    const long before = g_allocations.load();
    for (int i = 1; i <= 200; ++i)
      sum += e.evaluate(0.005 * i, 0.3 + 0.01 * i, scratch, capacity) + capacity[3];
    EXPECT_EQ(g_allocations.load() - before, 0) << name;
    EXPECT_GT(sum, 0.0) << name;  // the calls did run
  }
}

}  // namespace
}  // namespace ergopop::studies
