#pragma once
// Counter-based random stream of one sampled variable of one virtual worker.
//
// A draw is a pure function of (seed, worker, variable, draw number): Random123's Philox4x32-10
// (Salmon, Moraes, Dror & Shaw, "Parallel random numbers: as easy as 1, 2, 3", SC'11) maps a
// 128-bit counter and a 64-bit key to 128 random bits. Because nothing is carried from worker to
// worker, the population engine may hand workers to any thread or rank in any order and get the
// same draws, and a study that adds a sampled variable does not shift the draws of the others.
//
// Layout (32-bit words):
//   key     = { seed bits 0-31, seed bits 32-63 }
//   counter = { block, variable, worker bits 0-31, worker bits 32-63 }
// where block = draw number / 4: one Philox call yields four 32-bit words, and the n-th uniform of
// the stream is built from word n % 4 of block n / 4. A stream therefore holds 2^34 draws.
//
// Uniforms are u = (w + 1/2) / 2^32 for a 32-bit word w: 2^32 equally spaced values, symmetric about
// 1/2, exactly representable, in [2^-33, 1 - 2^-33], so never 0 or 1 (an inverse CDF of u is always
// finite; the standard normal reaches ±6.34). 32 rather than 53 bits per uniform halves the Philox
// work per draw; the resolution 2.3e-10 is far below any percentile a population study reports.
//
// Construction only stores the key and counter (no Philox call, no allocation); a WorkerStream is
// meant to live on the stack of the per-worker loop.
#include <array>
#include <cstdint>

#include <Random123/philox.h>

namespace ergopop::distributions {

// The stream's uniform of one 32-bit word, (w + 1/2)·2^−32 (see the layout above).
[[nodiscard]] constexpr double uniform01_of_word(std::uint32_t word) noexcept {
  constexpr double kTwoToMinus32 = 1.0 / 4294967296.0;
  return (static_cast<double>(word) + 0.5) * kTwoToMinus32;
}

class WorkerStream {
  using Philox = r123::Philox4x32;  // 10 rounds

 public:
  static constexpr unsigned kWordsPerBlock = 4;  // 32-bit words per Philox call

  WorkerStream(std::uint64_t seed, std::uint64_t worker, std::uint32_t variable) noexcept
      : key_{{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> kHalfBits)}},
        counter_{{0U, variable, static_cast<std::uint32_t>(worker),
                  static_cast<std::uint32_t>(worker >> kHalfBits)}} {}

  // Next uniform in (0, 1), never 0 or 1 (see the layout above).
  double uniform01() noexcept {
    if (next_word_ == kWordsPerBlock) refill();
    return uniform01_of_word(words_[next_word_++]);
  }

  // Draws 4·block … 4·block + 3 of this stream in one Philox call, whatever has been drawn
  // sequentially (the sequential position is not moved). Lets up to four related quantities share
  // one Philox call while each keeps a fixed draw index (e.g. its enum value), so adding a quantity
  // never shifts another's draw.
  [[nodiscard]] std::array<double, kWordsPerBlock> uniform01_block(std::uint32_t block) const noexcept {
    Philox::ctr_type counter = counter_;
    counter.v[0] = block;
    const Philox::ctr_type words = Philox{}(counter, key_);
    std::array<double, kWordsPerBlock> out;
    for (unsigned i = 0; i < kWordsPerBlock; ++i) out[i] = uniform01_of_word(words.v[i]);
    return out;
  }

  // Next raw 32-bit word; shares the draw numbering with uniform01().
  std::uint32_t next_word() noexcept {
    if (next_word_ == kWordsPerBlock) refill();
    return words_[next_word_++];
  }

 private:
  static constexpr int kHalfBits = 32;

  void refill() noexcept {
    words_ = Philox{}(counter_, key_);
    ++counter_.v[0];
    next_word_ = 0;
  }

  Philox::key_type key_;
  Philox::ctr_type counter_;
  Philox::ctr_type words_{};
  unsigned next_word_ = kWordsPerBlock;  // empty: the first draw computes block 0
};

}  // namespace ergopop::distributions
