#pragma once
// Running count, mean, variance, minimum and maximum of a stream of values, by Welford's update
// (B. P. Welford, Technometrics 4:419, 1962) and the pairwise merge of Chan, Golub & LeVeque
// ("Updating formulae and a pairwise algorithm for computing sample variances", 1979):
//   n = n_a + n_b,  δ = mean_b − mean_a,  mean = mean_a + δ·n_b/n,  M2 = M2_a + M2_b + δ²·n_a·n_b/n.
// Merging is deterministic; merged in a fixed order (as reduce_workers does) the result is
// reproducible to the bit. add() is branch-light and never allocates.
#include <cstdint>
#include <limits>

#include "engine/confidence_interval.hpp"

namespace ergopop::engine {

class RunningStats {
 public:
  void add(double value) noexcept {
    ++count_;
    const double delta = value - mean_;
    mean_ += delta / static_cast<double>(count_);
    m2_ += delta * (value - mean_);
    if (value < min_) min_ = value;
    if (value > max_) max_ = value;
  }
  void merge(const RunningStats& other) noexcept;
  // From already reduced moments (count, mean, M2 = Σ (x − mean)², min, max), e.g. a block's
  // ShiftedSums (engine/shifted_sums.hpp).
  [[nodiscard]] static RunningStats from_moments(std::uint64_t count, double mean, double m2, double min,
                                                 double max) noexcept {
    RunningStats s;
    s.count_ = count;
    s.mean_ = mean;
    s.m2_ = m2;
    s.min_ = min;
    s.max_ = max;
    return s;
  }

  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  // NaN when empty.
  [[nodiscard]] double mean() const noexcept;
  // Sample variance (divisor n − 1); NaN for fewer than two values.
  [[nodiscard]] double variance() const noexcept;
  [[nodiscard]] double sd() const noexcept;
  // +∞ / −∞ when empty.
  [[nodiscard]] double min() const noexcept { return min_; }
  [[nodiscard]] double max() const noexcept { return max_; }

 private:
  std::uint64_t count_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;  // Σ (x − mean)²
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

// Two-sided confidence interval of the mean, mean ± t_{(1+c)/2, n−1}·sd/√n (Student t quantile from
// Boost.Math). Throws std::invalid_argument for fewer than two values or c outside (0, 1).
[[nodiscard]] ConfidenceInterval mean_confidence_interval(const RunningStats& stats,
                                                          double confidence = kDefaultConfidence);

}  // namespace ergopop::engine
