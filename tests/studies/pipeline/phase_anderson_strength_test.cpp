// anderson_2007 in a task of phases (studies/pipeline/phase_step_strength.hpp): the strength at every step is
// the held posture's rule at that step's knee angle and rate. Checked against a hand calculation from Table 3
// (models/anderson_2007_strength.cpp), against the model's own function models::anderson_2007_strength at
// three frames of a squat, against the Ma model's closed forms on the whole task expanded step by step
// (models::MaRecoveryModel, a second algorithm), and for a step the worker cannot hold (S ≤ 0: exhausted
// there).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "models/anderson_2007_strength.hpp"
#include "models/fatigue_model.hpp"
#include "models/harbo_2012_strength.hpp"
#include "models/ma_recovery_model.hpp"
#include "models/published_strength_law.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/phase_fatigue.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "tests/support/private_temp_folder.hpp"

namespace ergopop::studies {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// A clip of `frames` frames at 50 Hz whose knee flexion (deg) at time t is knee_deg(t), the ankles
// dorsiflexed a quarter of it and the hips flexed the rest (the trunk upright: hip = knee − ankle), shoulders
// 20° and elbows 70°, a 10 kg box half in each hand.
template <class KneeDeg>
std::string clip_file(const std::string& name, int frames, KneeDeg knee_deg) {
  const std::filesystem::path path = test_support::private_temp_folder().path() / name;
  std::ofstream out(path);
  out << std::setprecision(17)
      << "time_s,right_knee_flexion,left_knee_flexion,right_hip_flexion,left_hip_flexion,"
         "right_ankle_dorsiflexion,left_ankle_dorsiflexion,right_shoulder_flexion,left_shoulder_flexion,"
         "right_elbow_flexion,left_elbow_flexion,right_hand_force_z_n,left_hand_force_z_n\n";
  for (int i = 0; i < frames; ++i) {
    const double t = 0.02 * i;
    const double knee = knee_deg(t);
    const double ankle = knee / 4;
    out << t << ',' << knee << ',' << knee << ',' << knee - ankle << ',' << knee - ankle << ',' << ankle
        << ',' << ankle << ",20,20,70,70,-49.05,-49.05\n";
  }
  return path.string();
}

std::string study_text(const std::string& task) {
  return "name: t\ntask:\n  support: standing\n" + task + R"(population:
  female_fraction: 0.5
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {set: 3dsspp_2016}
  female: {set: 3dsspp_2016}
  age_years: {male: {min: 20, max: 70}, female: {min: 20, max: 70}}
joints:
  - label: knee
    joint: right_knee_flexion
    muscle_group: general
    strength: {model: anderson_2007, action: knee_extension}
    fatigue_model: ma_recovery
workers: 10
seed: 1
)";
}

WorkerDraws worker_of(models::Sex sex, double age_years, double stature_m, double mass_kg, double z,
                      double resistance_min) {
  WorkerDraws w;
  w.sex = sex;
  w.age_years = age_years;
  w.stature_m = stature_m;
  w.mass_kg = mass_kg;
  w.strength_z[0] = z;
  w.resistance_min[0] = resistance_min;
  return w;
}

// |τ| of the worker at joint 0 in step s, from the model's torque terms.
double torque_abs_nm(const PhaseTaskModel& model, std::size_t s, const WorkerDraws& w) {
  // Standing: τ₀ + s·Δτ (tests/models/*_torque_basis_test.cpp hold it to Newton–Euler).
  return std::abs(model.torque_nm(0, s, body_factors(w.stature_m, w.mass_kg)));
}

// The model's own function at a frame: knee extension shortens when the knee's anatomical rate is negative
// (models::action_direction), and the worker's strength is mean + z·SD of the active part plus the passive,
// bounded by Harbo 2012's prediction + 3 residual SDs.
double strength_from_model(const WorkerDraws& w, double angle_rad, double rate_rad_s) {
  const models::Anderson2007Strength s =
      models::anderson_2007_strength(models::JointAction::knee_extension, w.sex, w.age_years, w.stature_m,
                                     w.mass_kg, angle_rad, -rate_rad_s);
  const models::HarboPrediction bound =
      models::harbo_2012_predict(*models::harbo_2012_equation_for(models::JointAction::knee_extension), w.sex,
                                 w.age_years, w.stature_m, w.mass_kg);
  return std::min(s.active_mean_nm + w.strength_z[0] * s.active_sd_nm + s.passive_nm,
                  bound.mean_nm + 3.0 * bound.sd_nm);
}

