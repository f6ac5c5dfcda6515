#pragma once
// How a population run is executed: threads, work partition and progress display. None of these
// change the result: blocks are fixed by block_size alone and merged in block order.
#include <atomic>
#include <cstdint>
#include <stdexcept>

namespace ergopop::engine {

inline constexpr std::uint64_t kDefaultBlockSize = 4096;  // workers per block

struct RunOptions {
  unsigned threads = 0;                          // 0 = all cores (oneTBB's default concurrency)
  std::uint64_t block_size = kDefaultBlockSize;  // workers per block; results depend on it (merge order)
  bool show_progress = true;  // progress bar on stderr (only if it is a terminal); --quiet clears it
  // A cooperative stop: read before each block of workers (reduce_blocks); once it reads true the run throws
  // RunCancelled. The Python module sets it on Ctrl-C (python/interruptible.hpp); the program exits from its
  // signal handler instead and leaves it null. Owned by the caller, alive for the whole run.
  const std::atomic<bool>* cancel = nullptr;
};

// What a run stopped through RunOptions::cancel throws: no result, and nothing half-merged is returned.
class RunCancelled : public std::runtime_error {
 public:
  RunCancelled() : std::runtime_error("run cancelled") {}
};

// Throws RunCancelled when options.cancel is set and reads true.
inline void throw_if_cancelled(const RunOptions& options) {
  if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) throw RunCancelled();
}

// Throws std::invalid_argument if block_size is 0 or threads exceeds kMaxThreads.
inline constexpr unsigned kMaxThreads = 1024;
void validate(const RunOptions& options);

// Number of blocks of `block_size` workers covering [0, worker_count); the last may be shorter.
[[nodiscard]] constexpr std::uint64_t block_count(std::uint64_t worker_count,
                                                  std::uint64_t block_size) noexcept {
  return worker_count / block_size + (worker_count % block_size != 0 ? 1 : 0);
}

}  // namespace ergopop::engine
