#pragma once
// Mean and SD of the strength workers actually get: the normal law N(mean, SD) of a StrengthEstimate
// clamped to [0, cap] as models::strength_at_percentile clamps it (a worker below 0 holds nothing, one above
// the cap has the cap). Percentiles of the clamped law are those of the normal law clamped, so mean, SD and
// percentiles printed together describe one quantity.
//
// With X ~ N(μ, σ), a = 0, b = cap, α = (a − μ)/σ, β = (b − μ)/σ, Φ and φ the standard normal CDF and
// density, Y = min(b, max(a, X)):
//   E[Y]  = a·Φ(α) + b·(1 − Φ(β)) + μ·(Φ(β) − Φ(α)) + σ·(φ(α) − φ(β))
//   E[Y²] = a²·Φ(α) + b²·(1 − Φ(β)) + μ²·(Φ(β) − Φ(α)) + 2μσ·(φ(α) − φ(β))
//           + σ²·(Φ(β) − Φ(α) + α·φ(α) − β·φ(β))
// (the moments of a doubly censored normal; each term is the integral of y or y² over one piece).
#include "models/joint_strength.hpp"

namespace ergopop::models {

struct StrengthMoments {
  double mean_nm = 0.0;
  double sd_nm = 0.0;
};

// σ = 0 gives the clamped point value with SD 0. NaN in, NaN out.
StrengthMoments clamped_strength_moments(const StrengthEstimate& estimate);

}  // namespace ergopop::models
