#include "engine/type7_quantiles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ergopop::engine {

Type7Point type7_point(std::size_t n, double p) noexcept {
  const double h = static_cast<double>(n - 1) * p;
  const double floor_h = std::floor(h);
  const auto low = static_cast<std::size_t>(floor_h);
  return {low, std::min(low + 1, n - 1), h - floor_h};
}

double type7_interpolate(double low, double high, double fraction) noexcept {
  if (fraction == 0.0 || high == low || std::isinf(low)) return low;
  return low + fraction * (high - low);
}

Type7Selection::Type7Selection(std::span<const double> values, std::size_t first_rank, std::size_t count,
                               bool mirrored, SelectOrder order) {
  if (count == 0) throw std::invalid_argument("type-7 quantiles of an empty set of values");
  std::vector<std::size_t> ranks;
  ranks.reserve(2 * kReportPercentiles.size());
  for (std::size_t i = 0; i < kReportPercentiles.size(); ++i) {
    const Type7Point point = type7_point(count, kReportPercentiles[i]);
    fractions_[i] = point.fraction;
    // A decreasing transform reverses the order: the transformed value at rank r is the transform of the
    // value at rank count − 1 − r.
    for (std::size_t r : {point.low_rank, point.high_rank})
      ranks.push_back(first_rank + (mirrored ? count - 1 - r : r));
  }
  values_ = bucket_order_statistics(values, ranks, order);
}

}  // namespace ergopop::engine
