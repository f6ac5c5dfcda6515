#pragma once
// What the engine benchmarks share: quiet run options for a thread-count argument, and the
// per-worker counters (workers per second of wall time, ns per worker).
#include <benchmark/benchmark.h>

#include <cstdint>

#include "engine/run_options.hpp"

namespace ergopop::benchmarks {

inline engine::RunOptions quiet_options(std::int64_t threads) {
  engine::RunOptions options;
  options.threads = static_cast<unsigned>(threads);
  options.show_progress = false;
  return options;
}

inline void set_worker_counters(benchmark::State& state, std::uint64_t workers) {
  const double evaluated = static_cast<double>(workers) * static_cast<double>(state.iterations());
  state.counters["workers_per_s"] = benchmark::Counter(evaluated, benchmark::Counter::kIsRate);
  state.counters["ns_per_worker"] =
      benchmark::Counter(evaluated, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace ergopop::benchmarks
