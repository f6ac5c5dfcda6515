#pragma once
// Closed forms of the Ma dynamic fatigue model (Ma, Chablat, Bennis et al., eq. 1-3):
//   dF_cem/dt = -k (F_cem / MVC) F_load(t),  k = 1/m,
// with m the fatigue resistance in minutes. Integrating gives
//   F_cem(t) / MVC = exp(-k ∫_0^t f(u) du),  f = F_load / MVC,
// and, for a constant load, the maximum endurance time MET = -ln(f) / (k f)   (eq. 3).
// Time here is in seconds (SI, docs/architecture.md, "Units"); m stays in minutes as in the paper.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ergopop::models::ma {

inline constexpr double kSecondsPerMinute = 60.0;

inline void require_finite(double value, const char* what) {
  if (!std::isfinite(value)) throw std::invalid_argument(std::string(what) + " must be finite");
}

inline void require_resistance(double m_min) {
  require_finite(m_min, "fatigue resistance m");
  if (m_min <= 0.0) throw std::invalid_argument("fatigue resistance m must be > 0 minutes");
}

// f = +∞ is a worker without strength at the joint (a percentile S + zσ floored at 0,
// models/joint_strength.hpp): the load cannot be held, as for any f ≥ 1. NaN and f < 0 are errors.
inline void require_relative_load(double f) {
  if (!(f >= 0.0)) throw std::invalid_argument("relative load f must be ≥ 0 (+inf: no strength)");
}

// Remaining capacity F_cem/MVC after a load whose time integral is `load_integral_s`
// (∫ f dt in seconds, ≥ 0), for fatigue resistance m (minutes). Eq. 2 of the paper.
inline double capacity_after(double load_integral_s, double m_min) {
  require_finite(load_integral_s, "load integral ∫f dt");
  if (load_integral_s < 0.0) throw std::invalid_argument("load integral ∫f dt must be ≥ 0 seconds");
  require_resistance(m_min);
  return std::exp(-load_integral_s / (m_min * kSecondsPerMinute));
}

// Eq. 3. MET in seconds for a constant relative load f and fatigue resistance m (minutes).
// f ≥ 1: the load cannot be held at all (0). f → 0: MET → ∞ (returned as +inf, never NaN);
// a tiny f whose MET exceeds the largest double is reported as +inf as well.
inline double met_s(double f, double m_min) {
  require_relative_load(f);
  require_resistance(m_min);
  if (f >= 1.0) return 0.0;
  if (f == 0.0) return std::numeric_limits<double>::infinity();
  // -ln(f) ≤ 745 for every positive double, so the quotient is finite unless f is below
  // about 745 / DBL_MAX; guard the product rather than let it overflow silently.
  const double shape = -std::log(f) / f;
  const double scale = m_min * kSecondsPerMinute;
  if (shape > std::numeric_limits<double>::max() / scale) return std::numeric_limits<double>::infinity();
  return shape * scale;
}

// Strength reduction 1 - F_cem(t)/MVC after holding constant f for t seconds; 1 for f = +∞.
inline double reduction_after(double f, double t_s, double m_min) {
  require_relative_load(f);
  require_finite(t_s, "duration t");
  if (t_s < 0.0) throw std::invalid_argument("duration t must be ≥ 0 seconds");
  require_resistance(m_min);
  // No strength: the capacity is gone at once (∞·0 would be NaN at t = 0).
  if (std::isinf(f)) return 1.0;
  return -std::expm1(-f * t_s / (m_min * kSecondsPerMinute));
}

}  // namespace ergopop::models::ma
