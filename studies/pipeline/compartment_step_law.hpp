#pragma once
// The three-compartment model's step law for the cycle kernel of a task of phases
// (studies/pipeline/phase_kernel.hpp), under "three_compartment" and "three_compartment_r"
// (models/three_compartment_model.hpp): its ideal-gain reduction, in which a step of constant relative load
// f and length Δt maps the capacity affinely,
//     c' = g·c + (1 − g)·c*,   g = exp(−R_eff·Δt),   c* = 1 − F·f/R_eff,
// R_eff = R in work and R·r in rest (r = 1 for the original 3CC). F, R, r are the joint's region's
// (models/three_compartment_parameters.hpp), so g is the same for every worker and precomputed per step.
// The reduction, why a step's end is the only place the cycle pass needs to test, its validity against the
// full model and its error: docs/phase_kernel.md.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "studies/pipeline/phase_task_model.hpp"

namespace ergopop::studies {

class CompartmentStepLaw {
 public:
  struct Worker {};  // workers differ by f alone
  static constexpr bool kOffset = true;
  static constexpr double kFastReach = std::numeric_limits<double>::infinity();  // one arithmetic only
  // u = Π exp(R·Δt) is worker-independent; past this the run is closed and a new one started, so that u
  // never overflows whatever the run's length.
  static constexpr double kLargestRunScale = 1e100;

  // A step's map. Work: growth = exp(R·Δt), lift = expm1(R·Δt), load_lift = lift·F/R, so that the run
  // state moves u ← u·growth, v ← v + u·(lift − load_lift·f). Rest: keep = exp(−R·r·Δt).
  struct Step {
    double growth = 1.0;
    double lift = 0.0;
    double load_lift = 0.0;
    double keep = 1.0;
  };
  // A probe t into a work step: exp(R·t) and expm1(R·t).
  struct ProbePoint {
    double into_s = 0.0;
    double growth = 1.0;
    double lift = 0.0;
  };

  // No joint: a law never called (the joint runs under Ma).
  CompartmentStepLaw() = default;
  // F, R, R·r (s⁻¹) over the joint's `segments` (PhaseTaskModel::segments(j)) of steps `dt_s` long.
  CompartmentStepLaw(double fatigue_per_s, double work_recovery_per_s, double rest_recovery_per_s,
                     const std::vector<CycleSegment>& segments, const std::vector<double>& dt_s);

  [[nodiscard]] bool defined() const noexcept { return !steps_.empty(); }

  [[nodiscard]] static Worker worker(double /*resistance_min*/) noexcept { return {}; }

  [[nodiscard]] double rest_keep(std::size_t step, double /*dt_s*/) const noexcept {
    return steps_[step].keep;
  }
  [[nodiscard]] double rest_keep_within(double into_s) const noexcept {
    return std::exp(-rest_recovery_per_s_ * into_s);
  }

  [[nodiscard]] const Step& work_step(std::size_t step, double /*dt_s*/) const noexcept {
    return steps_[step];
  }
  template <bool kExact>
  static double work(const Step& map, double f, const Worker& /*worker*/, double& u, double& v) noexcept {
    v += u * (map.lift - map.load_lift * f);
    u *= map.growth;
    return 0.0;
  }

  [[nodiscard]] ProbePoint probe_point(double into_s) const noexcept {
    return {into_s, std::exp(work_recovery_per_s_ * into_s), std::expm1(work_recovery_per_s_ * into_s)};
  }
  void probe(const ProbePoint& point, double f, const Worker& /*worker*/, double u, double v, double& up,
             double& vp) const noexcept {
    up = u * point.growth;
    // At the step's start nothing of it has acted (f may be ∞ there: lift·f would be 0·∞).
    vp = point.into_s > 0.0 ? v + u * (point.lift - point.lift * fatigue_per_recovery_ * f) : v;
  }

  [[nodiscard]] double rest(std::size_t step, double dt_s, double step_s, double c) const noexcept {
    const double keep = step_s == dt_s ? steps_[step].keep : std::exp(-rest_recovery_per_s_ * step_s);
    return keep * c + (1.0 - keep);
  }
  // The offset at which c reaches f: c falls from c > f through f toward c* < f, c(t) = c* + (c − c*)·e^{−R
  // t}.
  [[nodiscard]] double exhaustion(std::size_t step, double dt_s, double step_s, double f,
                                  const Worker& /*worker*/, double& c) const noexcept {
    if (c <= f) return 0.0;  // f = ∞ (S ≤ 0) included
    const double keep = step_s == dt_s ? steps_[step].keep : std::exp(-work_recovery_per_s_ * step_s);
    const double settles = 1.0 - fatigue_per_recovery_ * f;  // c*
    const double end = settles + (c - settles) * keep;
    if (end <= f) return std::min(step_s, std::log1p((c - f) / (f - settles)) / work_recovery_per_s_);
    c = end;
    return std::numeric_limits<double>::infinity();
  }

 private:
  double work_recovery_per_s_ = 0.0;   // R
  double rest_recovery_per_s_ = 0.0;   // R·r (R for the original 3CC)
  double fatigue_per_recovery_ = 0.0;  // F/R
  std::vector<Step> steps_;            // empty: not a 3CC joint
};

}  // namespace ergopop::studies
