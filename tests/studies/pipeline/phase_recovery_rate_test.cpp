// A joint's own recovery rate (recovery_rate_per_min, "ma_recovery") acts in the rests of a task of phases,
// as on the held posture's route (studies/pipeline/joint_fatigue_evaluator.hpp); by hand from the closed
// forms of models/ma_recovery_model.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "models/ma_recovery_model.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/phase_fatigue.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "tests/studies/pipeline/phase_study_text.hpp"

namespace ergopop::studies {
namespace {

// A 10 s hold of 30 N at 60° of shoulder flexion then a 20 s rest, reported every 10 s; `rate_line` sets
// the joint's recovery rate or not.
Study study_with(const std::string& rate_line) {
  return testing::phase_study(testing::hold(10.0, 30.0, 60.0) + testing::rest(20.0), "  cycle: {repeat: 1}\n",
                              "ma_recovery", 10.0, rate_line);
}

// The capacity at the rest's end (t = 30 s) of a worker holding f = 0.25 with m = 1 min.
double capacity_after_rest(const Study& study) {
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseFatigueEvaluator evaluator(study, model, times);
  std::vector<CycleProbe> probes(evaluator.probe_count());
  std::vector<double> capacity(times.size());
  const double strength_nm = model.reference_peak_torque_nm(0) / 0.25;
  (void)evaluator.evaluate(0, body_factors(1.759, 78.9), strength_nm, 1.0, probes, capacity);
  EXPECT_EQ(times.back(), 30.0);
  return capacity.back();
}

TEST(PhaseRecoveryRate, TheJointsOwnRateActsInRest) {
  // After the hold: c = exp(−0.25·10/60) = 0.959189; after 20 s of rest at R min⁻¹:
  // 1 − (1 − c)·exp(−R·20/60): R = 1.2 gives 0.972644, Ma et al.'s 2.4 gives 0.981663.
  const double held = std::exp(-0.25 * 10.0 / 60.0);
  const double own = capacity_after_rest(study_with("    recovery_rate_per_min: 1.2\n"));
  EXPECT_NEAR(own, 1.0 - (1.0 - held) * std::exp(-1.2 * 20.0 / 60.0), 1e-12);
  EXPECT_NEAR(own, 0.972644, 1e-6);
  const double fallback = capacity_after_rest(study_with(""));
  EXPECT_NEAR(fallback, 1.0 - (1.0 - held) * std::exp(-models::kMaRecoveryRatePerMin * 20.0 / 60.0), 1e-12);
  EXPECT_NEAR(fallback, 0.981663, 1e-6);
}

}  // namespace
}  // namespace ergopop::studies
