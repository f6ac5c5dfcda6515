#include "models/strength_moments.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ergopop::models {

namespace {

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }
double normal_pdf(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi); }

}  // namespace

StrengthMoments clamped_strength_moments(const StrengthEstimate& estimate) {
  const double mu = estimate.mean_nm;
  const double sigma = estimate.sd_nm;
  const double b = estimate.cap_nm;
  if (!(sigma > 0.0)) return {std::isnan(sigma) ? sigma : strength_at_percentile(estimate, 0.0), 0.0};
  const double alpha = -mu / sigma;
  const double cdf_a = normal_cdf(alpha);
  const double pdf_a = normal_pdf(alpha);
  // An infinite cap: β = +∞, Φ(β) = 1, φ(β) = β·φ(β) = 0, and the b terms vanish.
  const bool capped = std::isfinite(b);
  const double beta = capped ? (b - mu) / sigma : 0.0;
  const double cdf_b = capped ? normal_cdf(beta) : 1.0;
  const double pdf_b = capped ? normal_pdf(beta) : 0.0;
  const double above = capped ? b * (1.0 - cdf_b) : 0.0;
  const double above2 = capped ? b * b * (1.0 - cdf_b) : 0.0;
  const double inside = cdf_b - cdf_a;
  const double mean = above + mu * inside + sigma * (pdf_a - pdf_b);
  const double second = above2 + mu * mu * inside + 2.0 * mu * sigma * (pdf_a - pdf_b) +
                        sigma * sigma * (inside + alpha * pdf_a - (capped ? beta * pdf_b : 0.0));
  return {mean, std::sqrt(std::max(0.0, second - mean * mean))};
}

}  // namespace ergopop::models
