// Cost of a population over a recorded motion (a task of phases, studies/runs/population_run.hpp), end to
// end: reading the clip, Savitzky–Golay rates, the per-frame torque basis (models/dynamic_torque_basis.hpp),
// then for every worker the torques, strength, relative load and fatigue of every frame and the aggregation.
// The clip is generated here: 180 s at 100 Hz (18,000 frame steps) of reach, pick a 5 kg part, place it
// overhead and return, repeated every 20 s, with the part's weight at the hand while it is held; two
// reported joints (shoulder, elbow), 100,000 workers (the target: ≤ 10 s on 2 cores, benchmarks/README.md);
// under Ma (shoulder ma_recovery, elbow ma) and under the 3CC's ideal-gain reduction (shoulder
// three_compartment_r, elbow three_compartment: studies/pipeline/phase_compartment_fatigue.hpp).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "benchmarks/bench_support.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/runs/run_study.hpp"

namespace {

// One 20 s cycle of the assembly motion at phase s in [0, 1): shoulder flexion, elbow flexion, part held.
struct Pose {
  double shoulder_deg;
  double elbow_deg;
  bool holding;
};

Pose pose_at(double s) {
  const auto smooth = [](double x) { return x * x * (3.0 - 2.0 * x); };  // eased 0 → 1
  if (s < 0.25) return {20.0 + 40.0 * smooth(s / 0.25), 30.0 + 20.0 * smooth(s / 0.25), false};  // reach
  if (s < 0.35) return {60.0, 50.0, s >= 0.30};                                                  // pick
  if (s < 0.6)
    return {60.0 + 80.0 * smooth((s - 0.35) / 0.25), 50.0 - 30.0 * smooth((s - 0.35) / 0.25), true};
  if (s < 0.7) return {140.0, 20.0, s < 0.65};                                                     // place
  return {140.0 - 120.0 * smooth((s - 0.7) / 0.3), 20.0 + 10.0 * smooth((s - 0.7) / 0.3), false};  // return
}

std::string write_clip() {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "ergopop_shift_bench_clip.csv";
  std::ofstream out(path);
  out << "time_s,right_shoulder_flexion,right_elbow_flexion,right_hand_force_z_n\n";
  for (int i = 0; i <= 18'000; ++i) {
    const double t = 0.01 * i;
    const Pose p = pose_at(std::fmod(t, 20.0) / 20.0);
    out << t << ',' << p.shoulder_deg << ',' << p.elbow_deg << ',' << (p.holding ? -5.0 * 9.81 : 0.0) << '\n';
  }
  return path.string();
}

std::string study_text(const std::string& clip, std::uint64_t workers, const std::string& shoulder_model,
                       const std::string& elbow_model) {
  return "name: assembly_bench\ntask:\n  reporting_interval_s: 10\n  phases:\n    - motion: {file: " + clip +
         "}\n"
         R"(population:
  female_fraction: 0
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {set: 3dsspp_2016, stature_mass_correlation: 0.5}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3047, cv: 0.2311}
    fatigue_model: )" +
         shoulder_model + R"(
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: calibrated, action: elbow_flexion, relative_load_at_mean: 0.0984, cv: 0.2458}
    fatigue_model: )" +
         elbow_model + "\nworkers: " + std::to_string(workers) + "\nseed: 11\n";
}

void run_assembly(benchmark::State& state, const std::string& shoulder_model,
                  const std::string& elbow_model) {
  const std::string clip = write_clip();
  const auto workers = static_cast<std::uint64_t>(state.range(0));
  const ergopop::engine::RunOptions options = ergopop::benchmarks::quiet_options(state.range(1));
  const std::string text = study_text(clip, workers, shoulder_model, elbow_model);
  for (auto _ : state) {
    const ergopop::studies::Study study = ergopop::studies::parse_study(text, "assembly_bench.yaml");
    ergopop::studies::RunResult result = ergopop::studies::run_study(study, options);
    benchmark::DoNotOptimize(result);
  }
  ergopop::benchmarks::set_worker_counters(state, workers);
}

void BM_AssemblyMotionPopulation(benchmark::State& state) { run_assembly(state, "ma_recovery", "ma"); }

void BM_AssemblyMotionPopulationThreeCompartment(benchmark::State& state) {
  run_assembly(state, "three_compartment_r", "three_compartment");
}

// The built-in assembly_line (studies/assembly_line.yaml: 14 s of motion and 6 s of rest per 20 s cycle over
// 8 h, the work–rest target 90 % of the workers at 70 % of their strength) end to end through run_study: one
// population run (the study without its target) against the run with the work–rest answer
// (studies/runs/work_rest_search.hpp), so that their ratio is the search's cost in population runs.
void run_assembly_line(benchmark::State& state, bool with_target) {
  ergopop::studies::Study study = ergopop::studies::resolve_study("assembly_line");
  if (!with_target) study.task.work_rest_target.reset();
  study.workers = static_cast<std::uint64_t>(state.range(0));
  const ergopop::engine::RunOptions options = ergopop::benchmarks::quiet_options(state.range(1));
  for (auto _ : state) {
    ergopop::studies::RunResult result = ergopop::studies::run_study(study, options);
    benchmark::DoNotOptimize(result);
  }
  ergopop::benchmarks::set_worker_counters(state, study.workers);
}

void BM_AssemblyLineOneRun(benchmark::State& state) { run_assembly_line(state, false); }
void BM_AssemblyLineWorkRestAnswer(benchmark::State& state) { run_assembly_line(state, true); }

BENCHMARK(BM_AssemblyLineOneRun)
    ->ArgNames({"workers", "threads"})
    ->Args({100'000, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_AssemblyLineWorkRestAnswer)
    ->ArgNames({"workers", "threads"})
    ->Args({100'000, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

BENCHMARK(BM_AssemblyMotionPopulation)
    ->ArgNames({"workers", "threads"})
    ->Args({100'000, 1})
    ->Args({100'000, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

BENCHMARK(BM_AssemblyMotionPopulationThreeCompartment)
    ->ArgNames({"workers", "threads"})
    ->Args({100'000, 1})
    ->Args({100'000, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
