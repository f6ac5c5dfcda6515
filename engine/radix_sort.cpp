#include "engine/radix_sort.hpp"

#include <array>
#include <cstddef>

#include "engine/order_key.hpp"

namespace ergopop::engine {

namespace {
constexpr unsigned kDigitBits = 11;
constexpr std::size_t kDigitValues = std::size_t{1} << kDigitBits;
constexpr std::uint64_t kDigitMask = kDigitValues - 1;
constexpr unsigned kPasses = (64 + kDigitBits - 1) / kDigitBits;  // 6
}  // namespace

void radix_sort(std::span<double> values, std::vector<std::uint64_t>& scratch) {
  const std::size_t n = values.size();
  if (n < 2) return;
  scratch.resize(2 * n);
  std::uint64_t* from = scratch.data();
  std::uint64_t* to = scratch.data() + n;
  // Every pass's digit counts in one read of the keys.
  std::array<std::array<std::uint32_t, kDigitValues>, kPasses> counts{};
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t key = order_key(values[i]);
    from[i] = key;
    for (unsigned pass = 0; pass < kPasses; ++pass) ++counts[pass][(key >> (pass * kDigitBits)) & kDigitMask];
  }
  for (unsigned pass = 0; pass < kPasses; ++pass) {
    std::array<std::uint32_t, kDigitValues>& count = counts[pass];
    const unsigned shift = pass * kDigitBits;
    if (count[(from[0] >> shift) & kDigitMask] == n) continue;  // every key has this digit
    // Counts to starting offsets.
    std::uint32_t offset = 0;
    for (std::uint32_t& c : count) {
      const std::uint32_t here = c;
      c = offset;
      offset += here;
    }
    for (std::size_t i = 0; i < n; ++i) to[count[(from[i] >> shift) & kDigitMask]++] = from[i];
    std::swap(from, to);
  }
  for (std::size_t i = 0; i < n; ++i) values[i] = key_value(from[i]);
}

}  // namespace ergopop::engine
