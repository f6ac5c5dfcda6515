// The Ma model against the drilling tables of Ma, Chablat, Bennis et al.: Table "Maximum
// endurance time of shoulder and elbow joints for drilling work" (MET table), Table "Normalized
// shoulder joint strength in the drilling operation" and Table "Normalized torque strength
// reduction for the population with higher fatigue resistance" (180 s reduction table).
//
// The relative loads are the test's own inputs, derived from the paper's MET table
// (docs/sources.md, "The drilling case"): inverting every cell gives, per column, one f for all
// three m rows; at the mean strength S, f = 0.3047 (shoulder) and 0.0984 (elbow); the columns
// S + kσ are strengths (1 + k·CV)·S at a fixed load with CV = 0.2311 (shoulder), 0.2458 (elbow),
// so f_k = f_S / (1 + k·CV), k = −2 … 2.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "models/fatigue_resistance.hpp"
#include "models/human_status.hpp"
#include "models/ma_fatigue.hpp"
#include "models/ma_fatigue_model.hpp"

namespace ergopop::models {
namespace {

constexpr double kShoulderLoadAtMeanStrength = 0.3047;
constexpr double kElbowLoadAtMeanStrength = 0.0984;
constexpr double kShoulderStrengthCv = 0.2311;
constexpr double kElbowStrengthCv = 0.2458;
constexpr std::array<int, 5> kStrengthColumns = {-2, -1, 0, 1, 2};  // S − 2σ … S + 2σ

double load_at_column(double load_at_mean, double cv, int k) { return load_at_mean / (1.0 + k * cv); }

constexpr double kPercent = 100.0;
// Percentage points: the printed cells lie within 0.4 points of the closed form (docs/sources.md, "The
// drilling case").
constexpr double kTablePointTolerance = 0.6;
constexpr double kMetRelativeTolerance = 0.01;

// ---- MET table, seconds; rows m̄ − σ, m̄, m̄ + σ; columns S − 2σ … S + 2σ ----
constexpr std::array<std::array<double, 5>, 3> kShoulderMetTable = {{
    {19.34, 45.05, 75.226, 108.81, 145.16},
    {45.489, 105.96, 176.94, 255.94, 341.44},
    {71.639, 166.87, 278.65, 403.07, 537.71},
}};
constexpr std::array<std::array<double, 5>, 3> kElbowMetTable = {{
    {230.61, 424.27, 640.47, 873.52, 1120.1},
    {438.27, 806.3, 1217.2, 1660.1, 2128.6},
    {645.92, 1188.3, 1793.9, 2446.6, 3137.2},
}};

void expect_met_table(MuscleGroup group, double load_at_mean, double cv,
                      const std::array<std::array<double, 5>, 3>& table) {
  const FatigueResistance r = default_fatigue_resistance(group);
  const std::array<double, 3> rows = {r.mean_min - r.sd_min, r.mean_min, r.mean_min + r.sd_min};
  for (std::size_t row = 0; row < rows.size(); ++row) {
    for (std::size_t col = 0; col < kStrengthColumns.size(); ++col) {
      const double f = load_at_column(load_at_mean, cv, kStrengthColumns[col]);
      const std::array<LoadSegment, 1> hold{{{1e6, f}}};
      const double endurance = MaFatigueModel(rows[row]).endurance_s(hold);
      EXPECT_NEAR(endurance, table[row][col], kMetRelativeTolerance * table[row][col])
          << to_string(group) << " row " << row << " column " << col;
    }
  }
}

TEST(MaPaperTables, ShoulderMetTable) {
  expect_met_table(MuscleGroup::shoulder, kShoulderLoadAtMeanStrength, kShoulderStrengthCv,
                   kShoulderMetTable);
}

TEST(MaPaperTables, ElbowMetTable) {
  expect_met_table(MuscleGroup::elbow, kElbowLoadAtMeanStrength, kElbowStrengthCv, kElbowMetTable);
}

// ---- Normalized shoulder strength, m̄ = 0.7562, f = 0.3047, every 30 s ----
// The paper's 30 s entry is the odd one out: the mean decay rate it implies, −ln(HS_i/HS_max)/t_i,
// is 2.7 % below the closed form's f/(60 m), where the later entries' are 0.2–1.4 % below (the
// closed form gives 81.8 % at 30 s, printed 82.2 %). The printed ΔHS rows are differences of the
// printed HS row, so they inherit the offset (17.8 % vs 18.2 % computed). All within 0.6 points.
constexpr std::array<double, 7> kNormalizedTimes = {0, 30, 60, 90, 120, 150, 180};
constexpr std::array<double, 7> kNormalizedStrength = {100, 82.2, 67.2, 54.9, 44.8, 36.6, 30.1};
// (HS_i − HS_{i+1})/HS_max: the paper prints the loss over each 30 s hole in the column of the
// hole's end time (0 % under 0 s), so column c ≥ 1 is step_loss(c − 1).
constexpr std::array<double, 7> kStepLoss = {0, 17.8, 15.0, 12.3, 10.1, 8.2, 6.5};
constexpr std::array<double, 7> kCumulativeLoss = {0, 17.8, 32.8, 45.1, 55.2, 63.4, 69.9};

HumanStatusHistory drilling_shoulder_status() {
  const double m = default_fatigue_resistance(MuscleGroup::shoulder).mean_min;
  // Six holes of 30 s each at the same load (the paper's continuous drilling).
  const std::vector<LoadSegment> holes(6, LoadSegment{30.0, kShoulderLoadAtMeanStrength});
  std::vector<double> times(kNormalizedTimes.begin(), kNormalizedTimes.end());
  std::vector<double> capacity(times.size());
  MaFatigueModel(m).capacity(holes, times, capacity);
  const std::array<double, 1> mvc_nm{1.0};  // normalized measures do not depend on the MVC
  return HumanStatusHistory::from_capacities({"shoulder"}, mvc_nm, times, capacity);
}

TEST(MaPaperTables, NormalizedShoulderStrength) {
  const HumanStatusHistory hs = drilling_shoulder_status();
  for (std::size_t i = 0; i < kNormalizedTimes.size(); ++i) {
    EXPECT_NEAR(kPercent * hs.normalized(i, 0), kNormalizedStrength[i], kTablePointTolerance)
        << "t = " << kNormalizedTimes[i];
    EXPECT_NEAR(kPercent * hs.cumulative_loss(i, 0), kCumulativeLoss[i], kTablePointTolerance)
        << "t = " << kNormalizedTimes[i];
    if (i > 0) {
      EXPECT_NEAR(kPercent * hs.step_loss(i - 1, 0), kStepLoss[i], kTablePointTolerance)
          << "t = " << kNormalizedTimes[i];
    }
  }
}

TEST(MaPaperTables, ThirtySecondEntryIsTheOddOneOut) {
  // Documents the inconsistency above: the rate implied by the 30 s entry departs from the
  // closed-form rate by more than 2 % (rounding to 0.1 % explains at most 0.3 %), the later
  // entries' by less than 1.5 %.
  const double m = default_fatigue_resistance(MuscleGroup::shoulder).mean_min;
  const double model_rate = kShoulderLoadAtMeanStrength / (m * 60.0);
  const auto implied_rate = [](std::size_t i) {
    return -std::log(kNormalizedStrength[i] / kPercent) / kNormalizedTimes[i];
  };
  EXPECT_GT(std::fabs(implied_rate(1) / model_rate - 1.0), 0.02);
  for (std::size_t i = 2; i < kNormalizedTimes.size(); ++i) {
    EXPECT_NEAR(implied_rate(i) / model_rate, 1.0, 0.015) << "t = " << kNormalizedTimes[i];
  }
}

// ---- 180 s reduction, rows m̄, m̄ + σ, m̄ + 2σ (shoulder); columns S − 2σ … S + 2σ; kBlank = blank ----
constexpr double kBlank = -1.0;
constexpr std::array<std::array<double, 5>, 3> kReductionTable = {{
    {kBlank, kBlank, 69.9, 62.5, 56.3},
    {kBlank, 63.2, 53.2, 46.4, 40.8},
    {64.9, 51.9, 43.0, 36.7, 31.9},
}};
constexpr double kTaskDurationS = 180.0;

double reduction_cell(std::size_t row, std::size_t col) {
  const FatigueResistance r = default_fatigue_resistance(MuscleGroup::shoulder);
  const double m = r.mean_min + static_cast<double>(row) * r.sd_min;
  const double f = load_at_column(kShoulderLoadAtMeanStrength, kShoulderStrengthCv, kStrengthColumns[col]);
  const std::array<LoadSegment, 1> hold{{{kTaskDurationS, f}}};
  const std::array<double, 1> at_end{kTaskDurationS};
  std::array<double, 1> capacity{};
  MaFatigueModel(m).capacity(hold, at_end, capacity);
  return kPercent * (1.0 - capacity[0]);
}

double met_cell_s(std::size_t row, std::size_t col) {
  const FatigueResistance r = default_fatigue_resistance(MuscleGroup::shoulder);
  const double f = load_at_column(kShoulderLoadAtMeanStrength, kShoulderStrengthCv, kStrengthColumns[col]);
  return ma::met_s(f, r.mean_min + static_cast<double>(row) * r.sd_min);
}

TEST(MaPaperTables, ReductionAfter180Seconds) {
  for (std::size_t row = 0; row < kReductionTable.size(); ++row) {
    for (std::size_t col = 0; col < kStrengthColumns.size(); ++col) {
      if (kReductionTable[row][col] == kBlank) continue;
      EXPECT_NEAR(reduction_cell(row, col), kReductionTable[row][col], kTablePointTolerance)
          << "row " << row << " column " << col;
    }
  }
}

TEST(MaPaperTables, BlankReductionCellsAreTheLargeReductionsNotTheShortEndurances) {
  // The paper is inconsistent about its blanks: they are not the cells with MET < 180 s, since
  // two printed cells have MET < 180 s (m̄ + σ at S − σ: 166.9 s; m̄ + 2σ at S − 2σ: 97.8 s).
  // What separates them is the reduction: every blank cell would exceed 75 %, every printed one
  // stays at or below about 70 %.
  EXPECT_LT(met_cell_s(1, 1), kTaskDurationS);
  EXPECT_LT(met_cell_s(2, 0), kTaskDurationS);
  for (std::size_t row = 0; row < kReductionTable.size(); ++row) {
    for (std::size_t col = 0; col < kStrengthColumns.size(); ++col) {
      if (kReductionTable[row][col] == kBlank) {
        EXPECT_GT(reduction_cell(row, col), 75.0) << "row " << row << " column " << col;
        EXPECT_LT(met_cell_s(row, col), kTaskDurationS);
      } else {
        EXPECT_LT(reduction_cell(row, col), 70.5) << "row " << row << " column " << col;
      }
    }
  }
}

}  // namespace
}  // namespace ergopop::models
