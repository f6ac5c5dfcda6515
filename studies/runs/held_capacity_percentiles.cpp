#include "studies/runs/held_capacity_percentiles.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "engine/order_key.hpp"
#include "engine/type7_quantiles.hpp"

namespace ergopop::studies {

namespace {

constexpr std::size_t kBucketBits = 16;
constexpr std::size_t kBuckets = std::size_t{1} << kBucketBits;

// |x| as a key whose unsigned order is the order of the magnitudes (a non-negative double's bit pattern).
[[nodiscard]] std::uint64_t magnitude_key(double x) noexcept {
  return std::bit_cast<std::uint64_t>(x) & ~engine::kSignBit;
}

// Monotone buckets of the magnitudes: (key − the least finite key) >> shift, the shift the smallest that
// fits the finite keys' range into kBuckets, an infinite magnitude clamped to the last bucket.
class MagnitudeBuckets {
 public:
  explicit MagnitudeBuckets(std::span<const double> values) {
    std::uint64_t low = std::numeric_limits<std::uint64_t>::max();
    std::uint64_t high = 0;
    for (const double v : values)
      if (std::isfinite(v)) {
        low = std::min(low, magnitude_key(v));
        high = std::max(high, magnitude_key(v));
      }
    low_ = low <= high ? low : 0;
    const std::uint64_t range = low <= high ? high - low : 0;
    while ((range >> shift_) >= kBuckets) ++shift_;
  }
  [[nodiscard]] std::size_t operator()(double v) const noexcept {
    const std::uint64_t key = magnitude_key(v);
    if (key < low_) return 0;
    return static_cast<std::size_t>(std::min<std::uint64_t>((key - low_) >> shift_, kBuckets - 1));
  }

 private:
  std::uint64_t low_ = 0;
  unsigned shift_ = 0;
};

}  // namespace

std::vector<engine::ReportQuantiles> held_capacity_percentiles(std::span<const double> met_s,
                                                               std::span<const double> signed_rate,
                                                               std::span<const double> times_s) {
  const std::size_t n = met_s.size();
  const std::size_t times = times_s.size();
  std::vector<engine::ReportQuantiles> out(times);
  if (n == 0) return out;
  // The reporting time from which a worker is exhausted (MET < t), times.size() if never.
  const auto exhausted_from = [&](std::size_t k) {
    return static_cast<std::size_t>(std::upper_bound(times_s.begin(), times_s.end(), met_s[k]) -
                                    times_s.begin());
  };
  // Each worker's bucket and first exhausted reporting time, computed once.
  const MagnitudeBuckets bucket_of(signed_rate);
  std::vector<std::uint16_t> bucket(n);
  std::vector<std::uint32_t> from(n);
  for (std::size_t k = 0; k < n; ++k) {
    bucket[k] = static_cast<std::uint16_t>(bucket_of(signed_rate[k]));
    from[k] = static_cast<std::uint32_t>(exhausted_from(k));
  }
  // The workers by bucket (a counting sort): bucket b holds members[start[b]] … members[start[b + 1] − 1].
  std::vector<std::uint32_t> start(kBuckets + 1, 0);
  for (const std::uint16_t b : bucket) ++start[b + 1];
  for (std::size_t b = 0; b < kBuckets; ++b) start[b + 1] += start[b];
  std::vector<std::uint32_t> members(n);
  std::vector<std::uint32_t> present(kBuckets);  // per bucket, the workers not yet exhausted
  for (std::size_t k = 0; k < n; ++k)
    members[start[bucket[k]] + present[bucket[k]]++] = static_cast<std::uint32_t>(k);
  // The workers exhausted from each reporting time (a counting sort by that time).
  std::vector<std::uint32_t> exhausted_start(times + 2, 0);
  for (const std::uint32_t f : from) ++exhausted_start[f + 1];
  for (std::size_t c = 0; c <= times; ++c) exhausted_start[c + 1] += exhausted_start[c];
  std::vector<std::uint32_t> by_exhaustion(n);
  {
    std::vector<std::uint32_t> next(exhausted_start.begin(), exhausted_start.end() - 1);
    for (std::size_t k = 0; k < n; ++k) by_exhaustion[next[from[k]]++] = static_cast<std::uint32_t>(k);
  }
  std::vector<std::uint64_t> below(kBuckets + 1);  // per bucket, the present workers in lower buckets
  std::vector<double> candidates;
  for (std::size_t c = 0; c < times; ++c) {
    for (std::size_t i = exhausted_start[c]; i < exhausted_start[c + 1]; ++i)
      --present[bucket[by_exhaustion[i]]];
    const std::uint64_t exhausted = exhausted_start[c + 1];
    const std::uint64_t left = n - exhausted;
    below[0] = 0;
    for (std::size_t b = 0; b < kBuckets; ++b) below[b + 1] = below[b] + present[b];
    // The magnitude at 0-based ascending rank r among the workers left at t: in the bucket where the
    // count passes r, selected among its members left.
    const auto rate_at = [&](std::uint64_t r) {
      const std::size_t b =
          static_cast<std::size_t>(std::upper_bound(below.begin(), below.end(), r) - below.begin()) - 1;
      candidates.clear();
      for (std::size_t i = start[b]; i < start[b + 1]; ++i)
        if (from[members[i]] > c) candidates.push_back(std::abs(signed_rate[members[i]]));
      const auto at = candidates.begin() + static_cast<std::ptrdiff_t>(r - below[b]);
      std::nth_element(candidates.begin(), at, candidates.end());
      return *at;
    };
    const double t = times_s[c];
    for (std::size_t i = 0; i < engine::kReportPercentiles.size(); ++i) {
      const engine::Type7Point p = engine::type7_point(n, engine::kReportPercentiles[i]);
      if (p.low_rank < exhausted) {
        out[c][i] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      // Ascending HS(t) among those left is descending rate: HS rank j is ascending rate rank left − 1 − j.
      const double low = std::exp(-rate_at(left - 1 - (p.low_rank - exhausted)) * t);
      const double high = std::exp(-rate_at(left - 1 - (p.high_rank - exhausted)) * t);
      out[c][i] = engine::type7_interpolate(low, high, p.fraction);
    }
  }
  return out;
}

}  // namespace ergopop::studies
