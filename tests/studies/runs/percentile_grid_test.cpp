// The drilling study's percentile grid against the paper's tables (Ma, Chablat, Bennis et al.),
// computed through the whole pipeline: study file -> inverse dynamics -> calibrated strength ->
// Ma closed forms.
#include "studies/runs/percentile_grid.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "models/anthropometric_population.hpp"
#include "models/drilling_calibration.hpp"
#include "studies/input/study_parser.hpp"

namespace ergopop::studies {
namespace {

struct Drilling : ::testing::Test {
  Study study = resolve_study("drilling");
  StaticTaskModel model{study};
  PercentileGrid grid = build_percentile_grid(study, model);
  const JointGrid& shoulder() const { return grid.joints.at(0); }
  const JointGrid& elbow() const { return grid.joints.at(1); }
};

// The study file's calibration targets are the derived constants' (models/drilling_calibration.hpp)
// and its body is the project's reference man (models/anthropometric_population.hpp).
TEST_F(Drilling, StudyUsesTheDerivedCalibrationAndReferenceBody) {
  EXPECT_DOUBLE_EQ(study.population.reference_stature_m, models::kProjectReferenceMale.stature_m);
  EXPECT_DOUBLE_EQ(study.population.reference_mass_kg, models::kProjectReferenceMale.mass_kg);
  EXPECT_EQ(study.joints.at(0).strength.relative_load_at_mean, models::drilling::kShoulder.relative_load);
  EXPECT_EQ(study.joints.at(0).strength.cv, models::drilling::kShoulder.strength_cv);
  EXPECT_EQ(study.joints.at(1).strength.relative_load_at_mean, models::drilling::kElbow.relative_load);
  EXPECT_EQ(study.joints.at(1).strength.cv, models::drilling::kElbow.strength_cv);
}

// Table "Maximum endurance time of shoulder and elbow joints for drilling work", seconds; rows
// m̄−σ, m̄, m̄+σ; columns S−2σ … S+2σ. Tolerance 1 %.
constexpr std::array<std::array<double, 5>, 3> kPaperShoulderMetS{{{19.34, 45.05, 75.226, 108.81, 145.16},
                                                                   {45.489, 105.96, 176.94, 255.94, 341.44},
                                                                   {71.639, 166.87, 278.65, 403.07, 537.71}}};
constexpr std::array<std::array<double, 5>, 3> kPaperElbowMetS{{{230.61, 424.27, 640.47, 873.52, 1120.1},
                                                                {438.27, 806.3, 1217.2, 1660.1, 2128.6},
                                                                {645.92, 1188.3, 1793.9, 2446.6, 3137.2}}};

TEST_F(Drilling, MetGridMatchesPaperTable) {
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 5; ++c) {
      EXPECT_NEAR(shoulder().met_s[r][c], kPaperShoulderMetS[r][c], 0.01 * kPaperShoulderMetS[r][c])
          << r << c;
      EXPECT_NEAR(elbow().met_s[r][c], kPaperElbowMetS[r][c], 0.01 * kPaperElbowMetS[r][c]) << r << c;
    }
  }
}

// Table "Normalized shoulder joint strength in the drilling operation", HS_i/HS_max every 30 s,
// within 0.6 percentage points. The paper's 30 s entry (82.2 %) is its odd one out: the rate it
// implies differs from the other five, which agree with each other (docs/sources.md, "The drilling case"); it
// is still within 0.4 points of the closed form.
TEST_F(Drilling, NormalizedShoulderStrengthMatchesPaperTable) {
  constexpr std::array<double, 7> kPaper{1.000, 0.822, 0.672, 0.549, 0.448, 0.366, 0.301};
  ASSERT_EQ(grid.time_s.size(), kPaper.size());
  for (std::size_t i = 0; i < kPaper.size(); ++i) {
    EXPECT_DOUBLE_EQ(grid.time_s[i], 30.0 * static_cast<double>(i));
    EXPECT_NEAR(shoulder().normalized_strength[i], kPaper[i], 0.006) << grid.time_s[i];
  }
}

// Table "Normalized torque strength reduction for the population with higher fatigue
// resistance", rows m̄, m̄+σ, m̄+2σ, within 0.6 points. The paper's blank cells are not the cells
// that cannot sustain 180 s: it prints (m̄, S) with MET 176.9 s, (m̄+σ, S−σ) with 166.9 s and
// (m̄+2σ, S−2σ) with 97.8 s. Our reduction_at_end is empty exactly where MET < 180 s; the paper's
// printed cells are compared with the held-to-180 s value, which the paper evidently printed.
TEST_F(Drilling, ReductionGridMatchesPaperTable) {
  constexpr double kBlank = -1.0;
  constexpr std::array<std::array<double, 5>, 3> kPaper{{{kBlank, kBlank, 0.699, 0.625, 0.563},
                                                         {kBlank, 0.632, 0.532, 0.464, 0.408},
                                                         {0.649, 0.519, 0.430, 0.367, 0.319}}};
  constexpr std::array<std::array<bool, 5>, 3> kSustains{
      {{false, false, false, true, true}, {false, false, true, true, true}, {false, true, true, true, true}}};
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 5; ++c) {
      EXPECT_EQ(shoulder().reduction_at_end[r][c].has_value(), kSustains[r][c]) << r << c;
      if (kPaper[r][c] != kBlank) {
        EXPECT_NEAR(shoulder().reduction_if_held[r][c], kPaper[r][c], 0.006) << r << c;
      }
    }
  }
}

// The mean worker's relative loads come back out of inverse dynamics and the calibrated strength.
TEST_F(Drilling, ColumnsAreStrengthPercentilesAtFixedLoad) {
  EXPECT_NEAR(shoulder().relative_load[2], 0.3047, 1e-12);
  EXPECT_NEAR(shoulder().relative_load[0], 0.3047 / (1 - 2 * 0.2311), 1e-12);
  EXPECT_NEAR(elbow().relative_load[4], 0.0984 / (1 + 2 * 0.2458), 1e-12);
}

}  // namespace
}  // namespace ergopop::studies
