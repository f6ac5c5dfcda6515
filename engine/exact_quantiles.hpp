#pragma once
// Exact sample quantiles of values that fit in memory, by sorting: Hyndman & Fan type 7 with the one rule
// for infinite values of engine/type7_quantiles.hpp. NaN is not a value.
#include <cstddef>
#include <span>
#include <vector>

namespace ergopop::engine {

// Type-7 quantile of already sorted values. Throws std::invalid_argument if `sorted` is empty or p is
// outside [0, 1].
[[nodiscard]] double sorted_quantile(std::span<const double> sorted, double p);

// Collects values; merge() appends in call order (so reduce_workers' block order fixes the content).
class ExactQuantiles {
 public:
  ExactQuantiles() = default;
  // Reserve room for `expected_count` values so add() does not allocate (e.g. a block's size).
  explicit ExactQuantiles(std::size_t expected_count) { values_.reserve(expected_count); }

  void add(double value) {
    values_.push_back(value);
    sorted_ = false;
  }
  void merge(const ExactQuantiles& other);

  [[nodiscard]] std::size_t size() const noexcept { return values_.size(); }
  [[nodiscard]] std::span<const double> values() const noexcept { return values_; }

  // Type-7 quantiles at each p of `probabilities` (each in [0, 1]). Sorts the stored values once (they
  // stay sorted until the next add or merge). Throws std::invalid_argument if empty, if a p is out of
  // range or if a stored value is NaN.
  [[nodiscard]] std::vector<double> quantiles(std::span<const double> probabilities);
  [[nodiscard]] double quantile(double p);

 private:
  void sort_values();

  std::vector<double> values_;
  bool sorted_ = true;
};

}  // namespace ergopop::engine
