#pragma once
// Philox4x32-10 (Salmon, Moraes, Dror & Shaw, "Parallel random numbers: as easy as 1, 2, 3", SC'11)
// of eight counters under one key in one call: the same function of (counter, key) as Random123's
// r123::Philox4x32 (tests/distributions/philox_lanes_test.cpp holds them equal word for word), so a
// batch of workers gets exactly the words their WorkerStreams (distributions/worker_stream.hpp)
// would. On x86-64 CPUs with AVX2 the eight lanes run in vector registers (about a quarter of the
// scalar instruction count); elsewhere a portable scalar loop computes the same words.
//
// One round maps (c0, c1, c2, c3) under key (k0, k1) to
//   (hi(M1·c2) ⊕ c1 ⊕ k0,  lo(M1·c2),  hi(M0·c0) ⊕ c3 ⊕ k1,  lo(M0·c0)),
// and the key is bumped by the Weyl constants (W0, W1) between rounds (the paper's §4.2).
#include <array>
#include <cstddef>
#include <cstdint>

namespace ergopop::distributions {

inline constexpr std::uint32_t kPhiloxM0 = 0xD2511F53U;  // the paper's Philox4x32 multipliers
inline constexpr std::uint32_t kPhiloxM1 = 0xCD9E8D57U;
inline constexpr std::uint32_t kPhiloxW0 = 0x9E3779B9U;  // key bump: golden ratio
inline constexpr std::uint32_t kPhiloxW1 = 0xBB67AE85U;  // key bump: √3 − 1
inline constexpr int kPhiloxRounds = 10;
inline constexpr std::size_t kPhiloxLanes = 8;

// Eight doubles, one per lane: the batch width every eight-lane routine of the population loop shares.
using DoubleLanes = std::array<double, kPhiloxLanes>;

// Counter words in, random words out; lane l is one counter {w0[l], w1[l], w2[l], w3[l]}.
struct PhiloxLanes {
  alignas(32) std::array<std::uint32_t, kPhiloxLanes> w0{};
  alignas(32) std::array<std::uint32_t, kPhiloxLanes> w1{};
  alignas(32) std::array<std::uint32_t, kPhiloxLanes> w2{};
  alignas(32) std::array<std::uint32_t, kPhiloxLanes> w3{};

  // Word i (0 … 3) of every lane.
  [[nodiscard]] const std::array<std::uint32_t, kPhiloxLanes>& word(unsigned i) const noexcept {
    return i == 0 ? w0 : (i == 1 ? w1 : (i == 2 ? w2 : w3));
  }
};

// Replaces every lane's counter by Philox4x32-10(counter, {key0, key1}). Allocation-free.
void philox4x32_10(PhiloxLanes& lanes, std::uint32_t key0, std::uint32_t key1) noexcept;

// The portable scalar loop philox4x32_10 falls back to without AVX2 (exposed so tests check it too).
void philox4x32_10_portable(PhiloxLanes& lanes, std::uint32_t key0, std::uint32_t key1) noexcept;

}  // namespace ergopop::distributions
