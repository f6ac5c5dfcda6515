// studies/runs/study_size: the documented estimate (study_size.hpp) by hand for the shipped drilling studies,
// and the refusals of the runaway cases with the estimate in the message.
#include "studies/runs/study_size.hpp"

#include <gtest/gtest.h>

#include <string>

#include "studies/input/input_error.hpp"
#include "studies/input/study_parser.hpp"

namespace ergopop::studies {
namespace {

std::string error_of(const Study& study, std::uint64_t workers) {
  try {
    check_study_size(study, workers);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StudySize, DrillingByHand) {
  // drilling: J = 2, T = 180 s every 30 s: R = floor(180/30) + 2 = 8 (the estimate's bound; 7 are reported),
  // held posture S = 1, grid G = 2 joints × 5 strength σ × (3 + 3) resistance σ = 60.
  const StudySize size = estimate_study_size(resolve_study("drilling"), 20'000);
  EXPECT_EQ(size.joints, 2U);
  EXPECT_EQ(size.reporting_times, 8U);
  EXPECT_EQ(size.load_segments, 1U);
  EXPECT_EQ(size.grid_cells, 60U);
  EXPECT_DOUBLE_EQ(size.work, (20'000.0 + 60.0) * 2 * (1 + 8));
  EXPECT_DOUBLE_EQ(size.memory_bytes, 8.0 * (20'000.0 * 2 * 2 + 60.0 * 8));
  EXPECT_DOUBLE_EQ(size.three_compartment_segments, 0.0);
}

TEST(StudySize, WorkRestByHand) {
  // drilling_work_rest: 30 s work, 10 s rest over the 1800 s horizon: 45 cycles, S = 90 segments; the load
  // history stores every worker's endurance and 8 capacities.
  const StudySize size = estimate_study_size(resolve_study("drilling_work_rest"), 1'000);
  EXPECT_EQ(size.load_segments, 90U);
  EXPECT_DOUBLE_EQ(size.work, (1'000.0 + 60.0) * 2 * (90 + 8));
  EXPECT_DOUBLE_EQ(size.memory_bytes, 8.0 * (1'000.0 * 2 * 9 + 60.0 * 8));
  EXPECT_EQ(error_of(resolve_study("drilling_work_rest"), 1'000'000), "");
}

TEST(StudySize, WorkRestBeyondTheExactLimitStreamsInMemoryIndependentOfTheWorkers) {
  // drilling_work_rest with the estimate's R = 8: exact while N × 2 × 9 ≤ 5·10⁷
  // (kExactValueLimit), N ≤ 2 777 777; beyond, Q = R + 2 = 10 sketches per joint in 2·64 + 1
  // accumulators of 4.5 × 8192 doubles each (study_size.hpp), whatever N: 12 500 001 workers (the first the
  // old store limit of 2·10⁸ values, 2 × 8 per worker, refused) and 10× that need the same, and neither is
  // refused.
  const Study study = resolve_study("drilling_work_rest");
  const double grid = 60.0 * 8;
  EXPECT_DOUBLE_EQ(estimate_study_size(study, 2'777'777).memory_bytes, 8.0 * (2'777'777.0 * 2 * 9 + grid));
  const double streaming = 8.0 * (10.0 * 2 * 129 * 4.5 * 8192 + grid);  // 0.68 GB
  EXPECT_DOUBLE_EQ(estimate_study_size(study, 2'777'778).memory_bytes, streaming);
  EXPECT_DOUBLE_EQ(estimate_study_size(study, 12'500'001).memory_bytes, streaming);
  EXPECT_DOUBLE_EQ(estimate_study_size(study, 125'000'010).memory_bytes, streaming);
  EXPECT_EQ(error_of(study, 12'500'001), "");
  EXPECT_EQ(error_of(study, 125'000'010), "");
}

TEST(StudySize, RunawaySchedulesAreRefusedWithTheEstimate) {
  // The case: a 1 ms work–rest schedule at the default population (about 10 hours before).
  Study study = resolve_study("drilling_work_rest");
  study.task.schedule->work_s = 0.001;
  study.task.schedule->rest_s = 0.001;
  const std::string message = error_of(study, 1'000'000);
  EXPECT_EQ(message.rfind("built-in:drilling_work_rest: the run would take about 3.6e+12 segment evaluations "
                          "(1000000 workers × 2 joints × (1800000 load segments + 8 reporting times))",
                          0),
            0U)
      << message;
  // A 3CC joint under 0.5 s phases: 257 loads × 3600 segments to tabulate (140 s before, for one worker).
  study.task.schedule->work_s = 0.5;
  study.task.schedule->rest_s = 0.5;
  study.joints.resize(1);
  study.joints[0].fatigue_model = "three_compartment";
  EXPECT_NE(error_of(study, 1).find("about 9.3e+05 segments (257 loads × 3600 load segments"),
            std::string::npos)
      << error_of(study, 1);
}

TEST(StudySize, ValidateWithTooManyWorkersIsRefused) {
  // 10^8 cohorts of 10^6 workers (the issue: validate accepted 10^14 workers).
  EXPECT_NE(
      error_of(resolve_study("validation_40_workers"), 100'000'000'000'000ULL).find("segment evaluations"),
      std::string::npos);
}

}  // namespace
}  // namespace ergopop::studies
