#pragma once
// Parallel map-reduce over the workers [0, N) of a population, reproducible to the bit.
//
// The workers are cut into blocks of options.block_size (the last may be shorter); the cut depends
// on N and block_size only, never on the thread count. Each block is reduced into its own fresh
// accumulator, from make(), by one task; the block accumulators are then folded into the result in
// block order:
//     result = make();  result.merge(block 0);  result.merge(block 1);  …
// so a non-associative merge (floating sums, concatenated samples) gives bitwise the same result for
// any thread count and any assignment of blocks to threads.
//
// Blocks run in waves of kBlocksPerWave. While the blocks of one wave run, a single task folds the
// previous wave's accumulators in order and releases them, so the serial fold overlaps the parallel
// work and memory stays bounded for any N (at most 2·kBlocksPerWave accumulators live at once). Within a
// block the caller's loop runs without any engine allocation or synchronisation; the accumulator is built
// before the loop (per block), so anything it allocates (reserved buffers, scratch) is outside the
// per-worker hot path.
//
// make and the per-block / per-worker function are called concurrently from several threads: they
// must not modify shared state other than locations no other worker touches (e.g. an output array
// slot indexed by the worker); the accumulator they are handed is theirs alone.
// Requirements: Accumulator = the type make() returns, movable, with `void merge(const Accumulator&)`
// that treats a freshly made accumulator as the identity. Exceptions thrown by the caller's
// functions cancel the run and propagate to the caller; so does RunCancelled when options.cancel reads
// true before a block starts (a block already started runs to its end).
//
// for_each_index runs independent pieces of work that are not a reduction over workers (a column's
// selection, a histogram chunk, a table node): each index's result goes to its own slot, so it too is the
// same for any thread count. It is the only other door to oneTBB: nothing above engine/ includes it.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_group.h>

#include "engine/progress_bar.hpp"
#include "engine/run_options.hpp"
#include "engine/task_arena.hpp"

namespace ergopop::engine {

inline constexpr std::uint64_t kBlocksPerWave = 64;

// per_block(first_worker, end_worker, accumulator) reduces workers [first_worker, end_worker).
template <class MakeAccumulator, class PerBlock>
std::invoke_result_t<MakeAccumulator&> reduce_blocks(std::uint64_t worker_count, const RunOptions& options,
                                                     MakeAccumulator make, PerBlock per_block) {
  using Accumulator = std::invoke_result_t<MakeAccumulator&>;
  validate(options);
  const std::uint64_t block_size = options.block_size;
  const std::uint64_t blocks = block_count(worker_count, block_size);
  Accumulator result = make();
  if (blocks == 0) return result;

  ProgressBar progress(blocks, options.show_progress);
  tbb::task_arena arena = make_task_arena(options);
  const std::uint64_t wave_size = blocks < kBlocksPerWave ? blocks : kBlocksPerWave;
  // Two wave buffers: while the blocks of wave w fill one, a task folds wave w − 1 from the other.
  std::vector<std::optional<Accumulator>> waves[2] = {std::vector<std::optional<Accumulator>>(wave_size),
                                                      std::vector<std::optional<Accumulator>>(wave_size)};
  const auto compute_wave = [&](std::uint64_t wave_begin, std::uint64_t wave_end,
                                std::vector<std::optional<Accumulator>>& slots) {
    tbb::parallel_for(
        tbb::blocked_range<std::uint64_t>(wave_begin, wave_end, 1),
        [&](const tbb::blocked_range<std::uint64_t>& range) {
          for (std::uint64_t block = range.begin(); block != range.end(); ++block) {
            throw_if_cancelled(options);
            std::optional<Accumulator>& slot = slots[block - wave_begin];
            slot.emplace(make());
            const std::uint64_t first = block * block_size;
            const std::uint64_t end = worker_count - first < block_size ? worker_count : first + block_size;
            per_block(first, end, *slot);
            progress.block_done();
          }
        },
        tbb::simple_partitioner{});
  };
  const auto fold_wave = [&result](std::uint64_t count, std::vector<std::optional<Accumulator>>& slots) {
    for (std::uint64_t i = 0; i < count; ++i) {
      result.merge(*slots[i]);
      slots[i].reset();
    }
  };

  arena.execute([&] {
    tbb::task_group folding;  // at most one fold task at a time, so waves merge in order
    try {
      for (std::uint64_t wave_begin = 0, wave = 0; wave_begin < blocks; wave_begin += wave_size, ++wave) {
        const std::uint64_t wave_end = wave_begin + wave_size < blocks ? wave_begin + wave_size : blocks;
        std::vector<std::optional<Accumulator>>& slots = waves[wave % 2];
        compute_wave(wave_begin, wave_end, slots);
        folding.wait();  // wave − 1 folded: its buffer is free for wave + 1
        folding.run([&fold_wave, wave_slots = &slots, count = wave_end - wave_begin] {
          fold_wave(count, *wave_slots);
        });
      }
      folding.wait();
    } catch (...) {
      folding.cancel();
      folding.wait();
      throw;
    }
  });
  return result;
}

// per_worker(worker, accumulator) adds one worker's outcome; the loop over a block's workers is the
// hot path and is the caller's code only.
template <class MakeAccumulator, class PerWorker>
std::invoke_result_t<MakeAccumulator&> reduce_workers(std::uint64_t worker_count, const RunOptions& options,
                                                      MakeAccumulator make, PerWorker per_worker) {
  using Accumulator = std::invoke_result_t<MakeAccumulator&>;
  return reduce_blocks(worker_count, options, make,
                       [&per_worker](std::uint64_t first, std::uint64_t end, Accumulator& accumulator) {
                         for (std::uint64_t worker = first; worker < end; ++worker)
                           per_worker(worker, accumulator);
                       });
}

// body(k) for every k in [0, count), in parallel, in the arena the caller runs in (the default one outside
// any run). body is called concurrently: it may write only what no other index touches.
template <class Body>
void for_each_index(std::size_t count, const Body& body) {
  tbb::parallel_for(std::size_t{0}, count, body);
}

// The same in a run's arena: at most options.threads threads (0: all the machine's).
template <class Body>
void for_each_index(std::size_t count, const RunOptions& options, const Body& body) {
  tbb::task_arena arena = make_task_arena(options);
  arena.execute([&] { for_each_index(count, body); });
}

}  // namespace ergopop::engine
