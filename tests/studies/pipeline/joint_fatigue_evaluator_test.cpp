// The per-joint fatigue evaluation under a task's load history, against routes that do not use it:
// hand recurrences of the Ma closed forms with recovery, the paper's eq. 3, the 3CC's own CVODE
// integration (bounding the tabulation error) and its closed-form sustained endurance.
#include "studies/pipeline/joint_fatigue_evaluator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/fatigue_model_registry.hpp"
#include "models/ma_recovery_model.hpp"
#include "models/three_compartment_model.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/pipeline/task_load_history.hpp"

namespace ergopop::studies {
namespace {

using models::MuscleGroup;

constexpr double kRecoveryPerMin = 2.4;  // Ma et al. 2010, models/ma_recovery_model.hpp

TaskSpec drilling_task(std::optional<WorkRestSchedule> schedule) {
  TaskSpec task;
  task.duration_s = 180;  // the paper's drilling case
  task.reporting_interval_s = 30;
  task.schedule = schedule;
  return task;
}

struct Outcome {
  double endurance_s;
  std::vector<double> capacity;
};

Outcome evaluate(const JointFatigueEvaluator& e, double f, double m_min) {
  std::vector<models::LoadSegment> scratch(e.history_size());
  Outcome o{0.0, std::vector<double>(e.time_count())};
  o.endurance_s = e.evaluate(f, m_min, scratch, o.capacity);
  return o;
}

TEST(TaskLoadHistory, CyclesCoverTheHorizonExactly) {
  const std::vector<models::LoadSegment> h = unit_load_history(drilling_task(WorkRestSchedule{30, 10}));
  // 1800 s = 45 cycles of 40 s: 90 segments, alternately load 1 and rest.
  ASSERT_EQ(h.size(), 90U);
  double total = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    total += h[i].duration_s;
    EXPECT_EQ(h[i].relative_load, i % 2 == 0 ? 1.0 : 0.0);
  }
  EXPECT_DOUBLE_EQ(total, 1800.0);
  // 1800 s is not a multiple of 35 s: 51 cycles cut at 1800 = 51·35 + 15, the last work lasting 15 s.
  const std::vector<models::LoadSegment> cut = unit_load_history(drilling_task(WorkRestSchedule{25, 10}));
  ASSERT_EQ(cut.size(), 103U);
  EXPECT_DOUBLE_EQ(cut.back().duration_s, 15.0);
  EXPECT_EQ(cut.back().relative_load, 1.0);
  // Sustained: one segment of 10 T.
  const std::vector<models::LoadSegment> held = unit_load_history(drilling_task(std::nullopt));
  ASSERT_EQ(held.size(), 1U);
  EXPECT_DOUBLE_EQ(held[0].duration_s, 1800.0);
}

TEST(TaskLoadHistory, RejectsAScheduleWithoutWork) {
  try {
    (void)unit_load_history(drilling_task(WorkRestSchedule{0, 10}));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("work_s > 0"), std::string::npos) << e.what();
  }
}

// Hand recurrence of the closed forms (models/ma_recovery_model.hpp): work c·exp(−f τ/m), rest
// 1 − (1 − c)·exp(−R τ), sampled every 30 s; drill 30 s, rest 10 s.
TEST(JointFatigueEvaluator, MaRecoveryScheduleMatchesTheHandRecurrence) {
  const TaskSpec task = drilling_task(WorkRestSchedule{30, 10});
  const std::vector<double> times = reporting_times(task);
  const JointFatigueEvaluator e("test: joint 'shoulder'", "ma_recovery", MuscleGroup::shoulder, task, times);
  const double f = 0.3047;  // the paper's mean shoulder load (drilling calibration)
  const double m_s = 0.7562 * 60;
  const double r_s = kRecoveryPerMin / 60;
  const Outcome o = evaluate(e, f, 0.7562);
  // Capacity at t by stepping 1-s slices of the cycle (work in [40k, 40k+30), rest otherwise).
  for (std::size_t i = 0; i < times.size(); ++i) {
    double c = 1.0;
    for (int s = 0; s < static_cast<int>(times[i]); ++s)
      c = (s % 40) < 30 ? c * std::exp(-f / m_s) : 1.0 - (1.0 - c) * std::exp(-r_s);
    EXPECT_NEAR(o.capacity[i], c, 1e-12) << "t = " << times[i];
  }
  // The cyclic fixed point c* = (1 − b)/(1 − ab) at the start of each work phase stays above f after a
  // work phase (c*·a = 0.597 > 0.3047): this worker is never exhausted.
  const double a = std::exp(-f * 30 / m_s);
  const double b = std::exp(-r_s * 10);
  ASSERT_GT((1 - b) / (1 - a * b) * a, f);
  EXPECT_EQ(o.endurance_s, models::kNeverExhausted);
}

