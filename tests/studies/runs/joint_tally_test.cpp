// studies/runs/joint_tally: counting, merging and summarising against hand-computed figures.
#include "studies/runs/joint_tally.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ergopop::studies {
namespace {

TEST(JointTally, CountsExhaustionByReportingTime) {
  const std::vector<double> times{0.0, 30.0, 60.0};
  JointTally tally(times.size());
  tally.add_not_sustaining(10.0, times);  // exhausted before 30 s and 60 s
  tally.add_not_sustaining(45.0, times);  // before 60 s only
  EXPECT_EQ(tally.not_sustaining, 2U);
  EXPECT_EQ(tally.exhausted, (std::vector<std::uint64_t>{0, 1, 2}));
}

TEST(JointTally, MergeAddsCountsAndMoments) {
  const std::vector<double> times{0.0, 30.0};
  JointTally a(times.size());
  JointTally b(times.size());
  a.met_s.add(10.0);
  b.met_s.add(20.0);
  b.add_not_sustaining(5.0, times);
  a.merge(b);
  EXPECT_EQ(a.met_s.count(), 2U);
  EXPECT_DOUBLE_EQ(a.met_s.mean(), 15.0);
  EXPECT_EQ(a.not_sustaining, 1U);
  EXPECT_EQ(a.exhausted[1], 1U);
}

TEST(JointTally, CapacityMomentsMirrorIntoTheReduction) {
  // Capacities 0.6 and 0.8 at T: reductions 0.4 and 0.2, mean 0.3, SD √0.02 = 0.1414, min 0.2, max 0.4.
  JointTally tally(1);
  tally.end_outcome.add(0.6);
  tally.end_outcome.add(0.8);
  tally.add_not_sustaining(1.0, std::vector<double>{0.0});
  JointPopulation out;
  summarise_tally(tally, EndOutcome::capacity, 4, out);
  EXPECT_NEAR(out.reduction_at_end.mean, 0.3, 1e-15);
  EXPECT_NEAR(out.reduction_at_end.sd, 0.1414213562373095, 1e-15);
  EXPECT_NEAR(out.reduction_at_end.min, 0.2, 1e-15);
  EXPECT_NEAR(out.reduction_at_end.max, 0.4, 1e-15);
  EXPECT_LT(out.reduction_at_end.mean_ci95.lower, 0.3);
  EXPECT_EQ(out.fraction_not_sustaining, 0.25);  // 1 of 4 workers
  // The same figures given as reductions are summarised as they are.
  JointTally direct(1);
  direct.end_outcome.add(0.4);
  direct.end_outcome.add(0.2);
  JointPopulation same;
  summarise_tally(direct, EndOutcome::reduction, 4, same);
  EXPECT_NEAR(same.reduction_at_end.mean, 0.3, 1e-15);
  EXPECT_NEAR(same.reduction_at_end.min, 0.2, 1e-15);
}

}  // namespace
}  // namespace ergopop::studies
