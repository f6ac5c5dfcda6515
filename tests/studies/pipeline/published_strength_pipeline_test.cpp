// A study with published strength (the built-in pedal_hold, anderson_2007): every worker's relative load
// equals |τ| / max(0, S + z·σ) with S and σ computed by the model's own function for that worker's sex,
// age, stature and mass at the task's knee and ankle angles (models/anderson_2007_strength.hpp, a second
// route), the ages lie in the study's ranges, and the calibrated drilling study draws no age.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "models/anderson_2007_strength.hpp"
#include "models/harbo_2012_strength.hpp"
#include "models/joint_table.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/static_task_model.hpp"
#include "studies/pipeline/worker_outcome.hpp"
#include "studies/pipeline/worker_sampler.hpp"

namespace ergopop::studies {
namespace {

TEST(PublishedStrengthPipeline, WorkerStrengthIsTheModelsForThatWorker) {
  const Study study = resolve_study("pedal_hold");
  const StaticTaskModel model(study);
  const WorkerSampler sampler(study, model);
  ASSERT_EQ(model.joints().size(), 2U);
  const double knee_rad = 80.0 * std::numbers::pi / 180.0;
  bool saw_woman = false;
  for (std::uint64_t i = 0; i < 200; ++i) {
    WorkerDraws w;
    sampler.draw(i, w);
    const AgeRange& range = (*study.population.age_years)[static_cast<std::size_t>(models::sex_index(w.sex))];
    EXPECT_GE(w.age_years, range.min_years);
    EXPECT_LE(w.age_years, range.max_years);
    saw_woman = saw_woman || w.sex == models::Sex::female;
    for (const ReportedJoint& joint : model.joints()) {
      const models::JointAction action = joint.label == "knee" ? models::JointAction::knee_extension
                                                               : models::JointAction::ankle_plantarflexion;
      const double angle = joint.label == "knee" ? knee_rad : 0.0;
      const models::Anderson2007Strength s =
          models::anderson_2007_strength(action, w.sex, w.age_years, w.stature_m, w.mass_kg, angle, 0.0);
      // Bounded by Harbo 2012's prediction + 3 residual SDs (models/published_strength_law.hpp).
      const models::HarboPrediction bound = models::harbo_2012_predict(
          *models::harbo_2012_equation_for(action), w.sex, w.age_years, w.stature_m, w.mass_kg);
      const double strength =
          std::min(bound.mean_nm + 3.0 * bound.sd_nm,
                   std::max(0.0, s.total_mean_nm() + w.strength_z[joint.action_slot] * s.active_sd_nm));
      const double expected = std::abs(joint.torque_nm(w.stature_m, w.mass_kg)) / strength;
      EXPECT_NEAR(relative_load(joint, w), expected, 1e-12 * expected) << joint.label << " worker " << i;
    }
  }
  EXPECT_TRUE(saw_woman);
}

TEST(PublishedStrengthPipeline, BatchDrawsGiveTheSameBitsAsSingleDraws) {
  const Study study = resolve_study("pedal_hold");
  const StaticTaskModel model(study);
  const WorkerSampler sampler(study, model);
  WorkerBatch batch;
  sampler.draw_batch(64, batch);
  JointOutcomeLanes lanes;
  evaluate_joint_lanes(model.joints()[0], batch, lanes);
  for (std::size_t l = 0; l < kWorkerBatch; ++l) {
    WorkerDraws w;
    sampler.draw(64 + l, w);
    EXPECT_EQ(batch.age_years[l], w.age_years);
    EXPECT_EQ(lanes.met_s[l], evaluate_joint(model.joints()[0], w).met_s);
  }
}

TEST(PublishedStrengthPipeline, KneeAndAnkleAreLoadedInTheirActionsDirection) {
  // The pedal pushes the foot back and up: the knee extensors and the plantarflexors hold it, so the
  // anatomical torques the muscles must supply are negative (extension, plantarflexion).
  const StaticTaskModel model(resolve_study("pedal_hold"));
  for (const ReportedJoint& joint : model.joints()) EXPECT_LT(joint.reference_torque_nm, 0.0) << joint.label;
}

TEST(PublishedStrengthPipeline, CalibratedStudiesDrawNoAge) {
  const Study study = resolve_study("drilling");
  const StaticTaskModel model(study);
  const WorkerSampler sampler(study, model);
  WorkerDraws w;
  sampler.draw(3, w);
  EXPECT_EQ(w.age_years, 0.0);
  EXPECT_FALSE(model.joints()[0].published);
}

}  // namespace
}  // namespace ergopop::studies
