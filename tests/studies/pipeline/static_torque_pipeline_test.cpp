// The torques the population pipeline uses (ReportedJoint::torque_nm, τ = H·(M·a + b) + c from
// models::StaticTorqueBasis) against the reference route they shortcut: full recursive Newton–Euler
// (models::inverse_dynamics) on the body built for each worker's stature H and mass M, at the study's
// posture and loads, in the anatomical sense (models::anatomical_torque). The shortcut must agree
// with the reference to 1e-9 relative; the two differ only by floating-point rounding, since the body model's
// torques are exactly linear in M and in H (masses ∝ M, lever arms ∝ H).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "models/body_model.hpp"
#include "models/inverse_dynamics.hpp"
#include "models/joint_table.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/static_task_model.hpp"

namespace ergopop::studies {
namespace {

constexpr double kRelativeTolerance = 1e-9;  // the shortcut against full Newton–Euler

// Anatomical-sense joint torques of a body of stature H and mass M by full Newton–Euler.
models::JointVector newton_euler_torques(const Study& study, double stature_m, double mass_kg) {
  const models::BodyModel body = models::BodyModel::build({stature_m, mass_kg});
  const std::vector<models::ExternalWrench> wrenches = models::resolve_loads(body, study.task.state.loads);
  models::InverseDynamicsWorkspace ws(body);
  const models::JointVector zero = models::JointVector::Zero();
  return models::anatomical_torque(
      models::inverse_dynamics(body, study.task.state.q(), zero, zero, wrenches, ws));
}

void expect_pipeline_equals_newton_euler(const Study& study) {
  const StaticTaskModel model(study);
  ASSERT_FALSE(model.joints().empty());
  // Short and light to tall and heavy, beyond the population's range (5th–95th percentiles are
  // about 1.64–1.88 m, 60–100 kg), including the reference body.
  const double statures_m[] = {1.50, 1.759, 1.95};
  const double masses_kg[] = {45.0, 78.9, 130.0};
  for (double stature_m : statures_m) {
    for (double mass_kg : masses_kg) {
      const models::JointVector reference = newton_euler_torques(study, stature_m, mass_kg);
      for (const ReportedJoint& joint : model.joints()) {
        const double expected = reference(joint.joint);
        ASSERT_GT(std::abs(expected), 1.0) << joint.label;  // a loaded joint: the comparison means something
        EXPECT_NEAR(joint.torque_nm(stature_m, mass_kg), expected, kRelativeTolerance * std::abs(expected))
            << study.name << " " << joint.label << " H = " << stature_m << " m, M = " << mass_kg << " kg";
      }
    }
  }
}

TEST(StaticTorquePipeline, DrillingStudyEqualsNewtonEuler) {
  expect_pipeline_equals_newton_euler(resolve_study("drilling"));
}

TEST(StaticTorquePipeline, PureMomentAtTheHandEqualsNewtonEuler) {
  // A drill's reaction moment at the right hand exercises the constant term c, which does not scale.
  Study study = resolve_study("drilling");
  models::LoadSpec moment;
  moment.point = "right_hand";
  moment.moment_world_nm = {1.5, -2.0, 0.7};
  study.task.state.loads.push_back(moment);
  expect_pipeline_equals_newton_euler(study);
}

TEST(StaticTorquePipeline, MixedWorkforceStudyEqualsNewtonEuler) {
  expect_pipeline_equals_newton_euler(resolve_study("drilling_mixed_workforce"));
}

}  // namespace
}  // namespace ergopop::studies