// Hand calculation, knee extension, man of 40 years, 1.75 m, 75 kg, z = 0.5, at θ = 60° (1.0471976 rad)
// while the knee extends at 1 rad/s (a ramp of the knee angle, whose Savitzky–Golay rate is exact), Table 3
// (models/anderson_2007_strength.cpp), the groups 18–25 and 55–65 mixed with weight
// w = (40 − 21.5)/(60 − 21.5) = 0.4805195 on 55–65 (models::anderson_2007_age_blend):
//   m·g·h = 75 · 9.81 · 1.75 = 1287.5625 N·m
//   18–25: c1 + z·SD = 0.163 + 0.5·0.040 = 0.183; cos(1.258 · (1.0471976 − 1.133)) = 0.9941802;
//     v(1) = (2·1.517·3.952 + (3.952 − 3·1.517)) / (2·1.517·3.952 + (2·3.952 − 4·1.517)) = 0.8238872
//     → 0.183 · 1287.5625 · 0.9941802 · 0.8238872 = 192.99777 N·m
//   55–65: 0.156 + 0.5·0.031 = 0.1715; cos(1.225 · (1.0471976 − 1.173)) = 0.9881489;
//     v(1) = (2·1.518·3.954 + (3.954 − 3·1.518)) / (2·1.518·3.954 + (2·3.954 − 4·1.518)) = 0.8239928
//     → 179.79526 N·m
//   passive: none (b2 < 0 resists knee extension; one-sided, models/anderson_2007_strength.hpp)
//   S = (1 − w)·192.99777 + w·179.79526 = 186.65370 N·m (θ = π/3 exactly), below the bound (Harbo isometric
//   knee extension −107.9 − 1.4·40 + 158·1.75 + 1.75·75 + 3·46.7 = 383.95 N·m)
TEST(PhaseAndersonStrength, OneStepByHand) {
  const std::string clip = clip_file("ergopop_anderson_ramp.csv", 21, [](double t) {
    return 60.0 + kRadToDeg * (0.2 - t);  // −1 rad/s, 60° at t = 0.2 s (frame 10)
  });
  const Study study = parse_study(
      study_text("  reporting_interval_s: 0.4\n  phases:\n    - motion: {file: " + clip + "}\n"), "t.yaml");
  const PhaseTaskModel model(study);
  ASSERT_NE(model.step_strength(0), nullptr);
  const WorkerDraws w = worker_of(models::Sex::male, 40.0, 1.75, 75.0, 0.5, 1.0);
  const double hand_nm = 186.65370454;
  const WorkerStepStrength strength = model.step_strength(0)->worker(
      model.strengths().joints()[0].published_law[0], w.sex, w.age_years, w.stature_m, w.mass_kg, 0.5);
  EXPECT_NEAR(strength.strength_nm(10), hand_nm, 1e-9 * hand_nm);
  // The kernels' relative load at that step is |τ|/S.
  const PhaseFatigueEvaluator evaluator(study, model, reporting_times(study.task));
  const double torque = torque_abs_nm(model, 10, w);
  EXPECT_GT(torque, 10.0);
  EXPECT_NEAR(evaluator.relative_load(0, 10, w), torque / hand_nm, 1e-9 * torque / hand_nm);
}

// A squat over 2 s (knee 20° → 90° → 20°), a 1 s rest, repeated over 600 s.
Study squat_study() {
  const std::string clip = clip_file("ergopop_anderson_squat.csv", 101, [](double t) {
    return 20.0 + 35.0 * (1.0 - std::cos(std::numbers::pi * t));
  });
  return parse_study(study_text("  reporting_interval_s: 37\n  phases:\n    - motion: {file: " + clip +
                                "}\n    - rest: {duration_s: 1}\n  cycle: {shift_s: 600}\n"),
                     "t.yaml");
}

TEST(PhaseAndersonStrength, EachFrameHasTheStrengthOfItsAngleAndRate) {
  const Study study = squat_study();
  const PhaseTaskModel model(study);
  const PhaseFatigueEvaluator evaluator(study, model, reporting_times(study.task));
  const MotionPhase& motion = *study.task.phases[0].motion;
  const int knee = models::joint_index("right_knee_flexion");
  for (const WorkerDraws& w : {worker_of(models::Sex::male, 58.0, 1.70, 85.0, -1.5, 0.5),
                               worker_of(models::Sex::female, 30.0, 1.62, 60.0, 0.7, 0.5)}) {
    // Frames descending (knee flexing: eccentric, v = 1), at the bottom, and rising (concentric).
    for (std::size_t i : {20U, 50U, 80U}) {
      const double angle = motion.clip.angle_rad[i](knee);
      const double rate = motion.rates.rate_rad_s[i](knee);
      const double want = torque_abs_nm(model, i, w) / strength_from_model(w, angle, rate);
      EXPECT_NEAR(evaluator.relative_load(0, i, w), want, 1e-12 * want) << i;
    }
    // The rate matters: at frame 80 the knee extends at about 1.7 rad/s, concentric, below isometric.
    EXPECT_LT(motion.rates.rate_rad_s[80](knee), -1.0);
    EXPECT_LT(strength_from_model(w, motion.clip.angle_rad[80](knee), motion.rates.rate_rad_s[80](knee)),
              0.9 * strength_from_model(w, motion.clip.angle_rad[80](knee), 0.0));
  }
}

