// The paper's percentile tables under a work-rest schedule (studies/drilling_work_rest.yaml: drill 30 s,
// rest 10 s, Ma et al. 2010's recovery R = 2.4 min⁻¹), against hand recurrences of the closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "models/fatigue_model.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/runs/percentile_grid.hpp"

namespace ergopop::studies {
namespace {

constexpr double kRecoveryPerS = 2.4 / 60;

// Capacity after `t_s` seconds of the cycle, stepping whole seconds (work in [40k, 40k + 30)).
double hand_capacity(double f, double m_min, int t_s) {
  double c = 1.0;
  for (int s = 0; s < t_s; ++s)
    c = (s % 40) < 30 ? c * std::exp(-f / (60 * m_min)) : 1.0 - (1.0 - c) * std::exp(-kRecoveryPerS);
  return c;
}

TEST(PercentileGridSchedule, CellsFollowTheScheduleWithRecovery) {
  const Study study = resolve_study("drilling_work_rest");
  const StaticTaskModel model(study);
  const PercentileGrid grid = build_percentile_grid(study, model);
  const JointGrid& shoulder = grid.joints.at(0);
  // Columns S − 2σ … S + 2σ: the drilling calibration's f = 0.3047/(1 + 0.2311 k).
  ASSERT_NEAR(shoulder.relative_load[1], 0.3963, 1e-4);
  const double f_weak = shoulder.relative_load[1];
  const double f_weakest = shoulder.relative_load[0];
  const double m_low = shoulder.met_resistance_min[0];  // m̄ − σ = 0.3215 min
  // S − 2σ fails within the first 30 s: eq. 3, −m ln f / f (the paper's MET table, 19.34 s).
  EXPECT_NEAR(shoulder.met_s[0][0], -60 * m_low * std::log(f_weakest) / f_weakest, 1e-9);
  // S − σ survives the first phase (eq. 3 gives 45 s), rests 10 s, fails 27.1 s into the second phase.
  const double c1 = 1 - (1 - std::exp(-f_weak * 30 / (60 * m_low))) * std::exp(-kRecoveryPerS * 10);
  EXPECT_NEAR(shoulder.met_s[0][1], 40 + 60 * m_low * std::log(c1 / f_weak) / f_weak, 1e-9);
  // The mean worker recovers enough never to fail.
  EXPECT_EQ(shoulder.met_s[1][2], models::kNeverExhausted);
  // Reduction at 180 s of the mean worker (m̄, S), recovery included: by hand 34.1 % (69.9 % held).
  const double f_mean = shoulder.relative_load[2];
  const double m_mean = shoulder.reduction_resistance_min[0];
  ASSERT_TRUE(shoulder.reduction_at_end[0][2].has_value());
  EXPECT_NEAR(*shoulder.reduction_at_end[0][2], 1 - hand_capacity(f_mean, m_mean, 180), 1e-12);
  EXPECT_NEAR(*shoulder.reduction_at_end[0][2], 0.341, 0.001);
  // Normalized strength of the mean worker at every reporting time.
  for (std::size_t t = 0; t < grid.time_s.size(); ++t)
    EXPECT_NEAR(shoulder.normalized_strength[t],
                hand_capacity(f_mean, m_mean, static_cast<int>(grid.time_s[t])), 1e-12)
        << "t = " << grid.time_s[t];
}

}  // namespace
}  // namespace ergopop::studies
