// reduce_workers / reduce_blocks: floating results are bitwise identical for 1, 2 and 3 threads and
// for any assignment of blocks to threads, and equal a serial fold of the same blocks in order
// (a second algorithm written out here). for_each_index: every index once, within the run's thread bound.
#include "engine/reduce_workers.hpp"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "distributions/worker_stream.hpp"

namespace ergopop::engine {
namespace {

using distributions::WorkerStream;

constexpr std::uint64_t kSeed = 99;
constexpr std::uint64_t kWorkers = 1'000'000;

// Values spread over 16 decades, so that the order of additions changes the rounded sum.
double value_of(std::uint64_t worker) {
  WorkerStream stream(kSeed, worker, 0);
  const double magnitude = std::pow(10.0, 16.0 * stream.uniform01() - 8.0);
  return stream.uniform01() < 0.5 ? -magnitude : magnitude;
}

struct Sum {
  double total = 0.0;
  void merge(const Sum& other) { total += other.total; }
};

double parallel_sum(unsigned threads, std::uint64_t block_size = kDefaultBlockSize) {
  RunOptions options;
  options.threads = threads;
  options.block_size = block_size;
  options.show_progress = false;
  return reduce_workers(
             kWorkers, options, [] { return Sum{}; },
             [](std::uint64_t worker, Sum& sum) { sum.total += value_of(worker); })
      .total;
}

// The documented algorithm, serially: each block summed in worker order, block sums added in block order.
double serial_blocked_sum(std::uint64_t block_size) {
  double total = 0.0;
  for (std::uint64_t first = 0; first < kWorkers; first += block_size) {
    double block = 0.0;
    for (std::uint64_t worker = first; worker < std::min(kWorkers, first + block_size); ++worker) {
      block += value_of(worker);
    }
    total += block;
  }
  return total;
}

TEST(ReduceWorkers, FloatingSumIsBitwiseIdenticalForOneTwoAndThreeThreads) {
  const double one = parallel_sum(1);
  EXPECT_EQ(parallel_sum(2), one);
  EXPECT_EQ(parallel_sum(3), one);
  EXPECT_EQ(parallel_sum(0), one);  // all cores
  EXPECT_EQ(serial_blocked_sum(kDefaultBlockSize), one);
}

TEST(ReduceWorkers, TheSumIsSensitiveToSummationOrder) {
  // Shows the test above could fail: a plain left-to-right sum and another block size round
  // differently for these values.
  double plain = 0.0;
  for (std::uint64_t worker = 0; worker < kWorkers; ++worker) plain += value_of(worker);
  EXPECT_NE(plain, serial_blocked_sum(kDefaultBlockSize));
  EXPECT_NE(parallel_sum(2, 1000), parallel_sum(2, kDefaultBlockSize));
  EXPECT_EQ(parallel_sum(2, 1000), serial_blocked_sum(1000));
}

// Records which workers were seen, in merge order, and makes some blocks slow so that blocks finish
// out of order and land on different threads from run to run.
struct Trace {
  std::vector<std::uint64_t> workers;
  double total = 0.0;
  void merge(const Trace& other) {
    workers.insert(workers.end(), other.workers.begin(), other.workers.end());
    total += other.total;
  }
};

Trace traced_run(unsigned threads, std::uint64_t slow_parity) {
  RunOptions options;
  options.threads = threads;
  options.block_size = 1000;
  options.show_progress = false;
  return reduce_blocks(
      std::uint64_t{200'000}, options, [] { return Trace{}; },
      [slow_parity](std::uint64_t first, std::uint64_t end, Trace& trace) {
        const int repeats = (first / 1000) % 2 == slow_parity ? 20 : 1;  // uneven work per block
        for (std::uint64_t worker = first; worker < end; ++worker) {
          double busy_work = 0.0;
          for (int r = 1; r < repeats; ++r)
            busy_work += value_of(worker + static_cast<std::uint64_t>(r) * kWorkers);
          volatile double sink = busy_work;  // keeps the extra work from being optimised away
          static_cast<void>(sink);
          trace.workers.push_back(worker);
          trace.total += value_of(worker);
        }
      });
}

TEST(ReduceWorkers, ResultDoesNotDependOnBlockToThreadAssignment) {
  const Trace serial = traced_run(1, 0);
  ASSERT_EQ(serial.workers.size(), 200'000U);
  for (std::uint64_t i = 0; i < serial.workers.size(); ++i) ASSERT_EQ(serial.workers[i], i);
  const Trace even_slow = traced_run(2, 0);
  const Trace odd_slow = traced_run(2, 1);
  const Trace three = traced_run(3, 1);
  EXPECT_EQ(even_slow.workers, serial.workers);
  EXPECT_EQ(odd_slow.workers, serial.workers);
  EXPECT_EQ(three.workers, serial.workers);
  EXPECT_EQ(even_slow.total, serial.total);
  EXPECT_EQ(odd_slow.total, serial.total);
  EXPECT_EQ(three.total, serial.total);
}

TEST(ReduceWorkers, CoversEveryWorkerOnceForAnyBlockSize) {
  // 1 + 2 + … counts: Σ_{i<N} i = N(N−1)/2, exact in integers.
  for (std::uint64_t block_size :
       {std::uint64_t{1}, std::uint64_t{7}, std::uint64_t{4096}, std::uint64_t{1} << 40}) {
    struct Count {
      std::uint64_t workers = 0, index_sum = 0;
      void merge(const Count& other) {
        workers += other.workers;
        index_sum += other.index_sum;
      }
    };
    RunOptions options;
    options.block_size = block_size;
    options.show_progress = false;
    constexpr std::uint64_t kCount = 100'003;
    const Count count = reduce_workers(
        kCount, options, [] { return Count{}; },
        [](std::uint64_t worker, Count& c) { ++c.workers, c.index_sum += worker; });
    EXPECT_EQ(count.workers, kCount) << "block size " << block_size;
    EXPECT_EQ(count.index_sum, kCount * (kCount - 1) / 2) << "block size " << block_size;
  }
}

TEST(ReduceWorkers, NoWorkersGiveAFreshAccumulator) {
  RunOptions options;
  options.show_progress = false;
  const Sum sum = reduce_workers(
      0, options, [] { return Sum{42.0}; }, [](std::uint64_t, Sum&) { FAIL(); });
  EXPECT_EQ(sum.total, 42.0);
}

TEST(ReduceWorkers, RejectsBadOptionsAndPropagatesErrors) {
  RunOptions options;
  options.show_progress = false;
  options.block_size = 0;
  EXPECT_THROW(parallel_sum(1, 0), std::invalid_argument);
  options.block_size = 100;
  options.threads = kMaxThreads + 1;
  EXPECT_THROW(reduce_workers(
                   10, options, [] { return Sum{}; }, [](std::uint64_t, Sum&) {}),
               std::invalid_argument);
  options.threads = 2;
  EXPECT_THROW(reduce_workers(
                   100'000, options, [] { return Sum{}; },
                   [](std::uint64_t worker, Sum&) {
                     if (worker == 54'321) throw std::runtime_error("worker 54321 failed");
                   }),
               std::runtime_error);
}

// A cancel flag set by the fourth block stops the run before the blocks after the ones started: with one
// thread and one block per task, blocks 0-3 run and block 4 is never entered; a flag already set runs none.
TEST(ReduceWorkers, ACancelFlagStopsTheRunBetweenBlocks) {
  std::atomic<bool> cancel{false};
  RunOptions options;
  options.show_progress = false;
  options.threads = 1;
  options.block_size = 10;
  options.cancel = &cancel;
  std::atomic<std::uint64_t> blocks_run{0};
  EXPECT_THROW(reduce_blocks(
                   1000, options, [] { return Sum{}; },
                   [&](std::uint64_t first, std::uint64_t, Sum&) {
                     ++blocks_run;
                     if (first == 30) cancel = true;
                   }),
               RunCancelled);
  EXPECT_EQ(blocks_run.load(), 4U);
  blocks_run = 0;
  EXPECT_THROW(
      reduce_blocks(
          1000, options, [] { return Sum{}; }, [&](std::uint64_t, std::uint64_t, Sum&) { ++blocks_run; }),
      RunCancelled);
  EXPECT_EQ(blocks_run.load(), 0U);
  cancel = false;
  EXPECT_EQ(reduce_workers(
                100, options, [] { return Sum{}; }, [](std::uint64_t, Sum& s) { s.total += 1.0; })
                .total,
            100.0);
}

// Each slot written once with its own index's value (the sum of the indices is the hand count n(n − 1)/2).
TEST(ForEachIndex, CallsEveryIndexOnce) {
  constexpr std::size_t kCount = 100'000;
  for (unsigned threads : {1U, 2U}) {
    RunOptions options;
    options.threads = threads;
    std::vector<std::atomic<int>> calls(kCount);
    std::atomic<std::uint64_t> index_sum{0};
    for_each_index(kCount, options, [&](std::size_t k) {
      ++calls[k];
      index_sum += k;
    });
    for (std::size_t k = 0; k < kCount; ++k) ASSERT_EQ(calls[k].load(), 1) << "index " << k;
    EXPECT_EQ(index_sum.load(), std::uint64_t{kCount} * (kCount - 1) / 2) << threads << " thread(s)";
  }
}

// `--threads 1` bounds every parallel step: all the calls then run on one thread.
TEST(ForEachIndex, OneThreadRunsEveryCallOnOneThread) {
  RunOptions options;
  options.threads = 1;
  std::mutex mutex;
  std::set<std::thread::id> seen;
  for_each_index(10'000, options, [&](std::size_t) {
    const std::lock_guard<std::mutex> lock(mutex);
    seen.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(seen.size(), 1U);
}

}  // namespace
}  // namespace ergopop::engine
