#pragma once
// The project's natural logarithm: one algorithm evaluated with the same IEEE operations in scalar
// code and in vector registers (distributions/natural_log_avx2.hpp), so that the batched population
// loop and the per-worker reference route give the same bits, which std::log (whose algorithm and
// vectorised variants differ between C libraries) cannot promise.
//
// For a positive normal x = 2^k·m with m in [√½, √2), f = m − 1 (exact), s = f / (2 + f):
//   ln m = 2·atanh(s) = 2s + s·R,  R = Σ_{j≥1} 2·s^{2j}/(2j + 1),
// and since 2s = f − s·f, ln m = f − s·(f − R). With s² ≤ (3 − 2√2)² < 0.0295 the series' terms up
// to j = 9 leave a truncation below 3e-17 relative. ln x = k·ln2_hi + (f − (s·(f − R) − k·ln2_lo)),
// ln 2 split so that k·ln2_hi is exact. Measured error below 0.95 ulp (5.5·10^4 arguments against
// 40-digit logarithms; tests/distributions/natural_log_test.cpp holds it within 1 ulp of std::log).
// Zero, subnormal, negative, infinite and NaN arguments go to std::log.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "distributions/philox_lanes.hpp"

namespace ergopop::distributions {

namespace natural_log_terms {
inline constexpr double kLn2High = 0.6931467056274414;     // ln 2 to 21 significant bits: k·it is exact
inline constexpr double kLn2Low = 4.7493250390316726e-07;  // ln 2 − kLn2High
inline constexpr double kSqrt2 = 1.4142135623730951;       // upper end of the reduced range
inline constexpr std::uint64_t kMantissaMask = (std::uint64_t{1} << 52) - 1;
inline constexpr std::uint64_t kExponentOfOne = std::uint64_t{1023} << 52;
inline constexpr int kMantissaBits = 52;
inline constexpr double kExponentBias = 1023.0;
// R's Horner coefficients 2/(2j + 1), j = 1 … 9.
inline constexpr double kSeries[9] = {2.0 / 3.0,  2.0 / 5.0,  2.0 / 7.0,  2.0 / 9.0, 2.0 / 11.0,
                                      2.0 / 13.0, 2.0 / 15.0, 2.0 / 17.0, 2.0 / 19.0};

// Whether x takes the reduced-range route (positive, normal, finite).
inline bool is_regular(double x) noexcept {
  return x >= std::numeric_limits<double>::min() && x <= std::numeric_limits<double>::max();
}
}  // namespace natural_log_terms

inline double natural_log(double x) noexcept {
  using namespace natural_log_terms;
  if (!is_regular(x)) return std::log(x);
  const auto bits = std::bit_cast<std::uint64_t>(x);
  double m = std::bit_cast<double>((bits & kMantissaMask) | kExponentOfOne);  // in [1, 2)
  double k = static_cast<double>(bits >> kMantissaBits) - kExponentBias;
  if (m >= kSqrt2) {
    m *= 0.5;
    k += 1.0;
  }
  const double f = m - 1.0;
  const double s = f / (2.0 + f);
  const double z = s * s;
  // R = z·Σ_j kSeries[j]·z^j by Estrin's scheme (a short dependency chain; all terms positive).
  const double z2 = z * z;
  const double z4 = z2 * z2;
  const double low = (kSeries[0] + kSeries[1] * z) + (kSeries[2] + kSeries[3] * z) * z2;
  const double high = (kSeries[4] + kSeries[5] * z) + (kSeries[6] + kSeries[7] * z) * z2;
  const double r = ((low + high * z4) + kSeries[8] * (z4 * z4)) * z;
  return k * kLn2High + (f - (s * (f - r) - k * kLn2Low));
}

// y[l] = natural_log(x[l]) for eight lanes, bit for bit, in vector registers where the CPU has AVX2.
void natural_log_lanes(const DoubleLanes& x, DoubleLanes& y) noexcept;

}  // namespace ergopop::distributions
