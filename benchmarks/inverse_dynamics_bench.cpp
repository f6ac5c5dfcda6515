// One inverse-dynamics call on the full 28-joint body, static and with velocities and accelerations, and
// the per-worker static torque basis (the population engine's hot path: docs/architecture.md, "The
// per-worker loop allocates nothing").
#include <benchmark/benchmark.h>

#include <numbers>
#include <vector>

#include "models/inverse_dynamics.hpp"
#include "models/static_torque_basis.hpp"

namespace {

using ergopop::models::BodyModel;
using ergopop::models::JointVector;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// The paper's drilling posture with 2.5 kg in each hand.
JointVector drilling_q() {
  JointVector angle = JointVector::Zero();
  for (const char* joint : {"right_shoulder_flexion", "left_shoulder_flexion"})
    angle(ergopop::models::joint_index(joint)) = 30 * kRadPerDeg;
  for (const char* joint : {"right_elbow_flexion", "left_elbow_flexion"})
    angle(ergopop::models::joint_index(joint)) = 90 * kRadPerDeg;
  return ergopop::models::q_from_anatomical(angle);
}

const std::vector<ergopop::models::LoadSpec> kDrill{
    {"right_hand", {0.0, 0.0, -24.525}, Eigen::Vector3d::Zero()},
    {"left_hand", {0.0, 0.0, -24.525}, Eigen::Vector3d::Zero()}};

void run_inverse_dynamics(benchmark::State& state, const JointVector& qd, const JointVector& qdd) {
  const BodyModel body = BodyModel::build({1.755, 78.0});
  const auto loads = ergopop::models::resolve_loads(body, kDrill);
  ergopop::models::InverseDynamicsWorkspace ws(body);
  JointVector q = drilling_q();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q.data());
    const JointVector& tau = ergopop::models::inverse_dynamics(body, q, qd, qdd, loads, ws);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
}

void BM_InverseDynamicsStatic(benchmark::State& state) {
  run_inverse_dynamics(state, JointVector::Zero(), JointVector::Zero());
}
BENCHMARK(BM_InverseDynamicsStatic);

void BM_InverseDynamicsMoving(benchmark::State& state) {
  JointVector qd, qdd;
  for (int j = 0; j < ergopop::models::kJointCount; ++j) {
    qd(j) = 0.1 * (j % 5) - 0.2;
    qdd(j) = 0.3 * (j % 7) - 0.9;
  }
  run_inverse_dynamics(state, qd, qdd);
}
BENCHMARK(BM_InverseDynamicsMoving);

void BM_StaticTorqueBasisTorques(benchmark::State& state) {
  const ergopop::models::StaticTorqueBasis basis(drilling_q(), kDrill);
  double stature_m = 1.755, mass_kg = 78.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(stature_m);
    benchmark::DoNotOptimize(mass_kg);
    JointVector tau = basis.torques(stature_m, mass_kg);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_StaticTorqueBasisTorques);

void BM_StaticTorqueBasisOneJoint(benchmark::State& state) {
  const ergopop::models::StaticTorqueBasis basis(drilling_q(), kDrill);
  const int shoulder = ergopop::models::joint_index("right_shoulder_flexion");
  double stature_m = 1.755, mass_kg = 78.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(stature_m);
    benchmark::DoNotOptimize(mass_kg);
    benchmark::DoNotOptimize(basis.torque_nm(shoulder, stature_m, mass_kg));
  }
}
BENCHMARK(BM_StaticTorqueBasisOneJoint);

}  // namespace
