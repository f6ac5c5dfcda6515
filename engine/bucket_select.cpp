#include "engine/bucket_select.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/order_key.hpp"
#include "engine/order_statistics.hpp"

namespace ergopop::engine {

namespace {

constexpr std::int32_t kNotWanted = -1;
constexpr std::size_t kRangeSample = 8192;  // values read to set the bucket range

// key_of(x): order_key of x, or of |x|.
template <class Key>
std::vector<double> select_by_key(std::span<const double> values, std::span<const std::size_t> ranks,
                                  Key key_of) {
  const std::size_t n = values.size();
  for (std::size_t r : ranks)
    if (r >= n)
      throw std::invalid_argument("order statistic rank " + std::to_string(r) + " out of range for " +
                                  std::to_string(n) + " values");
  if (ranks.empty()) return {};

  // The bucket range from an evenly spaced sample of the values: keys outside it are clamped into
  // the first or last bucket, which keeps the bucket map monotone (non-decreasing), so the result
  // stays exact; the sample only has to make the wanted buckets small, and costs n / stride reads
  // instead of a full pass.
  const std::size_t stride = std::max<std::size_t>(1, n / kRangeSample);
  std::uint64_t min_key = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t max_key = 0;
  for (std::size_t i = 0; i < n; i += stride) {
    const std::uint64_t k = key_of(values[i]);
    min_key = std::min(min_key, k);
    max_key = std::max(max_key, k);
  }
  unsigned shift = 0;
  while (((max_key - min_key) >> shift) >= kSelectBuckets) ++shift;
  const auto bucket_of = [&](double x) {
    const std::uint64_t k = key_of(x);
    if (k <= min_key) return std::size_t{0};
    return std::min(static_cast<std::size_t>((k - min_key) >> shift), kSelectBuckets - 1);
  };

  // Pass 2: counts per bucket; then the bucket and in-bucket rank of every wanted rank.
  std::vector<std::uint64_t> first_rank(kSelectBuckets + 1, 0);  // counts, then cumulative
  bool has_nan = false;
  for (double x : values) {
    has_nan |= std::isnan(x);
    ++first_rank[bucket_of(x) + 1];
  }
  if (has_nan) throw std::invalid_argument("cannot order NaN values");
  for (std::size_t b = 0; b < kSelectBuckets; ++b) first_rank[b + 1] += first_rank[b];
  std::vector<std::int32_t> slot_of_bucket(kSelectBuckets, kNotWanted);
  std::vector<std::size_t> wanted_buckets;
  std::vector<std::size_t> bucket_of_rank(ranks.size());
  for (std::size_t i = 0; i < ranks.size(); ++i) {
    // The bucket b with first_rank[b] <= rank < first_rank[b + 1].
    const auto it = std::upper_bound(first_rank.begin(), first_rank.end(), ranks[i]);
    const auto b = static_cast<std::size_t>(it - first_rank.begin()) - 1;
    bucket_of_rank[i] = b;
    if (slot_of_bucket[b] == kNotWanted) {
      slot_of_bucket[b] = static_cast<std::int32_t>(wanted_buckets.size());
      wanted_buckets.push_back(b);
    }
  }

  // Pass 3: gather the wanted buckets' values, then select inside each.
  std::vector<std::vector<double>> members(wanted_buckets.size());
  for (std::size_t s = 0; s < wanted_buckets.size(); ++s)
    members[s].reserve(first_rank[wanted_buckets[s] + 1] - first_rank[wanted_buckets[s]]);
  for (double x : values) {
    const std::int32_t slot = slot_of_bucket[bucket_of(x)];
    // The member is its key's value: x, or |x| when ordering magnitudes.
    if (slot != kNotWanted) members[static_cast<std::size_t>(slot)].push_back(key_value(key_of(x)));
  }
  std::vector<double> out(ranks.size());
  for (std::size_t s = 0; s < wanted_buckets.size(); ++s) {
    std::vector<std::size_t> local_ranks;
    std::vector<std::size_t> positions;
    for (std::size_t i = 0; i < ranks.size(); ++i) {
      if (bucket_of_rank[i] != wanted_buckets[s]) continue;
      local_ranks.push_back(ranks[i] - first_rank[wanted_buckets[s]]);
      positions.push_back(i);
    }
    const std::vector<double> selected = select_order_statistics(members[s], local_ranks);
    for (std::size_t i = 0; i < positions.size(); ++i) out[positions[i]] = selected[i];
  }
  return out;
}

}  // namespace

std::vector<double> bucket_order_statistics(std::span<const double> values,
                                            std::span<const std::size_t> ranks, SelectOrder order) {
  if (order == SelectOrder::magnitude)
    return select_by_key(values, ranks, [](double x) { return order_key(std::fabs(x)); });
  return select_by_key(values, ranks, [](double x) { return order_key(x); });
}

}  // namespace ergopop::engine
