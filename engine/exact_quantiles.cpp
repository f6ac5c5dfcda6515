#include "engine/exact_quantiles.hpp"

#include "engine/type7_quantiles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ergopop::engine {

double sorted_quantile(std::span<const double> sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("quantile of an empty set of values");
  if (!(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument("quantile: expected a probability in [0, 1], got " + std::to_string(p));
  }
  const Type7Point point = type7_point(sorted.size(), p);
  return type7_interpolate(sorted[point.low_rank], sorted[point.high_rank], point.fraction);
}

void ExactQuantiles::merge(const ExactQuantiles& other) {
  if (other.values_.empty()) return;
  values_.insert(values_.end(), other.values_.begin(), other.values_.end());
  sorted_ = false;
}

void ExactQuantiles::sort_values() {
  if (sorted_) return;
  if (std::any_of(values_.begin(), values_.end(), [](double v) { return std::isnan(v); })) {
    throw std::invalid_argument("quantiles: a value is NaN; quantiles are defined for ordered values only");
  }
  std::sort(values_.begin(), values_.end());
  sorted_ = true;
}

std::vector<double> ExactQuantiles::quantiles(std::span<const double> probabilities) {
  sort_values();
  std::vector<double> out;
  out.reserve(probabilities.size());
  for (double p : probabilities) out.push_back(sorted_quantile(values_, p));
  return out;
}

double ExactQuantiles::quantile(double p) {
  sort_values();
  return sorted_quantile(values_, p);
}

}  // namespace ergopop::engine
