#include "distributions/inverse_normal_cdf_lanes.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "distributions/inverse_normal_cdf.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ERGOPOP_NORMAL_AVX2 1
#include "distributions/natural_log_avx2.hpp"
#endif

namespace ergopop::distributions {

void inverse_normal_cdf_lanes_portable(std::span<const double> p, std::span<double> z) noexcept {
  for (std::size_t i = 0; i < p.size(); ++i) z[i] = inverse_normal_cdf(p[i]);
}

namespace {

#if defined(ERGOPOP_NORMAL_AVX2)
constexpr std::size_t kDoublesPerRegister = 4;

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

// The central branch for four values; bit l of the result is set where lane l is central.
__attribute__((target("avx2"))) unsigned central_avx2(const double* p, double* z) noexcept {
  const __m256d q = _mm256_sub_pd(_mm256_loadu_pd(p), _mm256_set1_pd(0.5));
  const __m256d r = _mm256_sub_pd(_mm256_set1_pd(as241::kCentralOffset), _mm256_mul_pd(q, q));
  _mm256_storeu_pd(z, _mm256_div_pd(_mm256_mul_pd(q, polynomial7(as241::a, r)), polynomial7(as241::b, r)));
  const __m256d magnitude = _mm256_andnot_pd(_mm256_set1_pd(-0.0), q);
  // Ordered comparison: NaN is not central.
  return static_cast<unsigned>(
      _mm256_movemask_pd(_mm256_cmp_pd(magnitude, _mm256_set1_pd(as241::kSplitCentral), _CMP_LE_OQ)));
}

// The intermediate tail for four values (none central); bit l of the result is set where lane l is
// done, i.e. lies in the intermediate tail (the others are left to the scalar function).
__attribute__((target("avx2"))) unsigned intermediate_tail_avx2(const double* p, double* z) noexcept {
  const __m256d pv = _mm256_loadu_pd(p);
  const __m256d lower_half =
      _mm256_cmp_pd(_mm256_sub_pd(pv, _mm256_set1_pd(0.5)), _mm256_setzero_pd(), _CMP_LT_OQ);
  const __m256d tail_p = _mm256_blendv_pd(_mm256_sub_pd(_mm256_set1_pd(1.0), pv), pv, lower_half);
  const __m256d r = _mm256_sqrt_pd(_mm256_sub_pd(_mm256_setzero_pd(), natural_log_avx2(tail_p)));
  const __m256d shifted = _mm256_sub_pd(r, _mm256_set1_pd(as241::kIntermediateOffset));
  const __m256d tail = _mm256_div_pd(polynomial7(as241::c, shifted), polynomial7(as241::d, shifted));
  _mm256_storeu_pd(z, _mm256_blendv_pd(tail, _mm256_xor_pd(tail, _mm256_set1_pd(-0.0)), lower_half));
  // Ordered comparison: NaN fails it, as does the far tail.
  return natural_log_regular_lanes(tail_p) & static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(
                                                 r, _mm256_set1_pd(as241::kSplitTail), _CMP_LE_OQ)));
}

// Values per pass: the tail indices of one pass live on the stack.
constexpr std::size_t kChunk = 64;
// A central probability that pads a last, partial group of tail values (its result is discarded).
constexpr double kPadding = 0.01;

__attribute__((target("avx2"))) void inverse_normal_cdf_avx2(std::span<const double> p,
                                                             std::span<double> z) noexcept {
  for (std::size_t chunk = 0; chunk < p.size(); chunk += kChunk) {
    const std::size_t end = std::min(p.size(), chunk + kChunk);
    std::array<std::size_t, kChunk> tail_index;
    std::size_t tails = 0;
    std::size_t i = chunk;
    for (; i + kDoublesPerRegister <= end; i += kDoublesPerRegister) {
      const unsigned central = central_avx2(&p[i], &z[i]);
      for (std::size_t l = 0; l < kDoublesPerRegister; ++l) {
        tail_index[tails] = i + l;
        tails += (central >> l & 1U) ^ 1U;
      }
    }
    for (; i < end; ++i) z[i] = inverse_normal_cdf(p[i]);  // fewer than four left
    for (std::size_t t = 0; t < tails; t += kDoublesPerRegister) {
      const std::size_t lanes = std::min(kDoublesPerRegister, tails - t);
      std::array<double, kDoublesPerRegister> group_p;
      group_p.fill(kPadding);
      for (std::size_t l = 0; l < lanes; ++l) group_p[l] = p[tail_index[t + l]];
      std::array<double, kDoublesPerRegister> group_z;
      const unsigned done = intermediate_tail_avx2(group_p.data(), group_z.data());
      for (std::size_t l = 0; l < lanes; ++l) {
        const std::size_t k = tail_index[t + l];
        z[k] = (done >> l & 1U) != 0 ? group_z[l] : inverse_normal_cdf(p[k]);
      }
    }
  }
}
#endif

using LanesFunction = void (*)(std::span<const double>, std::span<double>) noexcept;

LanesFunction select_implementation() noexcept {
#if defined(ERGOPOP_NORMAL_AVX2)
  if (__builtin_cpu_supports("avx2")) return inverse_normal_cdf_avx2;
#endif
  return inverse_normal_cdf_lanes_portable;
}

}  // namespace

void inverse_normal_cdf_lanes(std::span<const double> p, std::span<double> z) noexcept {
  static const LanesFunction implementation = select_implementation();
  implementation(p, z);
}

}  // namespace ergopop::distributions
