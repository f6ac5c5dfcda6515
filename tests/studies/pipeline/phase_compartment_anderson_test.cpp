// The three-compartment kernel of phases (studies/pipeline/phase_compartment_fatigue.hpp) with anderson_2007
// strength, which changes with every step (studies/pipeline/phase_step_strength.hpp): against the
// reduction's second algorithm on the expanded history (tests/studies/pipeline/compartment_reduction.hpp)
// with every step's f = |τ|/S from the model's own function models::anderson_2007_strength at that step's
// angle and rate; a step that cannot be held (S ≤ 0) against the hold's closed form before it; and the
// eight-lane route bitwise against the per-worker one, its count of the capable against each step's own
// relative load.
//
// Muscle group hip/back gives every joint here the 3CC's trunk parameters (Frey-Law et al. 2012 via
// models/three_compartment_parameters.hpp; the kernel reads F, R, r of the joint's region): the knee has no
// region of its own in the phases' mapping (studies/pipeline/joint_fatigue_evaluator.hpp), and the point is
// the strength, not the region.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "models/anderson_2007_strength.hpp"
#include "models/fatigue_model.hpp"
#include "models/harbo_2012_strength.hpp"
#include "models/published_strength_law.hpp"
#include "models/three_compartment_parameters.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/phase_compartment_fatigue.hpp"
#include "studies/pipeline/phase_fatigue.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/worker_sampler.hpp"
#include "tests/studies/pipeline/compartment_reduction.hpp"
#include "tests/support/counting_operator_new.hpp"
#include "tests/support/private_temp_folder.hpp"

