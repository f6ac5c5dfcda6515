// Cost of the general fatigue path (the load-history evaluator of studies/pipeline/population_evaluator.hpp):
// the drilling work-rest study (drill 30 s, rest 10 s, "ma_recovery" closed forms per worker) at 1 and 2
// threads, exact and streaming at 10⁶ workers, and the one-off 3CC table a "three_compartment_r" joint
// integrates per study (studies/pipeline/joint_fatigue_evaluator.hpp).
#include <benchmark/benchmark.h>

#include "benchmarks/bench_support.hpp"

#include "studies/input/study_parser.hpp"
#include "studies/pipeline/joint_fatigue_evaluator.hpp"
#include "studies/runs/percentile_grid.hpp"
#include "studies/runs/population_run.hpp"

namespace {

void BM_DrillingWorkRestPopulation(benchmark::State& state) {
  const ergopop::studies::Study study = ergopop::studies::resolve_study("drilling_work_rest");
  const ergopop::studies::StaticTaskModel model(study);
  const auto evaluators = ergopop::studies::make_joint_fatigue_evaluators(study, model);
  const ergopop::studies::PopulationEvaluator evaluator(model, evaluators);
  const auto workers = static_cast<std::uint64_t>(state.range(0));
  const ergopop::engine::RunOptions options = ergopop::benchmarks::quiet_options(state.range(1));
  for (auto _ : state) {
    ergopop::studies::PopulationSummary summary =
        ergopop::studies::run_population(study, evaluator, workers, options);
    benchmark::DoNotOptimize(summary);
  }
  ergopop::benchmarks::set_worker_counters(state, workers);
}

BENCHMARK(BM_DrillingWorkRestPopulation)
    ->ArgNames({"workers", "threads"})
    ->Args({200'000, 1})
    ->Args({200'000, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The same route streaming (per joint the endurance, reduction and per-time capacity sketches of
// studies/runs/population_run.hpp), forced at 10⁶ workers by an exact limit of 0 stored values, against the
// exact route at the same workers: what the sketches cost beyond kExactValueLimit.
void BM_DrillingWorkRestPopulationStreaming(benchmark::State& state) {
  const ergopop::studies::Study study = ergopop::studies::resolve_study("drilling_work_rest");
  const ergopop::studies::StaticTaskModel model(study);
  const auto evaluators = ergopop::studies::make_joint_fatigue_evaluators(study, model);
  const ergopop::studies::PopulationEvaluator evaluator(model, evaluators);
  const auto workers = static_cast<std::uint64_t>(state.range(0));
  const ergopop::engine::RunOptions options = ergopop::benchmarks::quiet_options(state.range(1));
  const std::uint64_t exact_values = state.range(2) != 0 ? 0 : ergopop::studies::kExactValueLimit;
  for (auto _ : state) {
    ergopop::studies::PopulationSummary summary =
        ergopop::studies::run_population(study, evaluator, workers, options, false, exact_values);
    benchmark::DoNotOptimize(summary);
  }
  ergopop::benchmarks::set_worker_counters(state, workers);
}

BENCHMARK(BM_DrillingWorkRestPopulationStreaming)
    ->ArgNames({"workers", "threads", "sketch"})
    ->Args({1'000'000, 2, 0})
    ->Args({1'000'000, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_ThreeCompartmentTable(benchmark::State& state) {
  ergopop::studies::TaskSpec task;
  task.duration_s = 180;
  task.reporting_interval_s = 30;
  if (state.range(0) != 0) task.schedule = ergopop::studies::WorkRestSchedule{30, 10};
  const std::vector<double> times = ergopop::studies::reporting_times(task);
  for (auto _ : state) {
    const ergopop::studies::JointFatigueEvaluator e("bench", "three_compartment_r",
                                                    ergopop::models::MuscleGroup::shoulder, task, times);
    benchmark::DoNotOptimize(e.history_size());
  }
}

BENCHMARK(BM_ThreeCompartmentTable)
    ->ArgNames({"schedule"})
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