TEST(PhaseAndersonStrength, EnduranceIsTheClosedFormOnTheExpandedHistory) {
  const Study study = squat_study();
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseFatigueEvaluator evaluator(study, model, times);
  const MotionPhase& motion = *study.task.phases[0].motion;
  const int knee = models::joint_index("right_knee_flexion");
  int exhausted = 0;
  for (const WorkerDraws& w : {worker_of(models::Sex::male, 58.0, 1.70, 85.0, -1.5, 0.5),
                               worker_of(models::Sex::female, 30.0, 1.62, 60.0, -1.8, 0.3),
                               worker_of(models::Sex::male, 25.0, 1.80, 70.0, 1.0, 1.5)}) {
    // The second algorithm: every step of every cycle, f = |τ|/S from the model's own function.
    std::vector<models::LoadSegment> history;
    double elapsed = 0.0;
    while (elapsed < study.task.duration_s - 1e-9)
      for (std::size_t s = 0; s < model.step_count() && elapsed < study.task.duration_s - 1e-9; ++s) {
        const double duration = std::min(model.step_duration_s()[s], study.task.duration_s - elapsed);
        // Steps 0 … frames − 2 are the clip's frame intervals, the last step the rest.
        const bool moving = s + 1 < motion.clip.frame_count();
        const double f =
            moving ? torque_abs_nm(model, s, w) / strength_from_model(w, motion.clip.angle_rad[s](knee),
                                                                      motion.rates.rate_rad_s[s](knee))
                   : 0.0;
        history.push_back({duration, f});
        elapsed += duration;
      }
    const models::MaRecoveryModel ma(w.resistance_min[0], models::kMaRecoveryRatePerMin);
    const double want = ma.endurance_s(history);
    std::vector<double> want_capacity(times.size());
    ma.capacity(history, times, want_capacity);
    std::vector<CycleProbe> probes(evaluator.probe_count());
    std::vector<double> capacity(times.size());
    const ShiftOutcome got = evaluator.evaluate(0, w, probes, capacity);
    if (std::isinf(want)) {
      EXPECT_TRUE(std::isinf(got.endurance_s)) << got.endurance_s;
    } else {
      ++exhausted;
      EXPECT_GT(want, model.cycle_s());  // past the first cycle: the closed form over cycles is exercised
      EXPECT_NEAR(got.endurance_s, want, 1e-9 * want);
    }
    for (std::size_t t = 0; t < times.size(); ++t)
      if (times[t] < want) {
        EXPECT_NEAR(capacity[t], want_capacity[t], 1e-9) << times[t];
      }
  }
  EXPECT_EQ(exhausted, 2);
}

// Knee flexed 133° for a man of 72 (over 70: the >65 group alone): beyond Anderson's measured knee range
// (0 to 1.8 rad, models/anderson_2007_domain.hpp), so the step has the strength of the range's edge, 1.8 rad
// (103.1°), where that group's active term is still cos(1.31·(1.8 − 1.067)) = 0.57 of its peak (at 133° the
// unclamped law gave none: θ > c3 + π/(2·c2) = 2.266 rad). A worker whose strength is floored at 0
// (z = −20) cannot hold the first step and is exhausted as the task starts, as the held posture treats a
// non-positive strength.
TEST(PhaseAndersonStrength, AStepBeyondTheMeasuredAngleHasTheStrengthOfTheEdge) {
  // The ankle dorsiflexed as far as the posture's range allows (20°), the trunk upright.
  const auto hold = [](double duration_s, double knee_deg) {
    const double ankle = std::min(20.0, knee_deg / 4);
    std::ostringstream s;
    s << "    - hold:\n        duration_s: " << duration_s << "\n        state:\n          posture_deg: "
      << "{right_knee_flexion: " << knee_deg << ", left_knee_flexion: " << knee_deg
      << ", right_hip_flexion: " << knee_deg - ankle << ", left_hip_flexion: " << knee_deg - ankle
      << ", right_ankle_dorsiflexion: " << ankle << ", left_ankle_dorsiflexion: " << ankle << "}\n";
    return s.str();
  };
  const Study study = parse_study(
      study_text("  reporting_interval_s: 5\n  phases:\n" + hold(10, 40) + hold(5, 133)), "t.yaml");
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseFatigueEvaluator evaluator(study, model, times);
  ASSERT_EQ(times.size(), 4U);  // 0, 5, 10, 15 s
  const WorkerDraws w = worker_of(models::Sex::male, 72.0, 1.75, 80.0, 0.0, 2.0);
  EXPECT_EQ(strength_from_model(w, 133.0 / kRadToDeg, 0.0), 0.0);  // the unclamped law
  const double edge_nm = strength_from_model(w, 1.8, 0.0);
  EXPECT_GT(edge_nm, 50.0);
  const double torque = torque_abs_nm(model, 1, w);
  EXPECT_NEAR(evaluator.relative_load(0, 1, w), torque / edge_nm, 1e-12 * torque / edge_nm);
  // No strength at all: exhausted at 0 s.
  const WorkerDraws weak = worker_of(models::Sex::male, 72.0, 1.75, 80.0, -20.0, 2.0);
  EXPECT_EQ(evaluator.relative_load(0, 0, weak), std::numeric_limits<double>::infinity());
  std::vector<CycleProbe> probes(evaluator.probe_count());
  std::vector<double> capacity(times.size());
  EXPECT_EQ(evaluator.evaluate(0, weak, probes, capacity).endurance_s, 0.0);
}

}  // namespace
}  // namespace ergopop::studies
