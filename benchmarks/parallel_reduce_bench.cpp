// Overhead and scaling of reduce_workers: a light per-worker body (one stream, four normal draws,
// a running mean/SD) over 2^22 workers, at 1 and 2 threads (the argument). Items are workers.
#include <cstdint>

#include <benchmark/benchmark.h>

#include "benchmarks/bench_support.hpp"

#include "distributions/normal.hpp"
#include "engine/quantile_sketch.hpp"
#include "engine/reduce_workers.hpp"
#include "engine/running_stats.hpp"

namespace {

constexpr std::uint64_t kWorkers = std::uint64_t{1} << 22;
constexpr int kNormalsPerWorker = 4;

void BM_ReduceWorkersFourNormals(benchmark::State& state) {
  const ergopop::engine::RunOptions options = ergopop::benchmarks::quiet_options(state.range(0));
  for (auto _ : state) {
    const ergopop::engine::RunningStats stats = ergopop::engine::reduce_workers(
        kWorkers, options, [] { return ergopop::engine::RunningStats{}; },
        [](std::uint64_t worker, ergopop::engine::RunningStats& accumulator) {
          ergopop::distributions::WorkerStream stream(2024, worker, 0);
          double sum = 0.0;
          for (int i = 0; i < kNormalsPerWorker; ++i) sum += ergopop::distributions::standard_normal(stream);
          accumulator.add(sum);
        });
    benchmark::DoNotOptimize(stats.mean());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kWorkers));
}
BENCHMARK(BM_ReduceWorkersFourNormals)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_ReduceWorkersEmptyBody(benchmark::State& state) {
  // The engine's own cost per worker: blocks, tasks, accumulators, the ordered fold.
  const ergopop::engine::RunOptions options = ergopop::benchmarks::quiet_options(state.range(0));
  for (auto _ : state) {
    const ergopop::engine::RunningStats stats = ergopop::engine::reduce_workers(
        kWorkers, options, [] { return ergopop::engine::RunningStats{}; },
        [](std::uint64_t worker, ergopop::engine::RunningStats& accumulator) {
          accumulator.add(static_cast<double>(worker & 1U));
        });
    benchmark::DoNotOptimize(stats.mean());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kWorkers));
}
BENCHMARK(BM_ReduceWorkersEmptyBody)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_ReduceBlocksQuantileSketch(benchmark::State& state) {
  // One streaming-quantile sketch (default capacity) fed one normal per worker, sealed at each block's
  // end so that the ordered merge is linear: the cost of the beyond-memory quantile path.
  const ergopop::engine::RunOptions options = ergopop::benchmarks::quiet_options(state.range(0));
  for (auto _ : state) {
    const ergopop::engine::QuantileSketch sketch = ergopop::engine::reduce_blocks(
        kWorkers, options, [] { return ergopop::engine::QuantileSketch{}; },
        [](std::uint64_t first, std::uint64_t end, ergopop::engine::QuantileSketch& accumulator) {
          for (std::uint64_t worker = first; worker < end; ++worker) {
            ergopop::distributions::WorkerStream stream(2024, worker, 0);
            accumulator.add(ergopop::distributions::standard_normal(stream));
          }
          accumulator.seal();
        });
    benchmark::DoNotOptimize(sketch.count());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kWorkers));
}
BENCHMARK(BM_ReduceBlocksQuantileSketch)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
