// A study's recovery_rate_per_min reaches the "ma_recovery" evaluator: near zero, rests restore nothing and a
// worker is exhausted after the paper's MET of work time (eq. 3, MET = −m ln f / f, counted over the work
// phases only); very fast, every rest restores the capacity and a load the worker holds for one work phase
// is held for ever; unset, the default 2.4 min⁻¹ is used.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "studies/input/study_parser.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/pipeline/static_task_model.hpp"

namespace ergopop::studies {
namespace {

double endurance_s(const Study& study, double f, double m) {
  const StaticTaskModel model(study);
  const std::vector<JointFatigueEvaluator> evaluators = make_joint_fatigue_evaluators(study, model);
  const JointFatigueEvaluator& e = evaluators.front();
  std::vector<models::LoadSegment> scratch(e.history_size());
  std::vector<double> capacity(e.time_count());
  return e.evaluate(f, m, scratch, capacity);
}

Study with_rate(std::optional<double> rate) {
  Study study = resolve_study("drilling_work_rest");  // work 30 s, rest 10 s, ma_recovery
  study.joints.front().recovery_rate_per_min = rate;
  return study;
}

TEST(RecoveryRateOverride, SlowRecoveryCountsOnlyTheWorkTime) {
  const double f = 0.5;
  const double m = 1.0;                                 // min
  const double met_s = -m * std::log(f) / f * 60.0;     // 83.18 s of work
  const double full_cycles = std::floor(met_s / 30.0);  // 2 work phases of 30 s, then 23.18 s
  const double expected = full_cycles * 40.0 + (met_s - full_cycles * 30.0);
  // R = 1e-3 min⁻¹ restores 1 − exp(−1e-3 · 10/60) ≈ 1.7e-4 of the lost capacity per rest.
  EXPECT_NEAR(endurance_s(with_rate(1e-3), f, m), expected, 0.05);
}

TEST(RecoveryRateOverride, FastRecoveryHoldsForEverAndTheDefaultIs24) {
  // f = 0.3, m = 1 min: one work phase of 30 s leaves exp(−0.3 · 0.5) = 0.86 > f; with R = 100 min⁻¹ each
  // rest restores all but exp(−100/6) of the loss, so the worker never reaches the load.
  EXPECT_FALSE(std::isfinite(endurance_s(with_rate(100.0), 0.3, 1.0)));
  EXPECT_EQ(endurance_s(with_rate(std::nullopt), 0.6, 0.8), endurance_s(with_rate(2.4), 0.6, 0.8));
  EXPECT_NE(endurance_s(with_rate(1.0), 0.6, 0.8), endurance_s(with_rate(2.4), 0.6, 0.8));
}

}  // namespace
}  // namespace ergopop::studies
