#pragma once
// The one definition of a sample quantile in ergopop: Hyndman & Fan (1996, The American Statistician
// 50:361) type 7, the default of R's quantile() and NumPy's percentile(). With the n values sorted
// x_0 ≤ … ≤ x_{n−1} and h = (n − 1)·p,
//   Q(p) = x_⌊h⌋ + (h − ⌊h⌋)·(x_⌊h⌋+1 − x_⌊h⌋),
// so Q(0) is the minimum, Q(1) the maximum. Infinite values (an endurance that never ends) are allowed
// and sort last; the rule for them is type7_interpolate's. NaN is not a value.
//
// Type7Selection finds the order statistics the report percentiles need by bucketed selection
// (engine/bucket_select.hpp), read-only and without a sort, and interpolates them after an optional
// monotone transform: the order statistics of g(x) are g of the order statistics (mirrored when g
// decreases), so one stored array answers the quantiles of every g(x), e.g. HS(t) = exp(−rate·t) at each t.
#include <cstddef>
#include <span>
#include <vector>

#include "engine/bucket_select.hpp"
#include "engine/report_percentiles.hpp"

namespace ergopop::engine {

// Where Q(p) of n values lies: between the order statistics at low_rank and high_rank (= low_rank + 1,
// or the last rank), `fraction` of the way.
struct Type7Point {
  std::size_t low_rank = 0;
  std::size_t high_rank = 0;
  double fraction = 0.0;
};

// n ≥ 1, p in [0, 1].
[[nodiscard]] Type7Point type7_point(std::size_t n, double p) noexcept;

// low + fraction·(high − low), except that it is `low` when fraction is 0, when the two are equal, or when
// low is infinite: so ∞ between ∞ and ∞ is ∞ (not ∞ − ∞), and a finite low next to an infinite high is
// ∞ only for a fraction > 0.
[[nodiscard]] double type7_interpolate(double low, double high, double fraction) noexcept;

class Type7Selection {
 public:
  // The order statistics for the report percentiles (engine/report_percentiles.hpp) of the `count` values
  // at sorted ranks first_rank … first_rank + count − 1 of `values` (a subset that sorts contiguously,
  // e.g. the non-negative ones), in `order`. `mirrored`: the transform given to percentiles() decreases.
  // Throws std::invalid_argument if count is 0, the ranks fall outside `values`, or a value is NaN.
  Type7Selection(std::span<const double> values, std::size_t first_rank, std::size_t count, bool mirrored,
                 SelectOrder order);

  // Type-7 quantiles of transform(x) at kReportPercentiles, exactly as if every transformed value had been
  // sorted; transform must be monotone (decreasing iff mirrored).
  template <class Transform>
  [[nodiscard]] ReportQuantiles percentiles(Transform transform) const {
    ReportQuantiles out{};
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = type7_interpolate(transform(values_[2 * i]), transform(values_[2 * i + 1]), fractions_[i]);
    return out;
  }
  [[nodiscard]] ReportQuantiles percentiles() const {
    return percentiles([](double x) { return x; });
  }

 private:
  ReportQuantiles fractions_{};
  std::vector<double> values_;  // per percentile: the values at its low and high rank (of the transform)
};

}  // namespace ergopop::engine
