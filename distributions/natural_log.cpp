#include "distributions/natural_log.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ERGOPOP_LOG_AVX2 1
#include "distributions/natural_log_avx2.hpp"
#endif

namespace ergopop::distributions {

namespace {

void natural_log_portable(const DoubleLanes& x, DoubleLanes& y) noexcept {
  for (std::size_t l = 0; l < kPhiloxLanes; ++l) y[l] = natural_log(x[l]);
}

#if defined(ERGOPOP_LOG_AVX2)
constexpr std::size_t kDoublesPerRegister = 4;
constexpr unsigned kAllLanes = 0b1111;

__attribute__((target("avx2"))) void natural_log_lanes_avx2(const DoubleLanes& x, DoubleLanes& y) noexcept {
  for (std::size_t first = 0; first < kPhiloxLanes; first += kDoublesPerRegister) {
    const __m256d v = _mm256_loadu_pd(&x[first]);
    _mm256_storeu_pd(&y[first], natural_log_avx2(v));
    const unsigned regular = natural_log_regular_lanes(v);
    if (regular == kAllLanes) continue;
    for (std::size_t l = 0; l < kDoublesPerRegister; ++l)
      if ((regular & (1U << l)) == 0) y[first + l] = natural_log(x[first + l]);
  }
}
#endif

using LanesFunction = void (*)(const DoubleLanes&, DoubleLanes&) noexcept;

LanesFunction select_implementation() noexcept {
#if defined(ERGOPOP_LOG_AVX2)
  if (__builtin_cpu_supports("avx2")) return natural_log_lanes_avx2;
#endif
  return natural_log_portable;
}

}  // namespace

void natural_log_lanes(const DoubleLanes& x, DoubleLanes& y) noexcept {
  static const LanesFunction implementation = select_implementation();
  implementation(x, y);
}

}  // namespace ergopop::distributions
