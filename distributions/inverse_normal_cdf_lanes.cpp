#include "distributions/inverse_normal_cdf_lanes.hpp"

#include <cmath>

#include "distributions/inverse_normal_cdf.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ERGOPOP_NORMAL_AVX2 1
#include "distributions/natural_log_avx2.hpp"
#endif

namespace ergopop::distributions {

void inverse_normal_cdf_lanes_portable(const DoubleLanes& p, DoubleLanes& z) noexcept {
  for (std::size_t l = 0; l < kPhiloxLanes; ++l) z[l] = inverse_normal_cdf(p[l]);
}

namespace {

#if defined(ERGOPOP_NORMAL_AVX2)
constexpr std::size_t kDoublesPerRegister = 4;
constexpr unsigned kAllLanes = 0b1111;

// as241::polynomial7 of four arguments: the same Estrin steps, a product then a sum each.
__attribute__((target("avx2"))) __m256d polynomial7(const double (&c)[8], __m256d x) noexcept {
  const __m256d x2 = _mm256_mul_pd(x, x);
  const __m256d x4 = _mm256_mul_pd(x2, x2);
  const __m256d low =
      _mm256_add_pd(linear_avx2(c[0], c[1], x), _mm256_mul_pd(linear_avx2(c[2], c[3], x), x2));
  const __m256d high =
      _mm256_add_pd(linear_avx2(c[4], c[5], x), _mm256_mul_pd(linear_avx2(c[6], c[7], x), x2));
  return _mm256_add_pd(low, _mm256_mul_pd(high, x4));
}

__attribute__((target("avx2"))) void inverse_normal_cdf_avx2(const DoubleLanes& p, DoubleLanes& z) noexcept {
  const __m256d half = _mm256_set1_pd(0.5);
  const __m256d zero = _mm256_setzero_pd();
  const __m256d sign = _mm256_set1_pd(-0.0);
  for (std::size_t first = 0; first < kPhiloxLanes; first += kDoublesPerRegister) {
    const __m256d pv = _mm256_loadu_pd(&p[first]);
    const __m256d q = _mm256_sub_pd(pv, half);
    // Central branch, in r = 0.180625 − q².
    const __m256d rc = _mm256_sub_pd(_mm256_set1_pd(as241::kCentralOffset), _mm256_mul_pd(q, q));
    const __m256d central =
        _mm256_div_pd(_mm256_mul_pd(q, polynomial7(as241::a, rc)), polynomial7(as241::b, rc));
    // Intermediate tail, in r = √(−ln min(p, 1 − p)) − 1.6, negated below the median.
    const __m256d lower_half = _mm256_cmp_pd(q, zero, _CMP_LT_OQ);
    const __m256d tail_p = _mm256_blendv_pd(_mm256_sub_pd(_mm256_set1_pd(1.0), pv), pv, lower_half);
    const __m256d rt = _mm256_sqrt_pd(_mm256_sub_pd(zero, natural_log_avx2(tail_p)));
    const __m256d rs = _mm256_sub_pd(rt, _mm256_set1_pd(as241::kIntermediateOffset));
    const __m256d tail = _mm256_div_pd(polynomial7(as241::c, rs), polynomial7(as241::d, rs));
    const __m256d signed_tail = _mm256_blendv_pd(tail, _mm256_xor_pd(tail, sign), lower_half);
    const __m256d is_central =
        _mm256_cmp_pd(_mm256_andnot_pd(sign, q), _mm256_set1_pd(as241::kSplitCentral), _CMP_LE_OQ);
    _mm256_storeu_pd(&z[first], _mm256_blendv_pd(signed_tail, central, is_central));
    // Ordered comparisons: NaN fails them all and goes to the scalar function, as does the far tail.
    const unsigned in_intermediate =
        natural_log_regular_lanes(tail_p) & static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(
                                                rt, _mm256_set1_pd(as241::kSplitTail), _CMP_LE_OQ)));
    const unsigned done = static_cast<unsigned>(_mm256_movemask_pd(is_central)) | in_intermediate;
    if (done == kAllLanes) continue;
    for (std::size_t l = 0; l < kDoublesPerRegister; ++l)
      if ((done & (1U << l)) == 0) z[first + l] = inverse_normal_cdf(p[first + l]);
  }
}
#endif

using LanesFunction = void (*)(const DoubleLanes&, DoubleLanes&) noexcept;

LanesFunction select_implementation() noexcept {
#if defined(ERGOPOP_NORMAL_AVX2)
  if (__builtin_cpu_supports("avx2")) return inverse_normal_cdf_avx2;
#endif
  return inverse_normal_cdf_lanes_portable;
}

}  // namespace

void inverse_normal_cdf_lanes(const DoubleLanes& p, DoubleLanes& z) noexcept {
  static const LanesFunction implementation = select_implementation();
  implementation(p, z);
}

}  // namespace ergopop::distributions
