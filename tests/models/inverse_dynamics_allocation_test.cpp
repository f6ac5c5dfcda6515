// The population engine's hot path must not allocate (docs/architecture.md, "The per-worker loop allocates
// nothing"): count heap allocations made inside inverse_dynamics and StaticTorqueBasis::torques. This program
// replaces the global operator new, which is why it is a test file of its own.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "models/inverse_dynamics.hpp"
#include "models/static_torque_basis.hpp"

#include "tests/support/counting_operator_new.hpp"

namespace ergopop::models {
namespace {

TEST(InverseDynamicsAllocation, CallsDoNotAllocate) {
  const BodyModel body = BodyModel::build({1.755, 78.0});
  const std::vector<LoadSpec> specs{{"right_hand", {-24.5, 0.0, -24.525}, {0.0, 0.5, 0.0}}};
  const std::vector<ExternalWrench> loads = resolve_loads(body, specs);
  InverseDynamicsWorkspace ws(body);
  const StaticTorqueBasis basis(body.reference_q(), specs);
  JointVector q = body.reference_q(), qd = JointVector::Constant(0.3), qdd = JointVector::Constant(-0.7);
  double sum = 0.0;
  const long before = g_allocations.load();
  for (int i = 0; i < 10; ++i) {
    q(11) += 0.01;
    sum += inverse_dynamics(body, q, qd, qdd, loads, ws).sum();
    sum += inverse_dynamics(body, q, qd, qdd, loads, ws, kGravityWorld, BodySupport::standing).sum();
    sum += basis.torques(1.7 + 0.01 * i, 70.0).sum();
  }
  const long during = g_allocations.load() - before;
  EXPECT_EQ(during, 0);
  EXPECT_TRUE(std::isfinite(sum));
  // The counter works: a vector's growth is seen.
  const long probe = g_allocations.load();
  std::vector<double> grows(100);
  EXPECT_GT(g_allocations.load(), probe);
  EXPECT_EQ(grows.size(), 100u);
}

}  // namespace
}  // namespace ergopop::models
