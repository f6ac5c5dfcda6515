// Cost of anderson_2007 in a task of phases (studies/pipeline/phase_step_strength.hpp), end to end: the
// built-in squat lift (studies/box_lift_standing.yaml: 275 frame steps and a rest per 12 s cycle over 8 h,
// hip, knee and ankle from anderson_2007, the elbow from harbo_2012_angle), against the same study with
// harbo_2012's posture-independent strengths at the hip, knee and ankle (one strength per worker, f = |τ|·1/S
// per step, where anderson_2007 costs a multiply-add and a division per step and worker).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "benchmarks/bench_support.hpp"
#include "studies/input/builtin_studies.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/runs/run_study.hpp"

namespace {

std::string box_lift_text(bool anderson) {
  std::string text;
  for (const ergopop::studies::BuiltinStudy& study : ergopop::studies::builtin_studies())
    if (study.name == "box_lift_standing") text = std::string(study.yaml);
  if (anderson) return text;
  const std::string from = "model: anderson_2007";
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at))
    text.replace(at, from.size(), "model: harbo_2012");
  return text;
}

void BM_BoxLiftPopulation(benchmark::State& state) {
  const auto workers = static_cast<std::uint64_t>(state.range(0));
  const ergopop::engine::RunOptions options = ergopop::benchmarks::quiet_options(state.range(1));
  const std::string text = box_lift_text(state.range(2) != 0);
  for (auto _ : state) {
    ergopop::studies::Study study = ergopop::studies::parse_study(text, "built-in:box_lift_standing");
    study.workers = workers;
    ergopop::studies::RunResult result = ergopop::studies::run_study(study, options);
    benchmark::DoNotOptimize(result);
  }
  ergopop::benchmarks::set_worker_counters(state, workers);
}

BENCHMARK(BM_BoxLiftPopulation)
    ->ArgNames({"workers", "threads", "anderson"})
    ->Args({100'000, 1, 1})
    ->Args({100'000, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
