// Percent capable (studies/runs/percent_capable.hpp) against an independent route: for a population of one
// body (fixed stature and mass), ages uniform on [20, 65] and Harbo 2012's isometric elbow flexion
// (mean(a) = −23.8 − 0.13·a + 22·H + 0.51·M, residual SD 12.3 N·m), the share capable is
// (1/45)·∫ Φ((mean(a) − |τ|)/12.3) da, integrated here by Simpson's rule.
#include "studies/runs/percent_capable.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "studies/input/reporting_times.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/phase_fatigue.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/static_task_model.hpp"

namespace ergopop::studies {
namespace {

const std::string kStudy = R"(name: elbow_hold
task:
  duration_s: 60
  reporting_interval_s: 30
  state:
    posture_deg: {right_shoulder_flexion: 30, right_elbow_flexion: 90}
    loads:
      - {point: right_hand, force_n: [0, 0, -150]}
population:
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
  age_years: {male: {min: 20, max: 65}}
joints:
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: harbo_2012, action: elbow_flexion}
workers: 200000
seed: 11
)";

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double harbo_mean_nm(double age) { return -23.8 - 0.13 * age + 22.0 * 1.759 + 0.51 * 78.9; }

// The share capable of |τ| by the integral over age (Simpson's rule on [20, 65]).
double share_capable(double torque_nm) {
  const int intervals = 1000;
  const double h = 45.0 / intervals;
  double sum = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double weight = (i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += weight * normal_cdf((harbo_mean_nm(20.0 + i * h) - torque_nm) / 12.3);
  }
  return sum * h / 3.0 / 45.0;
}

TEST(PercentCapable, EqualsTheIntegralOverAgeOfTheNormalTail) {
  const Study study = parse_study(kStudy, "elbow_hold.yaml");
  const StaticTaskModel model(study);
  const double torque_nm = std::abs(model.joints()[0].reference_torque_nm);
  const auto mean_nm = harbo_mean_nm;
  const double expected = share_capable(torque_nm);
  ASSERT_GT(expected, 0.2);  // a load that splits the population: the comparison means something
  ASSERT_LT(expected, 0.9);
  const std::vector<CapableJoint> capable = percent_capable(study, model, study.workers);
  ASSERT_EQ(capable.size(), 1U);
  EXPECT_EQ(capable[0].model, "harbo_2012");
  // Monte Carlo SD √(p(1−p)/N) ≈ 0.0011 at N = 200000.
  EXPECT_NEAR(capable[0].fraction_capable, expected, 0.005);
  // The median strength is that of the median age, 42.5 years (the strength is linear in age, z symmetric).
  EXPECT_NEAR(capable[0].strength_p50_nm, mean_nm(42.5), 0.2);
  EXPECT_NEAR(capable[0].torque_p50_nm, torque_nm, 1e-9);
}

// A task of phases: the 150 N hold of kStudy between a lighter one (60 N) and a rest. Each worker's worst
// step is the 150 N hold (one body, one Harbo strength for every step), so the share capable is the same
// integral at the held posture's torque, and the required torque that torque for every worker.
TEST(PercentCapable, OverACycleIsThatOfTheWorstStep) {
  const Study held = parse_study(kStudy, "elbow_hold.yaml");
  const double torque_nm = std::abs(StaticTaskModel(held).joints()[0].reference_torque_nm);
  std::string text = kStudy;
  const std::string task = text.substr(text.find("task:"), text.find("population:") - text.find("task:"));
  text.replace(text.find(task), task.size(), R"(task:
  phases:
    - hold: {duration_s: 20, state: {posture_deg: {right_shoulder_flexion: 30, right_elbow_flexion: 90},
             loads: [{point: right_hand, force_n: [0, 0, -60]}]}}
    - hold: {duration_s: 10, state: {posture_deg: {right_shoulder_flexion: 30, right_elbow_flexion: 90},
             loads: [{point: right_hand, force_n: [0, 0, -150]}]}}
    - rest: {duration_s: 5}
  cycle: {repeat: 2}
  reporting_interval_s: 35
)");
  const Study study = parse_study(text, "elbow_phases.yaml");
  const PhaseTaskModel model(study);
  ASSERT_EQ(model.step_count(), 3U);
  EXPECT_NEAR(model.reference_peak_torque_nm(0), torque_nm, 1e-9);
  const std::vector<double> times_s = reporting_times(study.task);
  const PhaseFatigueEvaluator phases(study, model, times_s);
  const std::vector<CapableJoint> capable = percent_capable_over_cycle(study, phases, study.workers);
  ASSERT_EQ(capable.size(), 1U);
  EXPECT_NEAR(capable[0].fraction_capable, share_capable(torque_nm), 0.005);  // 4.5 Monte Carlo SD
  EXPECT_NEAR(capable[0].torque_p50_nm, torque_nm, 1e-9);
  EXPECT_NEAR(capable[0].torque_p95_nm, torque_nm, 1e-9);
  EXPECT_NEAR(capable[0].strength_p50_nm, harbo_mean_nm(42.5), 0.2);
}

TEST(PercentCapable, CalibratedStudiesHaveNone) {
  const Study study = resolve_study("drilling");
  EXPECT_TRUE(percent_capable(study, StaticTaskModel(study), 1000).empty());
}

}  // namespace
}  // namespace ergopop::studies
