// The batched draw (eight-lane Philox and normal transform, distributions/*_lanes.hpp) against the second
// route it must equal bit for bit: the per-worker draw through WorkerStream and Random123, for the drilling
// study and for a workforce with sampled sex, stature and mass.
#include "studies/pipeline/worker_sampler.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "studies/input/study_parser.hpp"
#include "studies/pipeline/worker_outcome.hpp"

namespace ergopop::studies {
namespace {

void expect_batches_equal_single_draws(const std::string& study_name) {
  const Study study = resolve_study(study_name);
  const StaticTaskModel model(study);
  const WorkerSampler sampler(study, model);
  WorkerBatch batch;
  // Includes a batch across the 2^32 boundary of the counter's low worker word.
  for (std::uint64_t first :
       {std::uint64_t{0}, std::uint64_t{8}, std::uint64_t{1'000'003}, (std::uint64_t{1} << 32) - 4}) {
    sampler.draw_batch(first, batch);
    for (std::size_t l = 0; l < kWorkerBatch; ++l) {
      WorkerDraws single;
      sampler.draw(first + l, single);
      const WorkerDraws lane = batch.worker(l);
      EXPECT_EQ(lane.sex, single.sex) << study_name << " worker " << first + l;
      EXPECT_EQ(lane.stature_m, single.stature_m) << study_name << " worker " << first + l;
      EXPECT_EQ(lane.mass_kg, single.mass_kg) << study_name << " worker " << first + l;
      EXPECT_EQ(lane.strength_z, single.strength_z) << study_name << " worker " << first + l;
      EXPECT_EQ(lane.resistance_min, single.resistance_min) << study_name << " worker " << first + l;
    }
  }
}

TEST(WorkerSampler, BatchEqualsPerWorkerDrawDrilling) { expect_batches_equal_single_draws("drilling"); }

TEST(WorkerSampler, BatchEqualsPerWorkerDrawMixedWorkforce) {
  expect_batches_equal_single_draws("drilling_mixed_workforce");
}

// The eight-lane joint evaluation against the per-worker one, bit for bit, on the same draws.
void expect_lanes_equal_single_outcomes(const std::string& study_name) {
  const Study study = resolve_study(study_name);
  const StaticTaskModel model(study);
  const WorkerSampler sampler(study, model);
  WorkerBatch batch;
  JointOutcomeLanes lanes;
  for (std::uint64_t first = 0; first < 4000; first += kWorkerBatch) {
    sampler.draw_batch(first, batch);
    for (const ReportedJoint& joint : model.joints()) {
      evaluate_joint_lanes(joint, batch, lanes);
      for (std::size_t l = 0; l < kWorkerBatch; ++l) {
        const JointOutcome single = evaluate_joint(joint, batch.worker(l));
        EXPECT_EQ(lanes.met_s[l], single.met_s)
            << study_name << " " << joint.label << " worker " << first + l;
        EXPECT_EQ(lanes.decay_rate_per_s[l], single.decay_rate_per_s)
            << study_name << " " << joint.label << " worker " << first + l;
      }
    }
  }
}

TEST(WorkerSampler, LaneOutcomesEqualPerWorkerOutcomes) {
  expect_lanes_equal_single_outcomes("drilling");
  expect_lanes_equal_single_outcomes("drilling_mixed_workforce");
}

TEST(WorkerSampler, BatchDrawsDifferAcrossWorkers) {
  // Guards the comparison above against a sampler that ignores the worker index.
  const Study study = resolve_study("drilling");
  const StaticTaskModel model(study);
  const WorkerSampler sampler(study, model);
  WorkerBatch batch;
  sampler.draw_batch(0, batch);
  EXPECT_NE(batch.strength_z[0][0], batch.strength_z[0][1]);
  EXPECT_NE(batch.resistance_min[0][0], batch.resistance_min[0][1]);
}

}  // namespace
}  // namespace ergopop::studies

namespace ergopop::studies {
namespace {

// The drilling study with its two strength actions correlated by rho.
Study correlated_drilling(double rho) {
  Study study = resolve_study("drilling");
  study.population.strength_correlation.actions = {"shoulder_flexion", "elbow_flexion"};
  study.population.strength_correlation.matrix = {{1.0, rho}, {rho, 1.0}};
  return study;
}

TEST(WorkerSampler, StrengthScoresHaveTheStudysCorrelation) {
  // Sample correlation of n bivariate normals: SE ≈ (1 − ρ²)/√n = 0.64/√200000 = 0.0014 at ρ = 0.6.
  constexpr double kRho = 0.6;
  constexpr int kWorkers = 200'000;
  const Study study = correlated_drilling(kRho);
  const StaticTaskModel model(study);
  const WorkerSampler sampler(study, model);
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int i = 0; i < kWorkers; ++i) {
    WorkerDraws w;
    sampler.draw(static_cast<std::uint64_t>(i), w);
    const double x = w.strength_z[0];
    const double y = w.strength_z[1];
    sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
  }
  const double n = kWorkers;
  const double r = (sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
  EXPECT_NEAR(r, kRho, 4 * 0.0014);
  EXPECT_NEAR(sxx / n, 1.0, 4 * std::sqrt(2.0 / n));  // still standard normal margins
  EXPECT_NEAR(syy / n, 1.0, 4 * std::sqrt(2.0 / n));
}

TEST(WorkerSampler, CorrelationKeepsTheFirstActionsScoreAndBatchesEqualSingleDraws) {
  // L's first row is (1, 0): the first slot's score is its independent draw, whatever ρ.
  const Study independent = resolve_study("drilling");
  const Study correlated = correlated_drilling(0.8);
  const StaticTaskModel model(correlated);
  const WorkerSampler a(independent, model);
  const WorkerSampler b(correlated, model);
  WorkerBatch batch;
  b.draw_batch(1000, batch);
  for (std::size_t l = 0; l < kWorkerBatch; ++l) {
    WorkerDraws wa;
    WorkerDraws wb;
    a.draw(1000 + l, wa);
    b.draw(1000 + l, wb);
    EXPECT_EQ(wa.strength_z[0], wb.strength_z[0]);
    EXPECT_NE(wa.strength_z[1], wb.strength_z[1]);
    // z₁ = ρ·w₀ + √(1 − ρ²)·w₁ (Cholesky of [[1, ρ], [ρ, 1]]).
    EXPECT_NEAR(wb.strength_z[1], 0.8 * wa.strength_z[0] + 0.6 * wa.strength_z[1], 1e-15);
    EXPECT_EQ(batch.worker(l).strength_z, wb.strength_z);
    EXPECT_EQ(batch.worker(l).resistance_min, wb.resistance_min);
  }
}

}  // namespace
}  // namespace ergopop::studies
