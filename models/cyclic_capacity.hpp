#pragma once
// The Ma model's capacity c = F_cem/MVC over a repeated cycle, in closed form. Under "ma" and "ma_recovery"
// (models/ma_recovery_model.hpp) every piecewise-constant step maps the capacity affinely, c ← a·c + b with
// a > 0: a work step of relative load f for τ seconds c ← c·exp(−f τ / (60 m)) (the paper's eq. 1 integrated,
// m in minutes), a rest c ← 1 − (1 − c)·exp(−R τ / 60) (recovery, R in min⁻¹; "ma" does not recover, a = 1,
// b = 0). A cycle is a composition of steps, so its map is affine too, and n cycles from c₀ = 1 give
//     c_n = Aⁿ + B·(1 − Aⁿ)/(1 − A)       (a geometric series; c_n = 1 when A = 1, then B = 0),
// which decreases monotonically from 1 toward the fixed point B/(1 − A). A cycle exhausts its worker when it
// starts at or below its critical capacity (the smallest start it survives; exhaustion in a cycle is monotone
// in the capacity at its start, every step's map being increasing), so the first exhausted cycle is the first
// n with c_n ≤ c_crit, found here in closed form.
#include <cmath>
#include <cstdint>

namespace ergopop::models {

struct AffineCapacityMap {
  double a = 1.0;
  double b = 0.0;
  [[nodiscard]] double operator()(double c) const noexcept { return a * c + b; }
};

// The capacity at the start of cycle n (n = 0: 1), the cycle's map being `cycle`.
[[nodiscard]] inline double cycle_start_capacity(const AffineCapacityMap& cycle, std::uint64_t n) noexcept {
  if (n == 0 || cycle.a >= 1.0) return 1.0;
  if (!(cycle.a > 0.0)) return cycle.b;  // the first cycle empties the capacity down to its recovery
  // Aⁿ and the series (1 − Aⁿ)/(1 − A) through expm1 and log, accurate when A is close to 1.
  const double log_a = std::log(cycle.a);
  const double nd = static_cast<double>(n);
  const double a_n = std::exp(nd * log_a);
  const double series = std::expm1(nd * log_a) / std::expm1(log_a);
  return a_n + cycle.b * series;
}

// The first n in [0, cycles) with cycle_start_capacity(cycle, n) ≤ critical, or `cycles` if none.
[[nodiscard]] inline std::uint64_t first_exhausted_cycle(const AffineCapacityMap& cycle, double critical,
                                                         std::uint64_t cycles) noexcept {
  if (cycles == 0) return 0;
  if (cycle_start_capacity(cycle, 0) <= critical) return 0;
  if (cycle.a >= 1.0) return cycles;  // the capacity stays at 1
  const double limit = cycle.a > 0.0 ? cycle.b / (1.0 - cycle.a) : cycle.b;
  if (!(critical > limit)) {
    // Never below c_crit (up to rounding: check the last cycle once).
    return cycle_start_capacity(cycle, cycles - 1) <= critical ? cycles - 1 : cycles;
  }
  // Aⁿ (1 − c*) ≤ c_crit − c*: n ≥ ln((c_crit − c*)/(1 − c*)) / ln A; then corrected against the closed form.
  const double estimate = std::log((critical - limit) / (1.0 - limit)) / std::log(cycle.a);
  std::uint64_t n = 1;
  if (estimate > 1.0)
    n = estimate >= static_cast<double>(cycles) ? cycles : static_cast<std::uint64_t>(estimate);
  while (n > 1 && cycle_start_capacity(cycle, n - 1) <= critical) --n;
  while (n < cycles && cycle_start_capacity(cycle, n) > critical) ++n;
  return n;
}

}  // namespace ergopop::models
