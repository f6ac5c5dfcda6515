#pragma once
// Streaming quantiles of more values than fit in memory, with a guaranteed rank error.
//
// A deterministic compactor hierarchy (the structure of Manku, Rajagopalan & Lindsay, SIGMOD 1998,
// and of KLL, Karnin, Lang & Liberty, FOCS 2016, with KLL's random choice replaced by alternation):
// level h holds values of weight 2^h in a buffer of capacity k (even). When a level holds ≥ k values
// it is compacted: sorted, and every other value (starting at offset 0 and 1 on alternate
// compactions of that level) moves up to level h+1 with twice the weight; an odd one out stays. The
// total weight stays exactly n, and no randomness is involved, so the sketch is reproducible; merges
// append level by level and compact, and in a fixed merge order (reduce_workers) give the same
// sketch on any thread count. Levels above 0 are kept sorted (compaction output is sorted and is
// merged in linearly), so only level 0, the staging buffer, is ever sorted by comparison.
//
// Rank error. For any threshold y, a compaction at level h changes the estimated count of values
// ≤ y by at most 2^h (the kept half of the values ≤ y, doubled, is within one of their count). So
// the estimated rank of every y is within E = Σ over compactions of 2^h of the true rank;
// rank_error_bound() returns E/n exactly as accumulated. A priori, each compaction at level h
// consumes ≥ k values of weight 2^h out of a total n, so there are ≤ n/(k·2^h) of them, E ≤ L·n/k
// over the L ≤ 1 + log₂(n/k) levels that compacted:
//     rank error / n ≤ (1 + log₂(n/k)) / k       (a_priori_rank_error_bound).
// With the default k = 8192: 0.14 % at n = 10^7, 0.18 % at 10^9.
// Quantile convention: quantile(p) is the smallest retained value whose cumulative weight reaches
// p·n (the inverse of the estimated CDF), so its true rank lies within ±E of p·n; p = 0 and p = 1
// return the exact minimum and maximum.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace ergopop::engine {

inline constexpr std::size_t kDefaultSketchCapacity = 8192;

class QuantileSketch {
 public:
  // `level_capacity` k (even, ≥ 2): values per level before compaction. `expected_count` (optional)
  // creates the levels n values will need up front, so add() never allocates.
  explicit QuantileSketch(std::size_t level_capacity = kDefaultSketchCapacity,
                          std::uint64_t expected_count = 0);

  // NaN is rejected (std::invalid_argument); ±∞ are ordinary values. Allocation-free once the
  // levels exist (see the constructor).
  void add(double value) {
    if (value != value) reject_nan();
    if (value < min_) min_ = value;
    if (value > max_) max_ = value;
    ++count_;
    levels_[0].push_back(value);
    staging_sorted_ = levels_[0].size() == 1;
    if (levels_[0].size() >= capacity_) compact_from(0);
  }
  // Sorts the values added since the last compaction. Optional: call it at the end of a block, in
  // the block's own task, so that the ordered (serial) merge of blocks only merges sorted runs, in
  // linear time, instead of sorting.
  void seal();
  // Adds `other`'s values. Throws std::invalid_argument if the level capacities differ.
  void merge(const QuantileSketch& other);

  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  [[nodiscard]] std::size_t level_capacity() const noexcept { return capacity_; }
  [[nodiscard]] std::size_t retained() const noexcept;
  [[nodiscard]] double min() const noexcept { return min_; }
  [[nodiscard]] double max() const noexcept { return max_; }

  // Throws std::invalid_argument if the sketch is empty or p is outside [0, 1].
  [[nodiscard]] double quantile(double p) const;
  [[nodiscard]] std::vector<double> quantiles(std::span<const double> probabilities) const;

  // Guaranteed bound on |estimated rank − true rank| / n from the compactions performed (0 while
  // nothing was compacted: the sketch is then exact).
  [[nodiscard]] double rank_error_bound() const noexcept;
  // The bound (1 + log₂(n/k))/k that holds for any n values (0 when n < k).
  [[nodiscard]] static double a_priori_rank_error_bound(std::uint64_t count,
                                                        std::size_t level_capacity) noexcept;

 private:
  [[noreturn]] static void reject_nan();
  void ensure_level(std::size_t level);
  void compact_from(std::size_t level);
  // Merges the sorted run [first, last) into sorted level `level`.
  void merge_sorted_into(std::size_t level, const double* first, const double* last);

  std::size_t capacity_;
  std::vector<std::vector<double>> levels_;  // levels_[h]: values of weight 2^h; sorted for h ≥ 1
  bool staging_sorted_ = true;               // whether levels_[0] is sorted
  std::vector<double> scratch_;              // merge buffer, reserved up front
  std::vector<std::uint64_t> sort_keys_;     // radix_sort's keys for the staging run, reserved up front
  std::vector<unsigned char> next_offset_;   // per level: 0 or 1, alternating
  std::uint64_t count_ = 0;
  std::uint64_t error_weight_ = 0;  // E = Σ 2^h over compactions
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace ergopop::engine