namespace ergopop::studies {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

models::ThreeCompartmentParameters trunk() {
  return models::three_compartment_parameters(models::ThreeCompartmentRegion::trunk);
}

// A squat over 2 s at 50 Hz (knee 20° → 90° → 20°), the ankles dorsiflexed a quarter of the knee and the hips
// flexed the rest (trunk upright), shoulders 20°, elbows 70°, a 10 kg box half in each hand: the clip of
// tests/studies/pipeline/phase_anderson_strength_test.cpp.
std::string squat_clip() {
  const std::filesystem::path path = test_support::private_temp_folder().path() / "compartment_squat.csv";
  std::ofstream out(path);
  out << std::setprecision(17)
      << "time_s,right_knee_flexion,left_knee_flexion,right_hip_flexion,left_hip_flexion,"
         "right_ankle_dorsiflexion,left_ankle_dorsiflexion,right_shoulder_flexion,left_shoulder_flexion,"
         "right_elbow_flexion,left_elbow_flexion,right_hand_force_z_n,left_hand_force_z_n\n";
  for (int i = 0; i < 101; ++i) {
    const double t = 0.02 * i;
    const double knee = 20.0 + 35.0 * (1.0 - std::cos(std::numbers::pi * t));
    const double ankle = knee / 4;
    out << t << ',' << knee << ',' << knee << ',' << knee - ankle << ',' << knee - ankle << ',' << ankle
        << ',' << ankle << ",20,20,70,70,-49.05,-49.05\n";
  }
  return path.string();
}

// A standing hold of the knees at `knee_deg`, the ankles dorsiflexed up to 20° and the trunk upright.
std::string knee_hold(double duration_s, double knee_deg) {
  const double ankle = std::min(20.0, knee_deg / 4);
  std::ostringstream s;
  s << "    - hold:\n        duration_s: " << duration_s << "\n        state:\n          posture_deg: "
    << "{right_knee_flexion: " << knee_deg << ", left_knee_flexion: " << knee_deg
    << ", right_hip_flexion: " << knee_deg - ankle << ", left_hip_flexion: " << knee_deg - ankle
    << ", right_ankle_dorsiflexion: " << ankle << ", left_ankle_dorsiflexion: " << ankle << "}\n";
  return s.str();
}

std::string joint(const std::string& label, const std::string& body_joint, const std::string& action,
                  const std::string& fatigue_model) {
  return "  - label: " + label + "\n    joint: " + body_joint +
         "\n    muscle_group: hip/back\n    strength: {model: anderson_2007, action: " + action +
         "}\n    fatigue_model: " + fatigue_model + "\n";
}

Study study_of(const std::string& task, const std::string& joints, int workers = 10, int max_age = 70) {
  const std::string ages = std::to_string(max_age);
  return parse_study("name: t\ntask:\n  support: standing\n" + task + R"(population:
  female_fraction: 0.5
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {set: 3dsspp_2016}
  female: {set: 3dsspp_2016}
  age_years: {male: {min: 20, max: )" +
                         ages + "}, female: {min: 20, max: " + ages + R"(}}
joints:
)" + joints +
                         "workers: " + std::to_string(workers) + "\nseed: 3\n",
                     "t.yaml");
}

WorkerDraws worker_of(models::Sex sex, double age_years, double stature_m, double mass_kg, double z) {
  WorkerDraws w;
  w.sex = sex;
  w.age_years = age_years;
  w.stature_m = stature_m;
  w.mass_kg = mass_kg;
  w.strength_z.fill(z);  // every action's
  return w;
}

// |τ| of the worker at joint j in step s, from the model's torque terms (standing: τ₀ + s·Δτ, which
// tests/models/*_torque_basis_test.cpp hold to Newton–Euler).
double torque_abs_nm(const PhaseTaskModel& model, std::size_t j, std::size_t s, const WorkerDraws& w) {
  return std::abs(model.torque_nm(j, s, body_factors(w.stature_m, w.mass_kg)));
}

// The model's own function: the action shortens when the anatomical rate is in its direction
// (models::action_direction); the worker's strength is mean + z·SD of the active part plus the passive,
// bounded by Harbo 2012's prediction + 3 residual SDs.
double strength_from_model(models::JointAction action, const WorkerDraws& w, double angle_rad,
                           double rate_rad_s) {
  const models::Anderson2007Strength s =
      models::anderson_2007_strength(action, w.sex, w.age_years, w.stature_m, w.mass_kg, angle_rad,
                                     models::action_direction(action) * rate_rad_s);
  const models::HarboPrediction bound = models::harbo_2012_predict(
      *models::harbo_2012_equation_for(action), w.sex, w.age_years, w.stature_m, w.mass_kg);
  return std::min(s.active_mean_nm + w.strength_z[0] * s.active_sd_nm + s.passive_nm,
                  bound.mean_nm + 3.0 * bound.sd_nm);
}

// The whole task's steps, cycle after cycle, with `load(s)` the relative load of cycle step s.
std::vector<models::LoadSegment> expanded_history(const Study& study, const PhaseTaskModel& model,
                                                  const std::function<double(std::size_t)>& load) {
  std::vector<models::LoadSegment> history;
  double elapsed = 0.0;
  while (elapsed < study.task.duration_s - 1e-9)
    for (std::size_t s = 0; s < model.step_count() && elapsed < study.task.duration_s - 1e-9; ++s) {
      const double duration = std::min(model.step_duration_s()[s], study.task.duration_s - elapsed);
      history.push_back({duration, load(s)});
      elapsed += duration;
    }
  return history;
}

// The squat then a 1 s rest over a 1800 s shift, the hip (hip extension) under the original 3CC and the knee
// (knee extension) under 3CC-r, each worker against the reduction on the expanded history with f from
// models::anderson_2007_strength at every frame's angle and Savitzky–Golay rate. Tolerance 1e-9 in endurance
// (relative) and capacity, as tests/studies/pipeline/phase_compartment_fatigue_test.cpp, over ~60,000 steps.
TEST(PhaseCompartmentAnderson, SquatMatchesTheExpandedReduction) {
  const Study study =
      study_of("  reporting_interval_s: 37\n  phases:\n    - motion: {file: " + squat_clip() +
                   "}\n    - rest: {duration_s: 1}\n  cycle: {shift_s: 1800}\n",
               joint("hip", "right_hip_flexion", "hip_extension", "three_compartment") +
                   joint("knee", "right_knee_flexion", "knee_extension", "three_compartment_r"));
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseCompartmentFatigueEvaluator evaluator(study, model, times);
  const MotionPhase& motion = *study.task.phases[0].motion;
  const std::array<models::JointAction, 2> actions{models::JointAction::hip_extension,
                                                   models::JointAction::knee_extension};
  const std::array<int, 2> body_joint{models::joint_index("right_hip_flexion"),
                                      models::joint_index("right_knee_flexion")};
  const std::array<double, 2> rest_multiplier{1.0, trunk().rest_recovery_multiplier};
  std::array<int, 2> exhausted{};
  std::array<int, 2> sustained{};
  for (const WorkerDraws& w : {worker_of(models::Sex::male, 58.0, 1.70, 85.0, -1.5),
                               worker_of(models::Sex::female, 30.0, 1.62, 60.0, -1.8),
                               worker_of(models::Sex::female, 67.0, 1.58, 72.0, -0.5),
                               worker_of(models::Sex::male, 25.0, 1.80, 70.0, 1.0)}) {
    for (std::size_t j = 0; j < 2; ++j) {
      ASSERT_TRUE(evaluator.evaluates(j));
      // Steps 0 … frames − 2 are the clip's frame intervals, the last step the rest.
      const auto load = [&](std::size_t s) {
        if (s + 1 >= motion.clip.frame_count()) return 0.0;
        return torque_abs_nm(model, j, s, w) / strength_from_model(actions[j], w,
                                                                   motion.clip.angle_rad[s](body_joint[j]),
                                                                   motion.rates.rate_rad_s[s](body_joint[j]));
      };
      // The strength does change over the squat (else one strength would do): by more than a tenth.
      std::vector<double> strengths;
      for (std::size_t s = 0; s + 1 < motion.clip.frame_count(); ++s)
        strengths.push_back(strength_from_model(actions[j], w, motion.clip.angle_rad[s](body_joint[j]),
                                                motion.rates.rate_rad_s[s](body_joint[j])));
      const auto [weakest, strongest] = std::minmax_element(strengths.begin(), strengths.end());
      EXPECT_GT(*strongest, 1.1 * *weakest) << j;

      const testing::ReducedOutcome want =
          testing::reduced_expanded(expanded_history(study, model, load), times, trunk(), rest_multiplier[j]);
      std::vector<CycleProbe> probes(evaluator.probe_count());
      std::vector<double> capacity(times.size());
      const ShiftOutcome got = evaluator.evaluate(j, w, probes, capacity);
      const std::string what = "joint " + std::to_string(j) + " age " + std::to_string(w.age_years);
      if (std::isinf(want.outcome.endurance_s)) {
        ++sustained[j];
        EXPECT_TRUE(std::isinf(got.endurance_s)) << what << " got " << got.endurance_s;
      } else {
        ++exhausted[j];
        EXPECT_GT(want.outcome.endurance_s, model.cycle_s()) << what;  // the cycles' closed form is exercised
        EXPECT_NEAR(got.endurance_s, want.outcome.endurance_s, 1e-9 * want.outcome.endurance_s) << what;
      }
      for (std::size_t t = 0; t < times.size(); ++t) {
        EXPECT_EQ(capacity[t] == kExhaustedCapacity, want.capacity[t] == kExhaustedCapacity)
            << what << " t=" << times[t];
        if (capacity[t] != kExhaustedCapacity) {
          EXPECT_NEAR(capacity[t], want.capacity[t], 1e-9) << what << " t=" << times[t];
        }
      }
    }
  }
  for (std::size_t j = 0; j < 2; ++j) {  // both outcomes at both joints
    EXPECT_GE(exhausted[j], 1) << j;
    EXPECT_GE(sustained[j], 1) << j;
  }
}

// Knee flexed 133° for a man of 72 (the >65 group alone): the unclamped law has no strength there (beyond
// that group's active range, θ > c3 + π/(2·c2) = 129.8°, Table 3), but the step lies beyond Anderson's
// measured knee range and takes the strength of its edge, 1.8 rad (models/anderson_2007_domain.hpp), which
// the deep knee's torque still exceeds at the capacity left (f ≥ c at the step's start): the worker is
// exhausted as the 133° step starts. Before it, a hold at 40° of f = |τ|/S from the model's function: c(t) =
// c* + (1 − c*)·e^{−R t}, c* = 1 − F·f/R (the reduction's closed form; F = 0.00755 s⁻¹, R = 0.00075 s⁻¹ for
// the trunk). Reported at t = 0, 2.5, …, 15 s; the probe at 10 s is the unholdable step's start (the capacity
// there is reported, the last before exhaustion) and 12.5 s falls inside it.
TEST(PhaseCompartmentAnderson, AStepWithoutStrengthExhaustsAtItsStart) {
  const WorkerDraws w = worker_of(models::Sex::male, 72.0, 1.75, 80.0, 0.0);
  const models::ThreeCompartmentParameters p = trunk();
  for (const std::string fatigue_model : {"three_compartment", "three_compartment_r"}) {
    for (const std::string cycle : {"", "  cycle: {repeat: 4}\n"}) {
      const Study study =
          study_of("  reporting_interval_s: 2.5\n  phases:\n" + knee_hold(10, 40) + knee_hold(5, 133) + cycle,
                   joint("knee", "right_knee_flexion", "knee_extension", fatigue_model));
      const PhaseTaskModel model(study);
      const std::vector<double> times = reporting_times(study.task);
      const PhaseCompartmentFatigueEvaluator evaluator(study, model, times);
      const std::string what = fatigue_model + (cycle.empty() ? " one cycle" : " four cycles");
      ASSERT_GE(times.size(), 7U) << what;
      EXPECT_EQ(strength_from_model(models::JointAction::knee_extension, w, 133.0 / kRadToDeg, 0.0), 0.0);
      const double f = torque_abs_nm(model, 0, 0, w) /
                       strength_from_model(models::JointAction::knee_extension, w, 40.0 / kRadToDeg, 0.0);
      ASSERT_GT(f, 0.05) << what;
      ASSERT_LT(f, 0.5) << what;
      std::vector<CycleProbe> probes(evaluator.probe_count());
      std::vector<double> capacity(times.size());
      const ShiftOutcome got = evaluator.evaluate(0, w, probes, capacity);
      EXPECT_EQ(got.endurance_s, 10.0) << what;
      EXPECT_EQ(got.exhausted_cycle, 1.0) << what;
      const double settles = 1.0 - p.fatigue_rate_per_s * f / p.recovery_rate_per_s;
      for (std::size_t t = 0; t < times.size(); ++t) {
        if (times[t] <= 10.0) {
          EXPECT_NEAR(capacity[t], settles + (1.0 - settles) * std::exp(-p.recovery_rate_per_s * times[t]),
                      1e-12)
              << what << " t=" << times[t];
        } else {
          EXPECT_EQ(capacity[t], kExhaustedCapacity) << what << " t=" << times[t];
        }
      }
      EXPECT_LT(capacity[4], 1.0 - 1e-3) << what;  // the hold did fatigue the knee

      // The unholdable step first: exhausted at 0 s, where the capacity is still whole (no NaN at its start).
      const Study first =
          study_of("  reporting_interval_s: 2.5\n  phases:\n" + knee_hold(5, 133) + knee_hold(10, 40) + cycle,
                   joint("knee", "right_knee_flexion", "knee_extension", fatigue_model));
      const PhaseTaskModel first_model(first);
      const std::vector<double> first_times = reporting_times(first.task);
      const PhaseCompartmentFatigueEvaluator first_evaluator(first, first_model, first_times);
      std::vector<CycleProbe> first_probes(first_evaluator.probe_count());
      std::vector<double> first_capacity(first_times.size());
      const ShiftOutcome at_once = first_evaluator.evaluate(0, w, first_probes, first_capacity);
      EXPECT_EQ(at_once.endurance_s, 0.0) << what;
      EXPECT_EQ(at_once.exhausted_cycle, 1.0) << what;
      EXPECT_EQ(first_capacity[0], 1.0) << what;
      for (std::size_t t = 1; t < first_times.size(); ++t) EXPECT_EQ(first_capacity[t], kExhaustedCapacity);
    }
  }
}

// The squat, a 3 s hold of the knees at 133° (beyond Anderson's measured knee range: the strength of its
// edge, 1.8 rad, models/anderson_2007_domain.hpp, so no lane is without strength) and a 2 s rest over 1200 s,
// 256 workers aged 20–85: the eight-lane route bitwise as the per-worker one, without allocation, and its
// count of the capable per loaded step equal to the number of workers whose relative load at that step
// (PhaseFatigueEvaluator::relative_load, the Ma kernel's reading of the same strength) is below 1.
TEST(PhaseCompartmentAnderson, BatchSameBitsAsPerWorkerAndCapableByEachStepsStrength) {
  const Study study =
      study_of("  reporting_interval_s: 7\n  phases:\n    - motion: {file: " + squat_clip() + "}\n" +
                   knee_hold(3, 133) + "    - rest: {duration_s: 2}\n  cycle: {shift_s: 1200}\n",
               joint("hip", "right_hip_flexion", "hip_extension", "three_compartment") +
                   joint("knee", "right_knee_flexion", "knee_extension", "three_compartment_r"),
               256, 85);
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseCompartmentFatigueEvaluator evaluator(study, model, times);
  const PhaseFatigueEvaluator ma(study, model, times);
  const WorkerSampler sampler(study, model.strengths());
  const std::size_t probes = evaluator.probe_count();
  const std::size_t n_times = evaluator.time_count();
  std::vector<CycleProbe> batch_probes(kWorkerBatch * probes);
  std::vector<double> batch_capacity(kWorkerBatch * n_times);
  std::array<ShiftOutcome, kWorkerBatch> outcomes;
  std::vector<CycleProbe> one_probes(probes);
  std::vector<double> one_capacity(n_times);
  WorkerBatch batch;
  WorkerDraws worker;
  for (std::size_t j = 0; j < model.joint_count(); ++j) {
    ASSERT_TRUE(evaluator.evaluates(j));
    ASSERT_NE(model.step_strength(j), nullptr);
    std::vector<std::uint64_t> capable(model.step_count());
    std::vector<std::uint64_t> want_capable(model.step_count());
    int exhausted = 0;
    int sustained = 0;
    int unholdable = 0;
    for (std::uint64_t first = 0; first < 256; first += kWorkerBatch) {
      sampler.draw_batch(first, batch);
      const long before = g_allocations.load();
      evaluator.evaluate_batch(j, batch, kWorkerBatch, batch_probes, batch_capacity, outcomes, capable);
      EXPECT_EQ(g_allocations.load() - before, 0);
      for (std::size_t l = 0; l < kWorkerBatch; ++l) {
        sampler.draw(first + l, worker);
        const ShiftOutcome one = evaluator.evaluate(j, worker, one_probes, one_capacity);
        EXPECT_EQ(one.endurance_s, outcomes[l].endurance_s) << first + l;
        EXPECT_EQ(one.exhausted_cycle, outcomes[l].exhausted_cycle);
        for (std::size_t t = 0; t < n_times; ++t) EXPECT_EQ(one_capacity[t], batch_capacity[l * n_times + t]);
        (std::isfinite(one.endurance_s) ? exhausted : sustained) += 1;
        for (const CycleSegment& segment : model.segments(j)) {
          if (segment.rest) continue;
          for (std::size_t s = segment.first_step; s < segment.end_step; ++s) {
            const double f = ma.relative_load(j, s, worker);
            want_capable[s] += f < 1.0 ? 1U : 0U;
            unholdable += std::isinf(f) ? 1 : 0;
          }
        }
      }
    }
    EXPECT_EQ(capable, want_capable) << j;
    // Both outcomes at the hip (more than 5 of 256 exhausted); at the knee every worker is exhausted. No step
    // is without strength: the 133° step takes the strength of Anderson's measured range's edge (1.8 rad),
    // where the unclamped law gave the men over 70 none.
    if (j == 0) {
      EXPECT_GT(exhausted, 5);
      EXPECT_GT(sustained, 100);
    } else {
      EXPECT_EQ(exhausted, 256);
      EXPECT_EQ(unholdable, 0);
    }
  }
}

}  // namespace
}  // namespace ergopop::studies
