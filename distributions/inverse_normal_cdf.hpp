#pragma once
// Standard normal quantile Φ⁻¹(p) by Wichura's algorithm AS 241 (PPND16): M. J. Wichura, "Algorithm
// AS 241: The percentage points of the normal distribution", Applied Statistics 37(3):477-484, 1988.
// Three rational approximations of degree 7/7: one in r = 0.180625 - q² for |p - 1/2| ≤ 0.425, and
// two in r = sqrt(-ln min(p, 1-p)) (below and above r = 5). Wichura states a relative accuracy of
// about 1e-16; tests/distributions/inverse_normal_cdf_test.cpp holds it to Boost.Math's quantile.
//
// This is the project's one normal transform: a normal draw is Φ⁻¹ of one uniform, so every
// variate uses a fixed number of uniforms and the stream layout never depends on the values drawn.
// The central branch (85 % of draws) costs one division and no logarithm. The tails' logarithm is
// the project's own (distributions/natural_log.hpp), so the eight-lane version
// (distributions/inverse_normal_cdf_lanes.hpp) can reproduce it bit for bit.
#include <cmath>

#include "distributions/natural_log.hpp"

namespace ergopop::distributions {

namespace as241 {
// Coefficients of PPND16, Wichura (1988), as printed in the algorithm; a_i, b_i for the central
// region, c_i, d_i for the intermediate tail, e_i, f_i for the far tail (b_0 = d_0 = f_0 = 1).
inline constexpr double kSplitCentral = 0.425;
inline constexpr double kSplitTail = 5.0;
inline constexpr double kCentralOffset = 0.180625;  // 0.425²
inline constexpr double kIntermediateOffset = 1.6;

inline constexpr double a[8] = {3.3871328727963666080e0,  1.3314166789178437745e+2, 1.9715909503065514427e+3,
                                1.3731693765509461125e+4, 4.5921953931549871457e+4, 6.7265770927008700853e+4,
                                3.3430575583588128105e+4, 2.5090809287301226727e+3};
inline constexpr double b[8] = {1.0,
                                4.2313330701600911252e+1,
                                6.8718700749205790830e+2,
                                5.3941960214247511077e+3,
                                2.1213794301586595867e+4,
                                3.9307895800092710610e+4,
                                2.8729085735721942674e+4,
                                5.2264952788528545610e+3};
inline constexpr double c[8] = {1.42343711074968357734e0,  4.63033784615654529590e0,
                                5.76949722146069140550e0,  3.64784832476320460504e0,
                                1.27045825245236838258e0,  2.41780725177450611770e-1,
                                2.27238449892691845833e-2, 7.74545014278341407640e-4};
inline constexpr double d[8] = {1.0,
                                2.05319162663775882187e0,
                                1.67638483018380384940e0,
                                6.89767334985100004550e-1,
                                1.48103976427480074590e-1,
                                1.51986665636164571966e-2,
                                5.47593808499534494600e-4,
                                1.05075007164441684324e-9};
inline constexpr double e[8] = {6.65790464350110377720e0,  5.46378491116411436990e0,
                                1.78482653991729133580e0,  2.96560571828504891230e-1,
                                2.65321895265761230930e-2, 1.24266094738807843860e-3,
                                2.71155556874348757815e-5, 2.01033439929228813265e-7};
inline constexpr double f[8] = {1.0,
                                5.99832206555887937690e-1,
                                1.36929880922735805310e-1,
                                1.48753612908506148525e-2,
                                7.86869131145613259100e-4,
                                1.84631831751005468180e-5,
                                1.42151175831644588870e-7,
                                2.04426310338993978564e-15};

// p(x) = Σ coefficients[i]·xⁱ by Estrin's scheme, ((c0 + c1x) + (c2 + c3x)x²) + ((c4 + c5x) + (c6 +
// c7x)x²)x⁴: a dependency chain of three products and sums instead of Horner's seven, which is what bounds
// the eight-lane version's speed. With every coefficient positive and x ≥ 0 in each branch it is as well
// conditioned as Horner's rule (no cancellation).
inline double polynomial7(const double (&c)[8], double x) noexcept {
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const double low = (c[0] + c[1] * x) + (c[2] + c[3] * x) * x2;
  const double high = (c[4] + c[5] * x) + (c[6] + c[7] * x) * x2;
  return low + high * x4;
}
}  // namespace as241

// Φ⁻¹(p) for p in (0, 1). p ≤ 0 gives -∞ and p ≥ 1 gives +∞ (the uniforms of WorkerStream never
// reach either); NaN gives NaN.
inline double inverse_normal_cdf(double p) noexcept {
  const double q = p - 0.5;
  if (std::fabs(q) <= as241::kSplitCentral) {
    const double r = as241::kCentralOffset - q * q;
    return q * as241::polynomial7(as241::a, r) / as241::polynomial7(as241::b, r);
  }
  const double tail_p = q < 0.0 ? p : 1.0 - p;
  if (!(tail_p > 0.0)) return std::isnan(p) ? p : (q < 0.0 ? -HUGE_VAL : HUGE_VAL);
  double r = std::sqrt(-natural_log(tail_p));
  double z;
  if (r <= as241::kSplitTail) {
    r -= as241::kIntermediateOffset;
    z = as241::polynomial7(as241::c, r) / as241::polynomial7(as241::d, r);
  } else {
    r -= as241::kSplitTail;
    z = as241::polynomial7(as241::e, r) / as241::polynomial7(as241::f, r);
  }
  return q < 0.0 ? -z : z;
}

}  // namespace ergopop::distributions
