// The three-compartment models over a task of phases (studies/pipeline/phase_compartment_fatigue.hpp, the
// ideal-gain reduction evaluated cycle by cycle) against
//   - the reduction's closed form for a sustained load (models::three_compartment_sustained_endurance_s),
//   - the full 3CC integrated by CVODE on the expanded history (models::ThreeCompartmentModel, finite gains
//     L_D = L_R = 10 s⁻¹): the reduction's error, the finite-gain lag, is of order F/L_D,
//   - a second algorithm for the reduction itself: its step map applied frame by frame over the whole
//     expanded task, no cycle algebra,
//   - the analytic recovery of a rest under 3CC-r (rate R·r) and the original 3CC (rate R);
// and the eight-lane route bitwise against the per-worker one, without allocation.
#include "studies/pipeline/phase_compartment_fatigue.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "models/fatigue_model.hpp"
#include "models/three_compartment_model.hpp"
#include "models/three_compartment_parameters.hpp"
#include "studies/input/input_error.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/worker_sampler.hpp"
#include "tests/studies/pipeline/compartment_reduction.hpp"
#include "tests/studies/pipeline/phase_study_text.hpp"
#include "tests/support/counting_operator_new.hpp"

namespace ergopop::studies {
namespace {

const TorqueCoefficients kReferenceBody = body_factors(1.759, 78.9);

using testing::hold;
using testing::rest;

Study study_of(const std::string& phases, const std::string& cycle, const std::string& model,
               double interval_s) {
  return testing::phase_study(phases, cycle, model, interval_s);
}

models::ThreeCompartmentParameters shoulder() {
  return models::three_compartment_parameters(models::ThreeCompartmentRegion::shoulder);
}

struct Evaluated {
  ShiftOutcome outcome;
  std::vector<double> capacity;
};

Evaluated evaluate(const Study& study, const PhaseTaskModel& model, double strength_nm) {
  const std::vector<double> times = reporting_times(study.task);
  const PhaseCompartmentFatigueEvaluator evaluator(study, model, times);
  std::vector<CycleProbe> probes(evaluator.probe_count());
  Evaluated e{{}, std::vector<double>(times.size())};
  e.outcome = evaluator.evaluate(0, kReferenceBody, strength_nm, probes, e.capacity);
  return e;
}

// The whole task's steps, cycle after cycle, as relative loads of the reference body.
std::vector<models::LoadSegment> expanded_history(const Study& study, const PhaseTaskModel& model,
                                                  double strength_nm) {
  return testing::expanded_history(study, model, kReferenceBody, strength_nm);
}

// The second algorithm for the reduction: the expanded history segment by segment
// (tests/studies/pipeline/compartment_reduction.hpp).
Evaluated reduced_expanded(const std::vector<models::LoadSegment>& history, const std::vector<double>& times,
                           const models::ThreeCompartmentParameters& p, double rest_multiplier) {
  testing::ReducedOutcome e = testing::reduced_expanded(history, times, p, rest_multiplier);
  return {e.outcome, std::move(e.capacity)};
}

// Analytic identity: a sustained hold from fresh, repeated back to back (a cycle without rest is one
// continuous hold), exhausts at models::three_compartment_sustained_endurance_s — the same reduction's
// closed form — for both variants (rest never occurs) and loads from near the threshold R/(F + R) = 0.0845
// to 0.9.
TEST(PhaseCompartmentFatigue, SustainedHoldMatchesTheClosedForm) {
  for (const std::string model_name : {"three_compartment", "three_compartment_r"}) {
    const Study study = study_of(hold(40.0, 30.0, 70.0), "  cycle: {repeat: 100}\n", model_name, 40.0);
    const PhaseTaskModel model(study);
    for (const double f : {0.1, 0.2, 0.3047, 0.5, 0.9}) {
      const double strength = model.reference_peak_torque_nm(0) / f;
      const double want = models::three_compartment_sustained_endurance_s(shoulder(), f);
      const Evaluated got = evaluate(study, model, strength);
      EXPECT_NEAR(got.outcome.endurance_s, want, 1e-9 * want) << model_name << " f=" << f;
      EXPECT_EQ(got.outcome.exhausted_cycle, std::floor(want / 40.0) + 1.0) << model_name << " f=" << f;
    }
  }
}

// A motion of 2 s and a rest of 3 s, 36 cycles (3 min): the worker's capacity at every reporting time and
// the endurance against CVODE on the full 3CC (finite gains) and against the frame-by-frame reduction.
// Tolerances: the reduction vs itself 1e-9 (rounding of ~4000 steps); vs CVODE the finite gains' lag,
// 1.25·(F/L_D)·(f_peak + 1 − c) in capacity (F/L_D = 0.18 %, models/three_compartment_parameters.hpp; the
// measured gap shrinks as 1/L_D: 8.1e-4, 7.9e-5, 1.1e-6 at t = 180 s for L_D = 10, 100, 1000 s⁻¹, peak 0.5),
// and 0.5 % in endurance (measured ≤ 0.12 %).
TEST(PhaseCompartmentFatigue, MotionAndRestAgainstCvodeAndTheExpandedReduction) {
  const std::string clip = testing::swing_clip_file("ergopop_phase_compartment_clip");
  for (const std::string model_name : {"three_compartment", "three_compartment_r"}) {
    const bool with_r = model_name == "three_compartment_r";
    const Study study = study_of("    - motion: {file: " + clip + "}\n" + rest(3.0),
                                 "  cycle: {repeat: 36}\n", model_name, 7.0);
    const PhaseTaskModel model(study);
    const std::vector<double> times = reporting_times(study.task);
    const models::ThreeCompartmentModel cvode(shoulder(),
                                              with_r ? models::ThreeCompartmentModel::Variant::rest_multiplier
                                                     : models::ThreeCompartmentModel::Variant::original);
    int exhausted = 0;
    // The finite gains' lag, with a quarter of margin: M_F trails the reduction by F·f/L_D within a motion
    // (M_A follows f ~1/L_D late) and by F/L_D of the fatigue accumulated (M_A settles at f·L_D/(L_D + F)).
    const double lag = 1.25 * shoulder().fatigue_rate_per_s / shoulder().development_gain_per_s;
    // Peak loads from 0.5 (never exhausted) to 1.2 (exhausted at the first frame above the strength).
    for (const double peak : {0.5, 0.7, 0.9, 1.2}) {
      const double strength = model.reference_peak_torque_nm(0) / peak;
      const Evaluated got = evaluate(study, model, strength);
      const std::vector<models::LoadSegment> history = expanded_history(study, model, strength);
      const Evaluated reduced =
          reduced_expanded(history, times, shoulder(), with_r ? shoulder().rest_recovery_multiplier : 1.0);
      std::vector<double> full(times.size());
      cvode.capacity(history, times, full);
      const double full_endurance = cvode.endurance_s(history);
      const std::string what = model_name + " peak " + std::to_string(peak);
      if (std::isinf(reduced.outcome.endurance_s)) {
        EXPECT_TRUE(std::isinf(got.outcome.endurance_s)) << what;
        EXPECT_TRUE(std::isinf(full_endurance)) << what;
      } else {
        ++exhausted;
        EXPECT_NEAR(got.outcome.endurance_s, reduced.outcome.endurance_s, 1e-9 * reduced.outcome.endurance_s)
            << what;
        EXPECT_NEAR(got.outcome.endurance_s, full_endurance, 5e-3 * full_endurance) << what;
      }
      for (std::size_t t = 0; t < times.size(); ++t) {
        EXPECT_EQ(got.capacity[t] == kExhaustedCapacity, reduced.capacity[t] == kExhaustedCapacity)
            << what << " t=" << times[t];
        if (got.capacity[t] == kExhaustedCapacity) continue;
        EXPECT_NEAR(got.capacity[t], reduced.capacity[t], 1e-9) << what << " t=" << times[t];
        EXPECT_NEAR(got.capacity[t], full[t], lag * (peak + 1.0 - got.capacity[t]))
            << what << " t=" << times[t];
      }
    }
    EXPECT_GE(exhausted, 2) << model_name;  // both outcomes are exercised
    EXPECT_LE(exhausted, 3) << model_name;
  }
}

// Random profiles of holds (heavy and light: the capacity can rise in a light hold, so a heavy step can
// exhaust at its start), rests and the motion, repeated or cut by a shift, against the frame-by-frame
// reduction (tolerance 1e-7 in endurance: a crossing close to tangency, c* ≈ f, is ill-conditioned; 1e-9
// in capacity).
TEST(PhaseCompartmentFatigue, RandomProfilesMatchTheExpandedReduction) {
  std::mt19937_64 random(20261216);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::string clip = testing::swing_clip_file("ergopop_phase_compartment_clip");
  int exhausted = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::string phases;
    double cycle_s = 0.0;
    const int count = 1 + static_cast<int>(u(random) * 4);
    for (int p = 0; p < count; ++p) {
      const double pick = u(random);
      const double duration_s = pick < 0.45   ? 1.0 + 60.0 * u(random)
                                : pick < 0.75 ? 0.5 + 30.0 * u(random)
                                              : 2.0;
      cycle_s += duration_s;
      if (pick < 0.45)
        phases += hold(duration_s, 5.0 + 40.0 * u(random), 10.0 + 100.0 * u(random));
      else if (pick < 0.75)
        phases += rest(duration_s);
      else
        phases += "    - motion: {file: " + clip + "}\n";
    }
    if (phases.find("hold") == std::string::npos && phases.find("motion") == std::string::npos) {
      phases += hold(5.0, 20.0, 60.0);
      cycle_s += 5.0;
    }
    std::ostringstream cycle;
    double task_s = 0.0;
    if (u(random) < 0.5) {
      task_s = 30.0 + 900.0 * u(random);
      cycle << "  cycle: {shift_s: " << task_s << "}\n";
    } else {
      const int repeat = 1 + static_cast<int>(u(random) * 40);
      task_s = repeat * cycle_s;
      cycle << "  cycle: {repeat: " << repeat << "}\n";
    }
    const bool with_r = u(random) < 0.5;
    const Study study = study_of(phases, cycle.str(), with_r ? "three_compartment_r" : "three_compartment",
                                 std::min(7.0 + 20.0 * u(random), 0.999 * task_s));
    const PhaseTaskModel model(study);
    // Strength around the cycle's peak torque, from below (exhausted early) to far above.
    const double strength = model.reference_peak_torque_nm(0) * (0.8 + 6.0 * u(random));
    const std::vector<double> times = reporting_times(study.task);
    const Evaluated got = evaluate(study, model, strength);
    const Evaluated want = reduced_expanded(expanded_history(study, model, strength), times, shoulder(),
                                            with_r ? shoulder().rest_recovery_multiplier : 1.0);
    const std::string what = "trial " + std::to_string(trial);
    if (std::isinf(want.outcome.endurance_s)) {
      EXPECT_TRUE(std::isinf(got.outcome.endurance_s)) << what << " got " << got.outcome.endurance_s;
    } else {
      ++exhausted;
      EXPECT_NEAR(got.outcome.endurance_s, want.outcome.endurance_s, 1e-7 * (1.0 + want.outcome.endurance_s))
          << what;
    }
    for (std::size_t t = 0; t < times.size(); ++t) {
      if (want.outcome.endurance_s < times[t] - 1e-7) {
        EXPECT_EQ(got.capacity[t], kExhaustedCapacity) << what << " t=" << times[t];
      } else if (want.outcome.endurance_s > times[t] + 1e-7) {
        EXPECT_NEAR(got.capacity[t], want.capacity[t], 1e-9) << what << " t=" << times[t];
      }
    }
  }
  // Both outcomes are exercised.
  EXPECT_GT(exhausted, 10);
  EXPECT_LT(exhausted, 50);
}

// A 60 s hold of f = 0.3 then a 30 s rest: at the rest's end the capacity has recovered as
// 1 − (1 − c_hold)·e^{−R_eff·30}, R_eff = R·r = 0.0252 s⁻¹ under 3CC-r, R = 0.00168 s⁻¹ under the original
// 3CC (Frey-Law et al. 2012, Looft et al. 2018 via models/three_compartment_parameters.hpp), with
// c_hold = c* + (1 − c*)·e^{−60 R}, c* = 1 − F·f/R, the hold's closed form.
TEST(PhaseCompartmentFatigue, RestRecoversAtRTimesR) {
  const double f = 0.3;
  const models::ThreeCompartmentParameters p = shoulder();
  const double settles = 1.0 - p.fatigue_rate_per_s * f / p.recovery_rate_per_s;
  const double c_hold = settles + (1.0 - settles) * std::exp(-60.0 * p.recovery_rate_per_s);
  std::array<double, 2> after{};
  for (int variant = 0; variant < 2; ++variant) {
    const Study study = study_of(hold(60.0, 30.0, 70.0) + rest(30.0), "",
                                 variant == 1 ? "three_compartment_r" : "three_compartment", 30.0);
    const PhaseTaskModel model(study);
    const Evaluated got = evaluate(study, model, model.reference_peak_torque_nm(0) / f);
    ASSERT_EQ(got.capacity.size(), 4U);  // t = 0, 30, 60, 90 s
    EXPECT_NEAR(got.capacity[2], c_hold, 1e-12);
    const double rate = p.recovery_rate_per_s * (variant == 1 ? p.rest_recovery_multiplier : 1.0);
    EXPECT_NEAR(got.capacity[3], 1.0 - (1.0 - c_hold) * std::exp(-rate * 30.0), 1e-12);
    after[variant] = got.capacity[3];
  }
  EXPECT_GT(after[1] - c_hold, 10.0 * (after[0] - c_hold));  // 0.534 vs 0.0488 of what was lost
}

// A muscle group without a 3CC region is refused with the joint's place, as on the held route.
TEST(PhaseCompartmentFatigue, GeneralMuscleGroupIsRefused) {
  std::string text = "name: t\ntask:\n  reporting_interval_s: 10\n  phases:\n" + hold(20.0, 30.0, 60.0) +
                     testing::phase_joints("three_compartment");
  text.replace(text.find("muscle_group: shoulder"), 22, "muscle_group: general");
  const Study study = parse_study(text, "t.yaml");
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  try {
    const PhaseCompartmentFatigueEvaluator evaluator(study, model, times);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("t.yaml:"), std::string::npos) << message;
    EXPECT_NE(message.find("no parameters for muscle group 'general'"), std::string::npos) << message;
  }
}

