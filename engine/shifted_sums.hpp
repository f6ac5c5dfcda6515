#pragma once
// Count, sum and sum of squares of x − K, minimum and maximum, where the shift K is the first value
// added: the "shifted data" form of the variance (Chan, Golub & LeVeque 1983, "Algorithms for
// computing the sample variance: analysis and recommendations", §3), which keeps the cancellation
// of Σd² − (Σd)²/n small when K lies near the mean, and adds a value with three additions, one
// product and no division. Welford's update (engine/running_stats.hpp) divides once per value, and
// that division dominated the per-worker loop; a block of workers accumulates here and hands the
// result to RunningStats for the exact, ordered merge.
#include <cstdint>
#include <limits>

#include "engine/running_stats.hpp"

namespace ergopop::engine {

class ShiftedSums {
 public:
  void add(double value) noexcept {
    if (count_ == 0) shift_ = value;
    ++count_;
    const double d = value - shift_;
    sum_ += d;
    sum_squares_ += d * d;
    if (value < min_) min_ = value;
    if (value > max_) max_ = value;
  }

  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }

  // The same statistics in Welford form: mean K + Σd/n, M2 = Σd² − (Σd)²/n.
  [[nodiscard]] RunningStats to_running_stats() const noexcept {
    if (count_ == 0) return {};
    const double n = static_cast<double>(count_);
    const double mean_offset = sum_ / n;
    const double m2 = sum_squares_ - sum_ * mean_offset;
    return RunningStats::from_moments(count_, shift_ + mean_offset, m2 < 0.0 ? 0.0 : m2, min_, max_);
  }

 private:
  std::uint64_t count_ = 0;
  double shift_ = 0.0;
  double sum_ = 0.0;
  double sum_squares_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace ergopop::engine
