#pragma once
// The oneTBB arena every parallel step of a run executes in: options.threads threads (0: all the
// machine's), so that `--threads` bounds the sampling, the selection and any table building alike.
#include <tbb/task_arena.h>

#include "engine/run_options.hpp"

namespace ergopop::engine {

[[nodiscard]] inline tbb::task_arena make_task_arena(const RunOptions& options) {
  return tbb::task_arena(options.threads == 0 ? tbb::task_arena::automatic
                                              : static_cast<int>(options.threads));
}

}  // namespace ergopop::engine