const char* kBatchStudy = R"(name: t
task:
  reporting_interval_s: 7
  phases:
    - motion: {file: CLIP}
    - hold:
        duration_s: 12
        state:
          posture_deg: {right_shoulder_flexion: 80, right_elbow_flexion: 20}
          loads:
            - point: right_hand
              force_n: [0, 0, -30]
    - rest: {duration_s: 4}
  cycle: {shift_s: 300}
population:
  female_fraction: 0.4
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {set: 3dsspp_2016, stature_mass_correlation: 0.5}
  female: {set: 3dsspp_2016, stature_mass_correlation: 0.5}
  age_years: {male: {min: 20, max: 65}, female: {min: 20, max: 65}}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.45, cv: 0.25, female_ratio: 0.6}
    fatigue_model: three_compartment_r
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: harbo_2012, action: elbow_flexion}
    fatigue_model: three_compartment
workers: 64
seed: 5
)";

TEST(PhaseCompartmentFatigue, BatchSameBitsAsPerWorkerAndNoAllocation) {
  std::string text = kBatchStudy;
  text.replace(text.find("CLIP"), 4, testing::swing_clip_file("ergopop_phase_compartment_clip"));
  const Study study = parse_study(text, "t.yaml");
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseCompartmentFatigueEvaluator evaluator(study, model, times);
  const WorkerSampler sampler(study, model.strengths());
  const std::size_t probes = evaluator.probe_count();
  const std::size_t n_times = evaluator.time_count();
  std::vector<CycleProbe> batch_probes(kWorkerBatch * probes);
  std::vector<double> batch_capacity(kWorkerBatch * n_times);
  std::array<ShiftOutcome, kWorkerBatch> outcomes;
  std::vector<std::uint64_t> capable(model.step_count());
  std::vector<CycleProbe> one_probes(probes);
  std::vector<double> one_capacity(n_times);
  WorkerBatch batch;
  WorkerDraws worker;
  int exhausted = 0;
  int sustained = 0;
  for (std::uint64_t first = 0; first < 256; first += kWorkerBatch) {
    sampler.draw_batch(first, batch);
    for (std::size_t j = 0; j < model.joint_count(); ++j) {
      ASSERT_TRUE(evaluator.evaluates(j));
      const long before = g_allocations.load();
      evaluator.evaluate_batch(j, batch, kWorkerBatch, batch_probes, batch_capacity, outcomes,
                               j == 1 ? std::span<std::uint64_t>(capable) : std::span<std::uint64_t>());
      EXPECT_EQ(g_allocations.load() - before, 0);
      for (std::size_t l = 0; l < kWorkerBatch; ++l) {
        sampler.draw(first + l, worker);
        const long before_one = g_allocations.load();
        const ShiftOutcome one = evaluator.evaluate(j, worker, one_probes, one_capacity);
        EXPECT_EQ(g_allocations.load() - before_one, 0);
        EXPECT_EQ(one.endurance_s, outcomes[l].endurance_s) << first + l;
        EXPECT_EQ(one.exhausted_cycle, outcomes[l].exhausted_cycle);
        for (std::size_t t = 0; t < n_times; ++t) EXPECT_EQ(one_capacity[t], batch_capacity[l * n_times + t]);
        (std::isfinite(one.endurance_s) ? exhausted : sustained) += 1;
      }
    }
  }
  EXPECT_GT(exhausted, 20);
  EXPECT_GT(sustained, 20);
  // Every worker counted once per loaded step of the elbow (256 workers).
  std::uint64_t most = 0;
  for (std::uint64_t c : capable) most = std::max(most, c);
  EXPECT_LE(most, 256U);
  EXPECT_GT(most, 0U);
}

}  // namespace
}  // namespace ergopop::studies
