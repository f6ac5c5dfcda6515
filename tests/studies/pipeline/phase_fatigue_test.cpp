// The fatigue of one worker over a task of phases (studies/pipeline/phase_fatigue.hpp, the closed form over
// cycles) against a second algorithm: the whole task expanded into its piecewise-constant steps, cycle after
// cycle, and evaluated by the models' own closed forms step by step (models::MaRecoveryModel::endurance_s and
// capacity; recovery rate 0 for "ma"), on random profiles of holds, rests and a recorded motion; and hand
// calculations for exhaustion exactly at a cycle boundary, a cycle without load and f ≥ 1 at the first step.
#include "studies/pipeline/phase_fatigue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "models/fatigue_model.hpp"
#include "models/ma_recovery_model.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "tests/studies/pipeline/phase_study_text.hpp"

namespace ergopop::studies {
namespace {

using testing::hold;
using testing::phase_joints;
using testing::rest;

Study study_of(const std::string& phases, const std::string& cycle, const std::string& model,
               double interval_s) {
  return testing::phase_study(phases, cycle, model, interval_s);
}

struct Expected {
  double endurance_s;
  std::vector<double> capacity;
};

// The second algorithm: the whole task's steps, and the model's closed forms on them.
Expected expanded(const Study& study, const PhaseTaskModel& model, const TorqueCoefficients& body,
                  double strength_nm, double resistance_min, bool recovers,
                  const std::vector<double>& times) {
  const std::vector<models::LoadSegment> history = testing::expanded_history(study, model, body, strength_nm);
  const models::MaRecoveryModel ma(resistance_min, recovers ? models::kMaRecoveryRatePerMin : 0.0);
  Expected e{ma.endurance_s(history), std::vector<double>(times.size())};
  ma.capacity(history, times, e.capacity);
  return e;
}

// Returns whether the worker is exhausted within the task.
bool expect_same(const Study& study, double strength_nm, double resistance_min, double stature_m,
                 double mass_kg, const std::string& what) {
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseFatigueEvaluator evaluator(study, model, times);
  std::vector<CycleProbe> probes(evaluator.probe_count());
  std::vector<double> capacity(times.size());
  const TorqueCoefficients body = body_factors(stature_m, mass_kg);
  const ShiftOutcome got = evaluator.evaluate(0, body, strength_nm, resistance_min, probes, capacity);
  const Expected want = expanded(study, model, body, strength_nm, resistance_min, model.recovers(0), times);
  if (std::isinf(want.endurance_s)) {
    EXPECT_TRUE(std::isinf(got.endurance_s)) << what << " got " << got.endurance_s;
  } else {
    EXPECT_NEAR(got.endurance_s, want.endurance_s, 1e-7 * (1.0 + want.endurance_s)) << what;
    const double cycle = std::floor(want.endurance_s / model.cycle_s()) + 1.0;
    // At a cycle boundary either side is the same instant.
    EXPECT_TRUE(got.exhausted_cycle == cycle || std::abs(got.exhausted_cycle - cycle) == 1.0)
        << what << " cycle " << got.exhausted_cycle << " vs " << cycle;
  }
  for (std::size_t t = 0; t < times.size(); ++t) {
    if (want.endurance_s < times[t] - 1e-7) {
      EXPECT_EQ(capacity[t], kExhaustedCapacity) << what << " t=" << times[t];
    } else if (want.endurance_s > times[t] + 1e-7) {
      EXPECT_NEAR(capacity[t], want.capacity[t], 1e-9) << what << " t=" << times[t];
    }
  }
  return std::isfinite(want.endurance_s);
}

TEST(PhaseFatigue, RandomProfilesMatchTheExpandedHistory) {
  std::mt19937_64 random(20261216);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::string clip = testing::swing_clip_file("ergopop_phase_fatigue_clip");
  int exhausted = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::string phases;
    const int count = 1 + static_cast<int>(u(random) * 4);
    for (int p = 0; p < count; ++p) {
      const double pick = u(random);
      if (pick < 0.45)
        phases += hold(1.0 + 20.0 * u(random), 5.0 + 40.0 * u(random), 10.0 + 100.0 * u(random));
      else if (pick < 0.75)
        phases += rest(0.5 + 10.0 * u(random));
      else
        phases += "    - motion: {file: " + clip + "}\n";
    }
    if (phases.find("hold") == std::string::npos && phases.find("motion") == std::string::npos)
      phases += hold(5.0, 20.0, 60.0);
    const bool shift = u(random) < 0.5;
    std::ostringstream cycle;
    if (shift)
      cycle << "  cycle: {shift_s: " << 30.0 + 600.0 * u(random) << "}\n";
    else
      cycle << "  cycle: {repeat: " << 1 + static_cast<int>(u(random) * 40) << "}\n";
    const std::string model = u(random) < 0.5 ? "ma" : "ma_recovery";
    const Study study = study_of(phases, cycle.str(), model, 7.0 + 20.0 * u(random));
    const PhaseTaskModel task(study);
    // Strength around the cycle's peak torque, from far below (exhausted early) to far above.
    const double strength = task.reference_peak_torque_nm(0) * (0.8 + 6.0 * u(random));
    const double resistance = 0.3 + 3.0 * u(random);
    exhausted += expect_same(study, strength, resistance, 1.6 + 0.3 * u(random), 55.0 + 40.0 * u(random),
                             "trial " + std::to_string(trial) + " (" + model + ")")
                     ? 1
                     : 0;
  }
  // Both outcomes are exercised.
  EXPECT_GT(exhausted, 10);
  EXPECT_LT(exhausted, 50);
}

// Hand calculation: one 10 s hold of f = 0.5 repeated (ma, no rest): HS = exp(−f t / (60 m)) reaches f at
// T = 60 m ln(1/f)/f; with m = T f / (60 ln 2) for T = 30 s the worker is exhausted exactly at the end of
// the third cycle.
TEST(PhaseFatigue, ExhaustionExactlyAtACycleBoundary) {
  const Study study = study_of(hold(10.0, 30.0, 60.0), "  cycle: {repeat: 6}\n", "ma", 10.0);
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseFatigueEvaluator evaluator(study, model, times);
  const double f = 0.5;
  const double strength = model.reference_peak_torque_nm(0) / f;
  const double m = 30.0 * f / (60.0 * std::log(2.0));
  std::vector<CycleProbe> probes(evaluator.probe_count());
  std::vector<double> capacity(times.size());
  const ShiftOutcome got = evaluator.evaluate(0, body_factors(1.759, 78.9), strength, m, probes, capacity);
  EXPECT_NEAR(got.endurance_s, 30.0, 1e-9);
  EXPECT_TRUE(got.exhausted_cycle == 3.0 || got.exhausted_cycle == 4.0) << got.exhausted_cycle;
  EXPECT_NEAR(capacity[1], std::exp(-f * 10.0 / (60.0 * m)), 1e-12);  // t = 10 s: 2^(−1/3)
  EXPECT_NEAR(capacity[1], std::pow(2.0, -1.0 / 3.0), 1e-12);
  EXPECT_EQ(capacity[4], kExhaustedCapacity);  // t = 40 s
}

// A rest-only cycle: nothing ever loads the joint, so the capacity stays 1 and nobody is exhausted
// (a published, posture-independent strength: a calibrated one needs a loaded posture).
TEST(PhaseFatigue, RestOnlyCycleNeverExhausts) {
  std::string text = "name: t\ntask:\n  reporting_interval_s: 5\n  phases:\n" + rest(10.0) +
                     "  cycle: {repeat: 3}\n" + phase_joints("ma_recovery");
  text.replace(
      text.find("{model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3, cv: 0.2}"),
      std::string("{model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3, cv: 0.2}")
          .size(),
      "{model: harbo_2012, action: shoulder_abduction}");
  text.replace(text.find("joint: right_shoulder_flexion"), 29, "joint: right_shoulder_abduction");
  text.replace(text.find("joints:"), 7,
               "  age_years: {male: {min: 20, max: 60}, female: {min: 20, max: 60}}\njoints:");
  const Study study = parse_study(text, "t.yaml");
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseFatigueEvaluator evaluator(study, model, times);
  std::vector<CycleProbe> probes(evaluator.probe_count());
  std::vector<double> capacity(times.size());
  const ShiftOutcome got = evaluator.evaluate(0, body_factors(1.759, 78.9), 50.0, 1.0, probes, capacity);
  EXPECT_TRUE(std::isinf(got.endurance_s));
  EXPECT_TRUE(std::isinf(got.exhausted_cycle));
  for (double c : capacity) EXPECT_EQ(c, 1.0);
}

// f ≥ 1 in the first step: the load cannot be held at all (endurance 0, cycle 1); HS at t = 0 is 1 (nobody
// is exhausted before the task starts), every later time is exhausted.
TEST(PhaseFatigue, LoadAboveStrengthAtTheFirstStep) {
  const Study study =
      study_of(hold(10.0, 30.0, 60.0) + rest(5.0), "  cycle: {repeat: 4}\n", "ma_recovery", 15.0);
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseFatigueEvaluator evaluator(study, model, times);
  std::vector<CycleProbe> probes(evaluator.probe_count());
  std::vector<double> capacity(times.size());
  const double strength = 0.5 * model.reference_peak_torque_nm(0);
  const ShiftOutcome got = evaluator.evaluate(0, body_factors(1.759, 78.9), strength, 1.0, probes, capacity);
  EXPECT_EQ(got.endurance_s, 0.0);
  EXPECT_EQ(got.exhausted_cycle, 1.0);
  EXPECT_EQ(capacity[0], 1.0);
  for (std::size_t t = 1; t < times.size(); ++t) EXPECT_EQ(capacity[t], kExhaustedCapacity);
}

}  // namespace
}  // namespace ergopop::studies
