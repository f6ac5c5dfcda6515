// The per-worker table (studies/runs/worker_table.hpp) against the population run of the same study and
// seed: the type-7 percentiles (Hyndman & Fan 1996, x[lo] + (h − lo)(x[lo+1] − x[lo]), h = (n − 1)p, the
// formula written out here) of its endurance and reduction columns equal the run's, to the bit, and its
// exhausted flags count the run's not_sustaining; its draws equal WorkerSampler::draw's one worker at a time
// (a second route: the table's closed form draws eight at a time); and it is the same for any thread count.
#include "studies/runs/worker_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "engine/report_percentiles.hpp"
#include "studies/input/input_error.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/static_task_model.hpp"
#include "studies/pipeline/worker_sampler.hpp"
#include "studies/runs/run_study.hpp"

namespace ergopop::studies {
namespace {

double type7(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double a = sorted[lo];
  const double b = sorted[hi];
  return b == a ? a : a + (h - std::floor(h)) * (b - a);
}

engine::RunOptions quiet(unsigned threads = 0) {
  engine::RunOptions options;
  options.show_progress = false;
  options.threads = threads;
  return options;
}

// The table's columns give the run's MET and reduction percentiles and its not-sustaining count, per joint.
void expect_table_matches_run(const Study& study) {
  const WorkerTable table = make_worker_table(study, study.workers, quiet());
  const RunResult run = run_study(study, quiet());
  ASSERT_EQ(table.joints.size(), run.population.joints.size());
  for (std::size_t j = 0; j < table.joints.size(); ++j) {
    const JointPopulation& joint = run.population.joints[j];
    EXPECT_EQ(table.joints[j], joint.label);
    std::vector<double> met(table.column(table.endurance_s, j).begin(),
                            table.column(table.endurance_s, j).end());
    std::sort(met.begin(), met.end());
    std::vector<double> reduction;
    for (double r : table.column(table.reduction_at_end, j))
      if (!std::isnan(r)) reduction.push_back(r);
    std::sort(reduction.begin(), reduction.end());
    for (std::size_t p = 0; p < engine::kReportPercentiles.size(); ++p) {
      EXPECT_EQ(type7(met, engine::kReportPercentiles[p]), joint.met_s.percentiles[p])
          << joint.label << " p" << p;
      EXPECT_EQ(type7(reduction, engine::kReportPercentiles[p]), joint.reduction_at_end.percentiles[p])
          << joint.label << " p" << p;
    }
    const auto first = table.exhausted.begin() + static_cast<std::ptrdiff_t>(j * table.workers);
    const std::uint64_t exhausted =
        std::accumulate(first, first + static_cast<std::ptrdiff_t>(table.workers), std::uint64_t{0});
    EXPECT_EQ(exhausted, joint.not_sustaining) << joint.label;
    EXPECT_EQ(reduction.size(), table.workers - joint.not_sustaining) << joint.label;
    EXPECT_GT(exhausted, 0U) << joint.label;  // the drilling studies have workers on both sides of T
    EXPECT_LT(exhausted, table.workers) << joint.label;
  }
}

TEST(WorkerTable, ClosedFormColumnsGiveTheRunsPercentiles) {
  Study study = resolve_study("drilling");
  study.workers = 3001;  // not a multiple of the batch (8) or of a block
  study.seed = 11;
  expect_table_matches_run(study);
}

TEST(WorkerTable, LoadHistoryColumnsGiveTheRunsPercentiles) {
  Study study = resolve_study("drilling_work_rest");
  study.workers = 2003;
  expect_table_matches_run(study);
}

TEST(WorkerTable, DrawsAreTheSamplersOneWorkerAtATime) {
  Study study = resolve_study("drilling_mixed_workforce");
  study.workers = 101;
  const WorkerTable table = make_worker_table(study, study.workers, quiet());
  const StaticTaskModel model(study);
  const WorkerSampler sampler(study, model);
  std::size_t women = 0;
  for (std::uint64_t i = 0; i < study.workers; ++i) {
    WorkerDraws w;
    sampler.draw(i, w);
    EXPECT_EQ(table.female[i], w.sex == models::Sex::female ? 1 : 0);
    women += table.female[i];
    EXPECT_EQ(table.stature_m[i], w.stature_m);
    EXPECT_EQ(table.mass_kg[i], w.mass_kg);
    EXPECT_EQ(table.age_years[i], w.age_years);
    for (std::size_t j = 0; j < table.joints.size(); ++j) {
      const ReportedJoint& joint = model.joints()[j];
      EXPECT_EQ(table.column(table.strength_z, j)[i], w.strength_z[joint.action_slot]);
      EXPECT_EQ(table.column(table.fatigue_resistance_min, j)[i], w.resistance_min[joint.group_slot]);
    }
  }
  EXPECT_GT(women, 0U);  // a mixed workforce: both sexes drawn
  EXPECT_LT(women, study.workers);
}

TEST(WorkerTable, IsTheSameForAnyThreadCount) {
  Study study = resolve_study("drilling");
  study.workers = 20'000;
  const WorkerTable one = make_worker_table(study, study.workers, quiet(1));
  const WorkerTable two = make_worker_table(study, study.workers, quiet(2));
  EXPECT_EQ(one.endurance_s, two.endurance_s);
  EXPECT_EQ(one.relative_load, two.relative_load);
  EXPECT_EQ(one.stature_m, two.stature_m);
}

TEST(WorkerTable, RefusesPhasesAndTablesBeyondTheLimit) {
  Study shift = resolve_study("drilling_shift");
  EXPECT_THROW(make_worker_table(shift, 10, quiet()), std::invalid_argument);
  const Study study = resolve_study("drilling");
  const std::uint64_t per_worker = 4 + 6 * study.joints.size();
  EXPECT_THROW(make_worker_table(study, kWorkerTableValueLimit / per_worker + 1, quiet()), InputError);
}

}  // namespace
}  // namespace ergopop::studies
