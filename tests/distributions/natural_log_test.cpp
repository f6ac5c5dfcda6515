// The project's logarithm against std::log (glibc's is correctly rounded in practice, < 1 ulp) and
// against exact identities, and its eight-lane route against the scalar one bit for bit.
#include "distributions/natural_log.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace ergopop::distributions {
namespace {

// Distance in units in the last place of the reference.
double ulps(double value, double reference) {
  const double ulp = std::nextafter(std::fabs(reference), HUGE_VAL) - std::fabs(reference);
  return std::fabs(value - reference) / ulp;
}

std::vector<double> probe_arguments() {
  std::vector<double> x;
  for (int i = 1; i <= 20000; ++i) {
    const double u = static_cast<double>(i) / 20000.0;
    x.push_back(0.5 + 1.5 * u);                  // around the reduced range and its ends
    x.push_back(std::exp(-700.0 + 1400.0 * u));  // the whole normal exponent range
    x.push_back(1.0 + (u - 0.5) * 1e-6);         // near 1, where ln x ≈ x − 1 must keep its digits
  }
  return x;
}

TEST(NaturalLog, WithinOneUlpOfStdLog) {
  double worst = 0.0;
  for (double x : probe_arguments()) {
    if (x == 1.0) continue;
    worst = std::max(worst, ulps(natural_log(x), std::log(x)));
  }
  EXPECT_LE(worst, 1.0);  // both within 1 ulp of the exact value: adjacent doubles at worst
}

TEST(NaturalLog, ExactValuesAndSpecialArguments) {
  EXPECT_EQ(natural_log(1.0), 0.0);
  EXPECT_EQ(natural_log(2.0), 0.6931471805599453);                            // ln 2 rounded to double
  EXPECT_NEAR(natural_log(std::ldexp(1.0, -30)), -20.79441541679836, 4e-15);  // −30 ln 2
  EXPECT_NEAR(natural_log(std::exp(1.0)), 1.0, 2.3e-16);
  EXPECT_EQ(natural_log(0.0), -HUGE_VAL);
  EXPECT_EQ(natural_log(HUGE_VAL), HUGE_VAL);
  EXPECT_TRUE(std::isnan(natural_log(-1.0)));
  EXPECT_TRUE(std::isnan(natural_log(std::numeric_limits<double>::quiet_NaN())));
  const double subnormal = std::numeric_limits<double>::denorm_min() * 3.0;
  EXPECT_EQ(natural_log(subnormal), std::log(subnormal));
}

TEST(NaturalLog, LanesEqualScalarBitForBit) {
  std::vector<double> x = probe_arguments();
  for (double special : {0.0, -0.0, -2.0, HUGE_VAL, std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                         std::numeric_limits<double>::max(), 1.4142135623730951, 1.414213562373095})
    x.push_back(special);
  while (x.size() % kPhiloxLanes != 0) x.push_back(0.3);
  for (std::size_t first = 0; first < x.size(); first += kPhiloxLanes) {
    DoubleLanes in;
    for (std::size_t l = 0; l < kPhiloxLanes; ++l) in[l] = x[first + l];
    DoubleLanes out;
    natural_log_lanes(in, out);
    for (std::size_t l = 0; l < kPhiloxLanes; ++l)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(out[l]), std::bit_cast<std::uint64_t>(natural_log(in[l])))
          << "x = " << in[l];
  }
}

}  // namespace
}  // namespace ergopop::distributions
