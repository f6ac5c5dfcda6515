// Cost of the random variates the per-worker loop draws: Philox stream construction, uniforms,
// standard normals (AS 241 one at a time and in batches, and Boost.Math's quantile for comparison),
// truncated normals.
// Each iteration draws from a fresh worker's stream, as the population engine does.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <benchmark/benchmark.h>
#include <boost/math/distributions/normal.hpp>

#include "distributions/inverse_normal_cdf_lanes.hpp"
#include "distributions/normal.hpp"
#include "distributions/truncated_normal.hpp"
#include "distributions/worker_stream.hpp"

namespace {

using ergopop::distributions::WorkerStream;

constexpr std::uint64_t kSeed = 12345;
constexpr int kDrawsPerStream = 8;  // the per-worker loop draws ~4-8 variates

void BM_StreamConstructionAndFirstDraw(benchmark::State& state) {
  std::uint64_t worker = 0;
  for (auto _ : state) {
    WorkerStream stream(kSeed, worker++, 0);
    benchmark::DoNotOptimize(stream.uniform01());  // construction alone is lazy; the first draw runs Philox
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StreamConstructionAndFirstDraw);

void BM_Uniform01(benchmark::State& state) {
  std::uint64_t worker = 0;
  for (auto _ : state) {
    WorkerStream stream(kSeed, worker++, 0);
    for (int i = 0; i < kDrawsPerStream; ++i) benchmark::DoNotOptimize(stream.uniform01());
  }
  state.SetItemsProcessed(state.iterations() * kDrawsPerStream);
}
BENCHMARK(BM_Uniform01);

void BM_StandardNormalAs241(benchmark::State& state) {
  std::uint64_t worker = 0;
  for (auto _ : state) {
    WorkerStream stream(kSeed, worker++, 0);
    for (int i = 0; i < kDrawsPerStream; ++i)
      benchmark::DoNotOptimize(ergopop::distributions::standard_normal(stream));
  }
  state.SetItemsProcessed(state.iterations() * kDrawsPerStream);
}
BENCHMARK(BM_StandardNormalAs241);

// The batched transform the population loop uses: Φ⁻¹ of a batch's 32 probabilities (four sampled
// quantities × eight workers) in one call, central values four at a time, tail values gathered.
void BM_StandardNormalLanes(benchmark::State& state) {
  constexpr std::size_t kBatch = 32;
  constexpr std::size_t kBatches = 4096;  // uniforms drawn up front, so that the loop times Φ⁻¹ only
  std::vector<double> p(kBatch * kBatches);
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = WorkerStream(kSeed, i, 0).uniform01();
  std::array<double, kBatch> z;
  std::size_t batch = 0;
  for (auto _ : state) {
    ergopop::distributions::inverse_normal_cdf_lanes(std::span<const double>(&p[batch * kBatch], kBatch), z);
    benchmark::DoNotOptimize(z.data());
    batch = (batch + 1) % kBatches;
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_StandardNormalLanes);

void BM_StandardNormalBoostQuantile(benchmark::State& state) {
  const boost::math::normal_distribution<double> normal;
  std::uint64_t worker = 0;
  for (auto _ : state) {
    WorkerStream stream(kSeed, worker++, 0);
    for (int i = 0; i < kDrawsPerStream; ++i)
      benchmark::DoNotOptimize(boost::math::quantile(normal, stream.uniform01()));
  }
  state.SetItemsProcessed(state.iterations() * kDrawsPerStream);
}
BENCHMARK(BM_StandardNormalBoostQuantile);

void BM_TruncatedNormal(benchmark::State& state) {
  // The paper's hip/back fatigue resistance 1.9701 ± 1.1476 min, truncated to m > 0.
  const ergopop::distributions::TruncatedNormal law(1.9701, 1.1476, 0.0,
                                                    ergopop::distributions::TruncatedNormal::kUnbounded);
  std::uint64_t worker = 0;
  for (auto _ : state) {
    WorkerStream stream(kSeed, worker++, 0);
    for (int i = 0; i < kDrawsPerStream; ++i) benchmark::DoNotOptimize(law.sample(stream));
  }
  state.SetItemsProcessed(state.iterations() * kDrawsPerStream);
}
BENCHMARK(BM_TruncatedNormal);

}  // namespace
