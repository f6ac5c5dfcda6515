#include "engine/quantile_sketch.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "engine/radix_sort.hpp"

namespace ergopop::engine {
namespace {
std::uint64_t level_weight(std::size_t level) { return std::uint64_t{1} << level; }
}  // namespace

QuantileSketch::QuantileSketch(std::size_t level_capacity, std::uint64_t expected_count)
    : capacity_(level_capacity) {
  if (level_capacity < 2 || level_capacity % 2 != 0) {
    throw std::invalid_argument("quantile sketch: level capacity must be even and at least 2, got " +
                                std::to_string(level_capacity));
  }
  ensure_level(0);
  // Level h first receives values when level h − 1 compacts, which takes k values of weight 2^(h−1):
  // n values reach level h only if k·2^(h−1) ≤ n.
  constexpr std::size_t kMaxLevels = 64;
  for (std::size_t level = 1; level < kMaxLevels; ++level) {
    if (static_cast<double>(capacity_) * std::ldexp(1.0, static_cast<int>(level) - 1) >
        static_cast<double>(expected_count)) {
      break;
    }
    ensure_level(level);
  }
  // Streaming, a level never holds more than k values when k/2 arrive: k + k/2 covers every merge.
  scratch_.reserve(capacity_ + capacity_ / 2 + 1);
  // The staging run never exceeds k + 1 values when streaming (radix_sort wants twice that in keys).
  sort_keys_.reserve(2 * (capacity_ + 1));
}

void QuantileSketch::reject_nan() {
  throw std::invalid_argument(
      "quantile sketch: a value is NaN; quantiles are defined for ordered values only");
}

void QuantileSketch::ensure_level(std::size_t level) {
  while (levels_.size() <= level) {
    levels_.emplace_back().reserve(capacity_ + 1);
    next_offset_.push_back(0);
  }
}

void QuantileSketch::seal() {
  if (staging_sorted_) return;
  radix_sort(levels_[0], sort_keys_);
  staging_sorted_ = true;
}

void QuantileSketch::merge_sorted_into(std::size_t level, const double* first, const double* last) {
  std::vector<double>& target = levels_[level];
  scratch_.resize(target.size() + static_cast<std::size_t>(last - first));
  std::merge(target.begin(), target.end(), first, last, scratch_.begin());
  target.swap(scratch_);
}

void QuantileSketch::compact_from(std::size_t level) {
  for (; level < levels_.size() && levels_[level].size() >= capacity_; ++level) {
    ensure_level(level + 1);
    if (level == 0) seal();
    std::vector<double>& buffer = levels_[level];
    const std::size_t paired = buffer.size() - buffer.size() % 2;  // an odd one out (the largest) stays
    // Keep every other value in place (a sorted run at the front), then merge it into the level above.
    std::size_t kept = 0;
    for (std::size_t i = next_offset_[level]; i < paired; i += 2) buffer[kept++] = buffer[i];
    merge_sorted_into(level + 1, buffer.data(), buffer.data() + kept);
    const bool odd = paired != buffer.size();
    const double held_back = buffer.back();
    buffer.clear();
    if (odd) buffer.push_back(held_back);
    next_offset_[level] ^= 1U;
    error_weight_ += level_weight(level);
  }
}

void QuantileSketch::merge(const QuantileSketch& other) {
  if (other.capacity_ != capacity_) {
    throw std::invalid_argument("quantile sketch: cannot merge level capacities " +
                                std::to_string(other.capacity_) + " into " + std::to_string(capacity_));
  }
  if (other.count_ == 0) return;
  ensure_level(other.levels_.size() - 1);
  const std::vector<double>& staging = other.levels_[0];
  if (staging_sorted_ && other.staging_sorted_) {
    merge_sorted_into(0, staging.data(), staging.data() + staging.size());
  } else {
    levels_[0].insert(levels_[0].end(), staging.begin(), staging.end());
    staging_sorted_ = levels_[0].size() <= 1;
  }
  for (std::size_t level = 1; level < other.levels_.size(); ++level) {
    const std::vector<double>& run = other.levels_[level];
    merge_sorted_into(level, run.data(), run.data() + run.size());
  }
  count_ += other.count_;
  error_weight_ += other.error_weight_;
  min_ = std::min(min_, other.min_);
  max_ = std::max(max_, other.max_);
  for (std::size_t level = 0; level < levels_.size(); ++level) compact_from(level);
}

std::size_t QuantileSketch::retained() const noexcept {
  std::size_t total = 0;
  for (const std::vector<double>& level : levels_) total += level.size();
  return total;
}

std::vector<double> QuantileSketch::quantiles(std::span<const double> probabilities) const {
  if (count_ == 0) throw std::invalid_argument("quantile sketch: no values");
  for (double p : probabilities) {
    if (!(p >= 0.0 && p <= 1.0)) {
      throw std::invalid_argument("quantile sketch: expected a probability in [0, 1], got " +
                                  std::to_string(p));
    }
  }
  std::vector<std::pair<double, std::uint64_t>> weighted;
  weighted.reserve(retained());
  for (std::size_t level = 0; level < levels_.size(); ++level) {
    for (double value : levels_[level]) weighted.emplace_back(value, level_weight(level));
  }
  std::sort(weighted.begin(), weighted.end());
  std::vector<double> out;
  out.reserve(probabilities.size());
  for (double p : probabilities) {
    if (p == 0.0) {
      out.push_back(min_);
      continue;
    }
    if (p == 1.0) {
      out.push_back(max_);
      continue;
    }
    const double target = p * static_cast<double>(count_);
    std::uint64_t cumulative = 0;
    double answer = max_;
    for (const auto& [value, weight] : weighted) {
      cumulative += weight;
      if (static_cast<double>(cumulative) >= target) {
        answer = value;
        break;
      }
    }
    out.push_back(answer);
  }
  return out;
}

double QuantileSketch::quantile(double p) const { return quantiles(std::span<const double>(&p, 1)).front(); }

double QuantileSketch::rank_error_bound() const noexcept {
  return count_ == 0 ? 0.0 : static_cast<double>(error_weight_) / static_cast<double>(count_);
}

double QuantileSketch::a_priori_rank_error_bound(std::uint64_t count, std::size_t level_capacity) noexcept {
  const double k = static_cast<double>(level_capacity);
  const double n = static_cast<double>(count);
  if (n < k) return 0.0;
  return (1.0 + std::log2(n / k)) / k;
}

}  // namespace ergopop::engine
