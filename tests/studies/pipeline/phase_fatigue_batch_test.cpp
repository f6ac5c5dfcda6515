// The eight-lane route of studies/pipeline/phase_fatigue.hpp (evaluate_batch, what the population run uses)
// gives bitwise what the per-worker route gives each worker, and neither allocates (docs/architecture.md,
// "The per-worker loop allocates nothing"): for one strength per worker (calibrated) and for anderson_2007,
// whose strength changes with every step (studies/pipeline/phase_step_strength.hpp); and the batch's count
// of workers capable of each step is the count of per-worker relative loads below 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>
#include <vector>

#include "studies/input/reporting_times.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/phase_fatigue.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/worker_sampler.hpp"
#include "tests/support/counting_operator_new.hpp"
#include "tests/support/private_temp_folder.hpp"

namespace ergopop::studies {
namespace {

const char* kStudy = R"(name: t
task:
  reporting_interval_s: 7
  phases:
    - hold:
        duration_s: 12
        state:
          posture_deg: {right_shoulder_flexion: 80, right_elbow_flexion: 20}
          loads:
            - point: right_hand
              force_n: [0, 0, -30]
    - rest: {duration_s: 4}
    - hold:
        duration_s: 3
        state:
          posture_deg: {right_shoulder_flexion: 20}
  cycle: {shift_s: 200}
population:
  female_fraction: 0.4
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {set: 3dsspp_2016, stature_mass_correlation: 0.5}
  female: {set: 3dsspp_2016, stature_mass_correlation: 0.5}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3, cv: 0.25, female_ratio: 0.6}
    fatigue_model: ma_recovery
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: calibrated, action: elbow_flexion, relative_load_at_mean: 0.1, cv: 0.25, female_ratio: 0.6}
workers: 64
seed: 5
)";

// A squat of 2 s at 50 Hz (knee 20° → 100° → 20°, ankle a quarter of it, hips the rest), a 10 kg box held
// between a hold at the squat's bottom and a rest; hip, knee and ankle strengths from anderson_2007.
std::string anderson_study() {
  const std::filesystem::path path = test_support::private_temp_folder().path() / "batch_squat.csv";
  std::ofstream out(path);
  out << std::setprecision(17)
      << "time_s,right_knee_flexion,right_hip_flexion,right_ankle_dorsiflexion,right_hand_force_z_n\n";
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.02 * i;
    const double knee = 20.0 + 40.0 * (1.0 - std::cos(M_PI * t));
    out << t << ',' << knee << ',' << 0.75 * knee << ',' << 0.25 * knee << ",-98.1\n";
  }
  return R"(name: t
task:
  reporting_interval_s: 7
  support: standing
  phases:
    - motion: {file: )" +
         path.string() + R"(}
    - hold:
        duration_s: 4
        state:
          posture_deg: {right_knee_flexion: 100, right_hip_flexion: 80, right_ankle_dorsiflexion: 20}
          loads: [{point: right_hand, force_n: [0, 0, -98.1]}]
    - rest: {duration_s: 3}
  cycle: {shift_s: 300}
population:
  female_fraction: 0.4
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {set: 3dsspp_2016, stature_mass_correlation: 0.5}
  female: {set: 3dsspp_2016, stature_mass_correlation: 0.5}
  age_years: {male: {min: 18, max: 70}, female: {min: 18, max: 70}}
joints:
  - label: hip
    joint: right_hip_flexion
    muscle_group: hip/back
    strength: {model: anderson_2007, action: hip_extension}
    fatigue_model: ma_recovery
  - label: knee
    joint: right_knee_flexion
    muscle_group: general
    strength: {model: anderson_2007, action: knee_extension}
  - label: ankle
    joint: right_ankle_dorsiflexion
    muscle_group: general
    strength: {model: anderson_2007, action: ankle_plantarflexion}
workers: 64
seed: 5
)";
}

void expect_same_bits(const std::string& text) {
  const Study study = parse_study(text, "t.yaml");
  const PhaseTaskModel model(study);
  const std::vector<double> times = reporting_times(study.task);
  const PhaseFatigueEvaluator evaluator(study, model, times);
  const WorkerSampler sampler(study, model.strengths());
  const std::size_t probes = evaluator.probe_count();
  const std::size_t n_times = evaluator.time_count();
  std::vector<CycleProbe> batch_probes(kWorkerBatch * probes);
  std::vector<double> batch_capacity(kWorkerBatch * n_times);
  std::array<ShiftOutcome, kWorkerBatch> outcomes;
  std::vector<CycleProbe> one_probes(probes);
  std::vector<double> one_capacity(n_times);
  std::vector<std::uint64_t> capable(model.step_count());
  WorkerBatch batch;
  WorkerDraws worker;
  int exhausted = 0;
  for (std::uint64_t first = 0; first < 256; first += kWorkerBatch) {
    sampler.draw_batch(first, batch);
    for (std::size_t j = 0; j < model.joint_count(); ++j) {
      std::fill(capable.begin(), capable.end(), 0);
      const long before = g_allocations.load();
      evaluator.evaluate_batch(j, batch, kWorkerBatch, batch_probes, batch_capacity, outcomes, capable);
      EXPECT_EQ(g_allocations.load() - before, 0);
      for (const CycleSegment& segment : model.segments(j)) {
        if (segment.rest) continue;
        for (std::size_t s = segment.first_step; s < segment.end_step; ++s) {
          std::uint64_t want = 0;
          for (std::size_t l = 0; l < kWorkerBatch; ++l) {
            sampler.draw(first + l, worker);
            want += evaluator.relative_load(j, s, worker) < 1.0 ? 1U : 0U;
          }
          EXPECT_EQ(capable[s], want) << "joint " << j << " step " << s;
        }
      }
      for (std::size_t l = 0; l < kWorkerBatch; ++l) {
        sampler.draw(first + l, worker);
        const long before_one = g_allocations.load();
        const ShiftOutcome one = evaluator.evaluate(j, worker, one_probes, one_capacity);
        EXPECT_EQ(g_allocations.load() - before_one, 0);
        EXPECT_EQ(one.endurance_s, outcomes[l].endurance_s) << first + l;
        EXPECT_EQ(one.exhausted_cycle, outcomes[l].exhausted_cycle);
        for (std::size_t t = 0; t < n_times; ++t) EXPECT_EQ(one_capacity[t], batch_capacity[l * n_times + t]);
        exhausted += std::isfinite(one.endurance_s) ? 1 : 0;
      }
    }
  }
  EXPECT_GT(exhausted, 0);
}

TEST(PhaseFatigueBatch, SameBitsAsPerWorkerAndNoAllocation) { expect_same_bits(kStudy); }

TEST(PhaseFatigueBatch, SameBitsForAStrengthThatChangesWithTheStep) {
  const std::string text = anderson_study();
  ASSERT_NE(PhaseTaskModel(parse_study(text, "t.yaml")).step_strength(0), nullptr);
  expect_same_bits(text);
}

}  // namespace
}  // namespace ergopop::studies
