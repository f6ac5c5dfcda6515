#pragma once
// Normal law N(mean, sd²) restricted to [lower, upper], sampled by inverse CDF on the truncated
// interval: x = μ + σ·Φ⁻¹(Φ(α) + u·(Φ(β) − Φ(α))), α = (lower − μ)/σ, β = (upper − μ)/σ. Exactly one
// uniform per draw, so the stream layout does not depend on the values drawn (rejection sampling
// would). Used e.g. for fatigue resistance m, which must stay > 0 (the paper's hip/back group,
// m = 1.9701 ± 1.1476 min, puts 4 % of an untruncated normal below zero).
//
// When the interval lies wholly above the mean (α > 0) the same map is applied to the mirrored
// interval, working with upper-tail probabilities Φ(−β), Φ(−α): small tail masses keep their
// relative precision instead of being differences of numbers close to 1.
#include <limits>

#include "distributions/inverse_normal_cdf.hpp"
#include "distributions/worker_stream.hpp"

namespace ergopop::distributions {

class TruncatedNormal {
 public:
  static constexpr double kUnbounded = std::numeric_limits<double>::infinity();

  // Throws std::invalid_argument unless mean is finite, sd > 0 and finite, lower < upper (either may
  // be ±kUnbounded), and the interval holds a probability mass Z = Φ(β) − Φ(α) > 1e-300.
  TruncatedNormal(double mean, double sd, double lower, double upper);

  [[nodiscard]] double mean() const noexcept { return mean_; }  // of the parent normal
  [[nodiscard]] double sd() const noexcept { return sd_; }      // of the parent normal
  [[nodiscard]] double lower() const noexcept { return lower_; }
  [[nodiscard]] double upper() const noexcept { return upper_; }
  // Z = Φ(β) − Φ(α), the parent's probability of [lower, upper].
  [[nodiscard]] double mass() const noexcept { return mass_; }

  // Inverse CDF of the truncated law at u in (0, 1); always within [lower, upper].
  [[nodiscard]] double quantile(double u) const noexcept {
    return value_of_deviate(inverse_normal_cdf(deviate_probability(u)));
  }
  [[nodiscard]] double sample(WorkerStream& stream) const noexcept { return quantile(stream.uniform01()); }

  // quantile(u) in two halves around the standard normal quantile, so that a batch can take Φ⁻¹ of
  // many values in one call (distributions/inverse_normal_cdf_lanes.hpp) and still give these bits:
  // quantile(u) = value_of_deviate(Φ⁻¹(deviate_probability(u))).
  [[nodiscard]] double deviate_probability(double u) const noexcept {
    return mirrored_ ? tail_start_ - u * mass_ : tail_start_ + u * mass_;
  }
  [[nodiscard]] double value_of_deviate(double z) const noexcept {
    const double x = mean_ + sd_ * (mirrored_ ? -z : z);
    return x < lower_ ? lower_ : (x > upper_ ? upper_ : x);
  }

 private:
  double mean_;
  double sd_;
  double lower_;
  double upper_;
  bool mirrored_;      // interval above the mean: work with upper-tail probabilities
  double tail_start_;  // Φ(α), or Φ(−α) when mirrored
  double mass_;        // Z
};

}  // namespace ergopop::distributions
