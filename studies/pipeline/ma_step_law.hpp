#pragma once
// Ma's step law for the cycle kernel of a task of phases (studies/pipeline/phase_kernel.hpp), under "ma" and
// "ma_recovery" (models/ma_fatigue_model.hpp, models/ma_recovery_model.hpp): in a work step of relative load
// f the capacity falls as c·exp(−f·Δt/(60 m)), m the worker's fatigue resistance (min); in a rest step it
// recovers as 1 − (1 − c)·exp(−R·Δt) (R the joint's recovery rate, PhaseTaskModel::recovery_rate_per_min;
// R = 0 under "ma": rest keeps the capacity). A work run's state is u = Π exp(f·Δt/(60 m)) alone (v ≡ 0),
// and exp of a motion frame's f·Δt/(60 m) (an argument below 2⁻⁶) is a degree-7 Taylor polynomial, exact to
// rounding: no transcendental per frame. Derivation: docs/phase_kernel.md.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace ergopop::studies {

class MaStepLaw {
 public:
  // A worker's own part: 1/(60 m) (s⁻¹ per unit of f).
  struct Worker {
    double inv_m_s = 0.0;
  };
  static constexpr bool kOffset = false;
  // The fast step's polynomial is exact to rounding up to this argument (below).
  static constexpr double kFastReach = 0.015625;
  // u may overflow to ∞ in a long run: the capacity maps to 0 there, exhausted anyway; never closed.
  static constexpr double kLargestRunScale = std::numeric_limits<double>::infinity();

  // `recovery_per_min`: R in rest (0: none).
  explicit MaStepLaw(double recovery_per_min) : recovery_per_s_(recovery_per_min / kSecondsPerMinute) {}

  [[nodiscard]] static Worker worker(double resistance_min) noexcept {
    return {1.0 / (kSecondsPerMinute * resistance_min)};
  }

  [[nodiscard]] double rest_keep(std::size_t /*step*/, double dt_s) const noexcept { return keep(dt_s); }
  [[nodiscard]] double rest_keep_within(double into_s) const noexcept { return keep(into_s); }

  [[nodiscard]] static double work_step(std::size_t /*step*/, double dt_s) noexcept { return dt_s; }
  // u ← u·exp(x), x = f·Δt/(60 m), the reach; the fast step's polynomial is off beyond kFastReach.
  template <bool kExact>
  static double work(double dt_s, double f, const Worker& worker, double& u, double& /*v*/) noexcept {
    const double x = f * dt_s * worker.inv_m_s;
    u *= kExact ? exp_small(x) : exp_polynomial(x);
    return x;
  }

  [[nodiscard]] static double probe_point(double into_s) noexcept { return into_s; }
  // A probe at the step's start is not grown (f may be ∞ there: a step that cannot be held,
  // phase_step_strength.hpp).
  static void probe(double into_s, double f, const Worker& worker, double u, double v, double& up,
                    double& vp) noexcept {
    up = into_s > 0.0 ? u * std::exp(f * into_s * worker.inv_m_s) : u;
    vp = v;
  }

  [[nodiscard]] double rest(std::size_t /*step*/, double /*dt_s*/, double step_s, double c) const noexcept {
    return recover(step_s, c);
  }
  // The offset at which c reaches f: c·exp(−f·t/(60 m)) = f at t = 60·m·ln(c/f)/f.
  [[nodiscard]] double exhaustion(std::size_t /*step*/, double /*dt_s*/, double step_s, double f,
                                  const Worker& worker, double& c) const noexcept {
    if (f == 0.0) {
      c = recover(step_s, c);
      return std::numeric_limits<double>::infinity();
    }
    if (c <= f) return 0.0;
    const double end = c * std::exp(-f * step_s * worker.inv_m_s);
    if (end <= f) return std::min(step_s, std::log(c / f) / (f * worker.inv_m_s));
    c = end;
    return std::numeric_limits<double>::infinity();
  }

 private:
  static constexpr double kSecondsPerMinute = 60.0;
  // exp(x) for 0 ≤ x ≤ 2⁻⁶ (kFastReach) by its Taylor polynomial of degree 7: the remainder x⁸/8! < 9e-20 is
  // below the rounding of the result. A motion frame's f·Δt/(60 m) is of order 1e-4.

  static double exp_polynomial(double x) noexcept {
    return 1.0 + x * (1.0 + x * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 +
                                                             x * (1.0 / 120.0 +
                                                                  x * (1.0 / 720.0 + x * (1.0 / 5040.0)))))));
  }
  static double exp_small(double x) noexcept { return x <= kFastReach ? exp_polynomial(x) : std::exp(x); }

  [[nodiscard]] double keep(double duration_s) const noexcept {
    return recovery_per_s_ > 0.0 ? std::exp(-recovery_per_s_ * duration_s) : 1.0;
  }
  [[nodiscard]] double recover(double duration_s, double c) const noexcept {
    return recovery_per_s_ > 0.0 ? 1.0 - (1.0 - c) * std::exp(-recovery_per_s_ * duration_s) : c;
  }

  double recovery_per_s_ = 0.0;
};

}  // namespace ergopop::studies
