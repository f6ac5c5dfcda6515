#include "studies/runs/held_capacity_percentiles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <tbb/parallel_sort.h>

#include "engine/type7_quantiles.hpp"

namespace ergopop::studies {

namespace {

// Who is left, by position in the rate order: a Fenwick tree of 0/1 counts, all present at first.
class PresentPositions {
 public:
  explicit PresentPositions(std::size_t n) : tree_(n + 1) {
    for (std::size_t i = 1; i <= n; ++i) tree_[i] = static_cast<std::uint32_t>(i & (~i + 1));  // lowbit
    top_ = 1;
    while (top_ * 2 <= n) top_ *= 2;
  }
  void remove(std::size_t position) {
    for (std::size_t i = position + 1; i < tree_.size(); i += i & (~i + 1)) --tree_[i];
  }
  // The position of the k-th (0-based) present one; k < the number present.
  [[nodiscard]] std::size_t kth(std::size_t k) const {
    std::size_t at = 0;
    std::uint64_t left = k + 1;
    for (std::size_t step = top_; step > 0; step /= 2)
      if (at + step < tree_.size() && tree_[at + step] < left) {
        at += step;
        left -= tree_[at];
      }
    return at;  // the 1-based index at + 1, 0-based at
  }

 private:
  std::vector<std::uint32_t> tree_;
  std::size_t top_ = 0;
};

}  // namespace

std::vector<engine::ReportQuantiles> held_capacity_percentiles(std::span<const double> met_s,
                                                               std::span<const double> signed_rate,
                                                               std::span<const double> times_s) {
  const std::size_t n = met_s.size();
  std::vector<engine::ReportQuantiles> out(times_s.size());
  if (n == 0) return out;
  // Ascending HS(t): descending rate, ties by worker index (a strict order, so the same for any thread
  // count).
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  tbb::parallel_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const double ra = std::abs(signed_rate[a]);
    const double rb = std::abs(signed_rate[b]);
    return ra > rb || (ra == rb && a < b);
  });
  // The positions to remove at each reporting time: the workers whose MET falls before it and after the
  // time before (a counting sort by that time's index).
  const auto exhausted_at = [&](std::uint32_t worker) {
    return static_cast<std::size_t>(std::upper_bound(times_s.begin(), times_s.end(), met_s[worker]) -
                                    times_s.begin());
  };
  std::vector<std::size_t> first(times_s.size() + 2, 0);
  for (std::uint32_t w : order) ++first[exhausted_at(w) + 1];
  for (std::size_t c = 1; c < first.size(); ++c) first[c] += first[c - 1];
  std::vector<std::uint32_t> removals(n);
  {
    std::vector<std::size_t> next(first.begin(), first.end() - 1);
    for (std::size_t k = 0; k < n; ++k)
      removals[next[exhausted_at(order[k])]++] = static_cast<std::uint32_t>(k);
  }
  PresentPositions present(n);
  std::uint64_t exhausted = 0;
  for (std::size_t c = 0; c < times_s.size(); ++c) {
    for (std::size_t r = first[c]; r < first[c + 1]; ++r) present.remove(removals[r]);
    exhausted += first[c + 1] - first[c];
    const double t = times_s[c];
    const auto hs = [&](std::size_t rank) {
      return std::exp(-std::abs(signed_rate[order[present.kth(rank - exhausted)]]) * t);
    };
    for (std::size_t i = 0; i < engine::kReportPercentiles.size(); ++i) {
      const engine::Type7Point p = engine::type7_point(n, engine::kReportPercentiles[i]);
      out[c][i] = p.low_rank < exhausted
                      ? std::numeric_limits<double>::quiet_NaN()
                      : engine::type7_interpolate(hs(p.low_rank), hs(p.high_rank), p.fraction);
    }
  }
  return out;
}

}  // namespace ergopop::studies