TEST(JointFatigueEvaluator, MaRecoveryEnduranceInTheSecondWorkPhase) {
  const TaskSpec task = drilling_task(WorkRestSchedule{30, 10});
  const JointFatigueEvaluator e("test", "ma_recovery", MuscleGroup::shoulder, task, reporting_times(task));
  // The paper's weak worker (S − σ, m̄ − σ): f = 0.3963, m = 0.3215 min. Survives the first 30 s
  // (eq. 3 gives 45.1 s), recovers 10 s, and fails in the second phase when c1·exp(−f τ/m) = f.
  const double f = 0.3963;
  const double m_s = 0.3215 * 60;
  const double c_after_work = std::exp(-f * 30 / m_s);
  const double c_after_rest = 1 - (1 - c_after_work) * std::exp(-kRecoveryPerMin / 60 * 10);
  const double expected = 40 + m_s * std::log(c_after_rest / f) / f;  // 67.11 s
  EXPECT_NEAR(evaluate(e, f, 0.3215).endurance_s, expected, 1e-9);
  EXPECT_NEAR(expected, 67.11, 0.01);
}

// The settled-cycle shortcut for workers who never fail gives what walking the whole horizon gives.
TEST(JointFatigueEvaluator, MaRecoveryEnduranceEqualsTheModelOverTheWholeHorizon) {
  const TaskSpec task = drilling_task(WorkRestSchedule{30, 10});
  const JointFatigueEvaluator e("test", "ma_recovery", MuscleGroup::shoulder, task, reporting_times(task));
  const std::vector<models::LoadSegment> unit = unit_load_history(task);
  int never = 0;
  int finite = 0;
  for (double f = 0.05; f < 1.0; f += 0.0137) {
    for (double m_min = 0.1; m_min < 3.0; m_min += 0.097) {
      std::vector<models::LoadSegment> history(unit.size());
      scale_history(unit, f, history);
      const double expected = models::MaRecoveryModel(m_min).endurance_s(history);
      EXPECT_EQ(evaluate(e, f, m_min).endurance_s, expected) << "f " << f << " m " << m_min;
      (std::isfinite(expected) ? finite : never) += 1;
    }
  }
  EXPECT_GT(never, 100);  // both cases are exercised
  EXPECT_GT(finite, 100);
}

TEST(JointFatigueEvaluator, SustainedMaIsTheClosedForm) {
  const TaskSpec task = drilling_task(std::nullopt);
  const std::vector<double> times = reporting_times(task);
  const JointFatigueEvaluator e("test", "ma", MuscleGroup::shoulder, task, times);
  // Eq. 3: MET = −m ln f / f; eq. 2: HS/HS_max = exp(−f t/m).
  const Outcome o = evaluate(e, 0.3047, 0.7562);
  EXPECT_NEAR(o.endurance_s, -0.7562 * 60 * std::log(0.3047) / 0.3047, 1e-9);
  for (std::size_t i = 0; i < times.size(); ++i)
    EXPECT_NEAR(o.capacity[i], std::exp(-0.3047 * times[i] / (0.7562 * 60)), 1e-12);
  // The paper's table "Normalized shoulder joint strength": 30.1 % at 180 s (within 0.6 points).
  EXPECT_NEAR(o.capacity.back(), 0.301, 0.006);
  // Beyond the 1800-s horizon: never exhausted within it.
  EXPECT_EQ(evaluate(e, 0.02, 2.0).endurance_s, models::kNeverExhausted);
}

TEST(JointFatigueEvaluator, LoadsAtOrAboveStrengthCannotBeHeld) {
  const TaskSpec task = drilling_task(WorkRestSchedule{30, 10});
  for (const char* name : {"ma", "ma_recovery", "three_compartment"}) {
    const JointFatigueEvaluator e("test", name, MuscleGroup::shoulder, task, reporting_times(task));
    EXPECT_EQ(evaluate(e, 1.0, 0.7562).endurance_s, 0.0) << name;
    // Zero strength: f = ∞, no throw.
    const Outcome o = evaluate(e, std::numeric_limits<double>::infinity(), 0.7562);
    EXPECT_EQ(o.endurance_s, 0.0) << name;
    EXPECT_EQ(o.capacity.front(), 1.0) << name;
  }
}

