#pragma once
// The unsigned 64-bit key of a double whose unsigned order is the numeric order of non-NaN doubles
// (−0.0 just before +0.0): negative values have all bits flipped, the others only the sign bit. Used
// by the bucketed selection (engine/bucket_select.hpp) and the radix sort (engine/radix_sort.hpp).
#include <bit>
#include <cstdint>

namespace ergopop::engine {

inline constexpr std::uint64_t kSignBit = std::uint64_t{1} << 63;

[[nodiscard]] inline std::uint64_t order_key(double x) noexcept {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  return (bits & kSignBit) != 0 ? ~bits : bits | kSignBit;
}

// Inverse of order_key.
[[nodiscard]] inline double key_value(std::uint64_t key) noexcept {
  return std::bit_cast<double>((key & kSignBit) != 0 ? key & ~kSignBit : ~key);
}

}  // namespace ergopop::engine
