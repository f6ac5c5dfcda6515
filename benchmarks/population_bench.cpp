// End-to-end throughput of the static drilling population: sampling, torques, strength, fatigue
// and aggregation (run_population), at 1 and 2 threads. Counters report workers per second of wall
// time; the CPU column is the whole process's (all threads), so on a shared machine CPU time per
// worker shows the work done and real time what the other load left of it.
#include <benchmark/benchmark.h>

#include "benchmarks/bench_support.hpp"

#include "studies/input/study_parser.hpp"
#include "studies/runs/population_run.hpp"

namespace {

void BM_DrillingPopulation(benchmark::State& state) {
  const ergopop::studies::Study study = ergopop::studies::resolve_study("drilling");
  const ergopop::studies::StaticTaskModel model(study);
  const auto workers = static_cast<std::uint64_t>(state.range(0));
  const ergopop::engine::RunOptions options = ergopop::benchmarks::quiet_options(state.range(1));
  for (auto _ : state) {
    ergopop::studies::PopulationSummary summary =
        ergopop::studies::run_population(study, model, workers, options);
    benchmark::DoNotOptimize(summary);
  }
  ergopop::benchmarks::set_worker_counters(state, workers);
}

// 1e6 workers: the study's default, exact quantiles. 4e7: beyond kExactQuantileWorkerLimit, the
// streaming sketch.
BENCHMARK(BM_DrillingPopulation)
    ->ArgNames({"workers", "threads"})
    ->Args({1'000'000, 1})
    ->Args({1'000'000, 2})
    ->Args({40'000'000, 1})
    ->Args({40'000'000, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
