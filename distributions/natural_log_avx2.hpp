#pragma once
// natural_log (distributions/natural_log.hpp) of four doubles in an AVX2 register, step for step
// the scalar evaluation (products and sums, never fused), for the x86-64 vector routes. Lanes that
// are not regular (natural_log_terms::is_regular) come out unspecified: callers redo them in scalar.
#include <immintrin.h>

#include "distributions/natural_log.hpp"

namespace ergopop::distributions {

// c0 + c1·x, a product then a sum (one Estrin pair).
__attribute__((target("avx2"))) inline __m256d linear_avx2(double c0, double c1, __m256d x) noexcept {
  return _mm256_add_pd(_mm256_set1_pd(c0), _mm256_mul_pd(_mm256_set1_pd(c1), x));
}

__attribute__((target("avx2"))) inline __m256d natural_log_avx2(__m256d x) noexcept {
  using namespace natural_log_terms;
  const __m256i bits = _mm256_castpd_si256(x);
  const __m256i mantissa = _mm256_and_si256(bits, _mm256_set1_epi64x(static_cast<long long>(kMantissaMask)));
  __m256d m = _mm256_castsi256_pd(_mm256_or_si256(mantissa, _mm256_set1_epi64x(kExponentOfOne)));
  // The biased exponent as a double, exactly: its bits under the exponent of 2^52, minus 2^52.
  constexpr long long kTwoTo52Bits = 0x4330000000000000LL;
  const __m256d two_to_52 = _mm256_castsi256_pd(_mm256_set1_epi64x(kTwoTo52Bits));
  const __m256i exponent = _mm256_srli_epi64(bits, kMantissaBits);
  __m256d k = _mm256_sub_pd(
      _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(exponent, _mm256_set1_epi64x(kTwoTo52Bits))),
                    two_to_52),
      _mm256_set1_pd(kExponentBias));
  const __m256d above = _mm256_cmp_pd(m, _mm256_set1_pd(kSqrt2), _CMP_GE_OQ);
  m = _mm256_blendv_pd(m, _mm256_mul_pd(m, _mm256_set1_pd(0.5)), above);
  k = _mm256_add_pd(k, _mm256_and_pd(above, _mm256_set1_pd(1.0)));
  const __m256d f = _mm256_sub_pd(m, _mm256_set1_pd(1.0));
  const __m256d s = _mm256_div_pd(f, _mm256_add_pd(_mm256_set1_pd(2.0), f));
  const __m256d z = _mm256_mul_pd(s, s);
  const __m256d z2 = _mm256_mul_pd(z, z);
  const __m256d z4 = _mm256_mul_pd(z2, z2);
  const __m256d low = _mm256_add_pd(linear_avx2(kSeries[0], kSeries[1], z),
                                    _mm256_mul_pd(linear_avx2(kSeries[2], kSeries[3], z), z2));
  const __m256d high = _mm256_add_pd(linear_avx2(kSeries[4], kSeries[5], z),
                                     _mm256_mul_pd(linear_avx2(kSeries[6], kSeries[7], z), z2));
  const __m256d series = _mm256_add_pd(_mm256_add_pd(low, _mm256_mul_pd(high, z4)),
                                       _mm256_mul_pd(_mm256_set1_pd(kSeries[8]), _mm256_mul_pd(z4, z4)));
  const __m256d r = _mm256_mul_pd(series, z);
  const __m256d correction =
      _mm256_sub_pd(_mm256_mul_pd(s, _mm256_sub_pd(f, r)), _mm256_mul_pd(k, _mm256_set1_pd(kLn2Low)));
  return _mm256_add_pd(_mm256_mul_pd(k, _mm256_set1_pd(kLn2High)), _mm256_sub_pd(f, correction));
}

// Bit l set where lane l of x is regular.
__attribute__((target("avx2"))) inline unsigned natural_log_regular_lanes(__m256d x) noexcept {
  const __m256d low = _mm256_cmp_pd(x, _mm256_set1_pd(std::numeric_limits<double>::min()), _CMP_GE_OQ);
  const __m256d high = _mm256_cmp_pd(x, _mm256_set1_pd(std::numeric_limits<double>::max()), _CMP_LE_OQ);
  return static_cast<unsigned>(_mm256_movemask_pd(_mm256_and_pd(low, high)));
}

}  // namespace ergopop::distributions