// The 3CC table against the model's own CVODE integration at the midpoints between table loads,
// where linear interpolation errs most.
void expect_table_close_to_integration(const char* name, std::optional<WorkRestSchedule> schedule,
                                       double capacity_tolerance, double endurance_tolerance) {
  const TaskSpec task = drilling_task(schedule);
  const std::vector<double> times = reporting_times(task);
  const JointFatigueEvaluator e("test", name, MuscleGroup::shoulder, task, times);
  models::FatigueModelParameters p;
  p.three_compartment = models::three_compartment_parameters(models::ThreeCompartmentRegion::shoulder);
  const auto direct = models::make_fatigue_model(name, p);
  double worst_capacity = 0;
  double worst_endurance = 0;
  for (std::size_t k = 0; k + 1 < kTableLoads; k += 4) {
    const double f = kTableMaxLoad * (static_cast<double>(k) + 0.5) / static_cast<double>(kTableLoads - 1);
    std::vector<models::LoadSegment> history = unit_load_history(task);
    scale_history(history, f, history);
    std::vector<double> capacity(times.size());
    direct->capacity(history, times, capacity);
    const double endurance_s = direct->endurance_s(history);
    const Outcome o = evaluate(e, f, 1.0);
    for (std::size_t t = 0; t < times.size(); ++t)
      worst_capacity = std::max(worst_capacity, std::abs(o.capacity[t] - capacity[t]));
    // Endurances that decide the reported fractions (within the task) must agree.
    if (endurance_s < 2 * task.duration_s) {
      ASSERT_TRUE(std::isfinite(o.endurance_s)) << name << " f = " << f;
      const double error = std::abs(o.endurance_s - endurance_s) / endurance_s;
      worst_endurance = std::max(worst_endurance, error);
    }
  }
  EXPECT_LT(worst_capacity, capacity_tolerance) << name;
  EXPECT_LT(worst_endurance, endurance_tolerance) << name;
  std::cout << name << (schedule ? " (30/10 s)" : " (sustained)") << ": worst capacity error "
            << worst_capacity << ", worst relative endurance error " << worst_endurance << "\n";
}

TEST(JointFatigueEvaluator, ThreeCompartmentTableBoundsItsInterpolationError) {
  // Measured: capacity 1.3e-4 and 4.5e-5, endurance 3.1e-4 and 1.6e-4 (relative).
  expect_table_close_to_integration("three_compartment", std::nullopt, 5e-4, 2e-3);
  expect_table_close_to_integration("three_compartment_r", WorkRestSchedule{30, 10}, 5e-4, 2e-3);
}

// Sustained 3CC: the closed form with finite gains (models/three_compartment_model.hpp).
TEST(JointFatigueEvaluator, SustainedThreeCompartmentMatchesItsClosedForm) {
  const TaskSpec task = drilling_task(std::nullopt);
  const JointFatigueEvaluator e("test", "three_compartment", MuscleGroup::elbow, task, reporting_times(task));
  const auto p = models::three_compartment_parameters(models::ThreeCompartmentRegion::elbow);
  for (double f : {0.2, 0.3047, 0.5, 0.8}) {
    const double expected = models::three_compartment_sustained_endurance_finite_gain_s(p, f);
    EXPECT_NEAR(evaluate(e, f, 1.0).endurance_s, expected, 5e-3 * expected) << "f = " << f;
  }
  // Below R/(F + R) = 0.0934 (elbow) the load is held forever.
  EXPECT_EQ(evaluate(e, 0.05, 1.0).endurance_s, models::kNeverExhausted);
}

TEST(JointFatigueEvaluator, ErrorsNameTheJointAndTheModel) {
  const TaskSpec task = drilling_task(std::nullopt);
  const std::vector<double> times = reporting_times(task);
  try {
    const JointFatigueEvaluator e("study.yaml: joint 'back'", "three_compartment", MuscleGroup::general, task,
                                  times);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("study.yaml: joint 'back': fatigue_model 'three_compartment'"), std::string::npos)
        << what;
    EXPECT_NE(what.find("muscle group 'general'"), std::string::npos) << what;
  }
  try {
    const JointFatigueEvaluator e("study.yaml: joint 'x'", "hill", MuscleGroup::shoulder, task, times);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of: ma, ma_recovery"), std::string::npos) << e.what();
  }
  const JointFatigueEvaluator ok("test", "ma", MuscleGroup::shoulder, task, times);
  EXPECT_THROW((void)evaluate(ok, 0.3, 0.0), std::invalid_argument);  // m must be > 0
  EXPECT_THROW((void)evaluate(ok, -0.1, 0.7), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::studies
