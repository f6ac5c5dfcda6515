// The batched draw (eight-lane Philox and normal transform, distributions/*_lanes.hpp) against the second
// route it must equal bit for bit: the per-worker draw through WorkerStream and Random123, for the drilling
// study and for a workforce with sampled sex, stature and mass.
#include "studies/worker_sampler.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "studies/study_parser.hpp"
#include "studies/worker_outcome.hpp"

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
