// BivariateNormal and CorrelatedNormals: the Cholesky factor reproduces the matrix (L·Lᵀ = R), sample
// correlations lie within their standard error (1 − ρ²)/√n of the target, and inconsistent matrices
// are rejected.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "distributions/bivariate_normal.hpp"
#include "distributions/correlated_normals.hpp"

namespace ergopop::distributions {
namespace {

struct PairMoments {
  double mean_x, mean_y, sd_x, sd_y, correlation;
};

template <class Draw>
PairMoments pair_moments(int count, Draw draw) {
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int i = 0; i < count; ++i) {
    const auto [x, y] = draw(i);
    sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
  }
  const double n = count;
  const double vx = sxx / n - (sx / n) * (sx / n), vy = syy / n - (sy / n) * (sy / n);
  return {sx / n, sy / n, std::sqrt(vx), std::sqrt(vy), (sxy / n - sx * sy / (n * n)) / std::sqrt(vx * vy)};
}

TEST(BivariateNormal, SampleMomentsAndCorrelation) {
  // Stature (m) and mass (kg) shaped like a male population; ρ = 0.5 is test data, not a source's.
  const BivariateNormal law(1.759, 0.0686, 78.9, 13.6, 0.5);
  constexpr int kCount = 1'000'000;
  const PairMoments m = pair_moments(kCount, [&](int i) {
    WorkerStream stream(11, static_cast<std::uint64_t>(i), 1);
    const BivariateSample s = law.sample(stream);
    return std::pair{s.x, s.y};
  });
  const double root_n = std::sqrt(static_cast<double>(kCount));
  EXPECT_NEAR(m.mean_x, 1.759, 5.0 * 0.0686 / root_n);
  EXPECT_NEAR(m.mean_y, 78.9, 5.0 * 13.6 / root_n);
  EXPECT_NEAR(m.sd_x, 0.0686, 5.0 * 0.0686 / std::sqrt(2.0 * kCount));
  EXPECT_NEAR(m.sd_y, 13.6, 5.0 * 13.6 / std::sqrt(2.0 * kCount));
  EXPECT_NEAR(m.correlation, 0.5, 5.0 * (1.0 - 0.25) / root_n);
}

TEST(BivariateNormal, FromScoresIsTheCholeskyMap) {
  // Hand calculation: z = (1, 2), ρ = 0.6 → y-score 0.6·1 + 0.8·2 = 2.2.
  const BivariateNormal law(10.0, 2.0, 0.0, 3.0, 0.6);
  const BivariateSample s = law.from_scores(1.0, 2.0);
  EXPECT_DOUBLE_EQ(s.x, 12.0);
  EXPECT_NEAR(s.y, 6.6, 1e-14);
}

TEST(BivariateNormal, RejectsInvalidParameters) {
  EXPECT_THROW(BivariateNormal(0, 1, 0, 1, 1.2), std::invalid_argument);
  EXPECT_THROW(BivariateNormal(0, -1, 0, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(BivariateNormal(0, 1, NAN, 1, 0.0), std::invalid_argument);
}

Eigen::MatrixXd three_by_three(double r01, double r02, double r12) {
  Eigen::MatrixXd r(3, 3);
  r << 1.0, r01, r02, r01, 1.0, r12, r02, r12, 1.0;
  return r;
}

TEST(CorrelatedNormals, FactorReproducesTheMatrix) {
  const Eigen::MatrixXd r = three_by_three(0.6, 0.3, 0.5);
  const CorrelatedNormals scores(r);
  Eigen::MatrixXd lower = Eigen::MatrixXd::Zero(3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j <= i; ++j) lower(i, j) = scores.cholesky_factor()[static_cast<std::size_t>(i * 3 + j)];
  EXPECT_LT((lower * lower.transpose() - r).cwiseAbs().maxCoeff(), 1e-15);
  // Upper triangle stays zero.
  EXPECT_EQ(scores.cholesky_factor()[1], 0.0);
}

TEST(CorrelatedNormals, SampleCorrelationsMatch) {
  const CorrelatedNormals scores(three_by_three(0.6, -0.3, 0.5));
  constexpr int kCount = 400'000;
  std::vector<double> z(3 * kCount);
  for (int i = 0; i < kCount; ++i) {
    WorkerStream stream(13, static_cast<std::uint64_t>(i), 4);
    scores.sample(stream, std::span<double>(z.data() + 3 * i, 3));
  }
  const auto moments = [&](int a, int b) {
    return pair_moments(kCount, [&](int i) { return std::pair{z[3 * i + a], z[3 * i + b]}; });
  };
  const double root_n = std::sqrt(static_cast<double>(kCount));
  EXPECT_NEAR(moments(0, 1).correlation, 0.6, 5.0 * (1 - 0.36) / root_n);
  EXPECT_NEAR(moments(0, 2).correlation, -0.3, 5.0 * (1 - 0.09) / root_n);
  EXPECT_NEAR(moments(1, 2).correlation, 0.5, 5.0 * (1 - 0.25) / root_n);
  EXPECT_NEAR(moments(1, 2).sd_x, 1.0, 5.0 / std::sqrt(2.0 * kCount));
  EXPECT_NEAR(moments(0, 2).mean_y, 0.0, 5.0 / root_n);
}

TEST(CorrelatedNormals, IndependentScoresAreThePlainNormalDraws) {
  const CorrelatedNormals scores(4);
  WorkerStream a(1, 1, 1), b(1, 1, 1);
  double out[4];
  scores.sample(a, out);
  for (double z : out) EXPECT_EQ(z, inverse_normal_cdf(b.uniform01()));
}

TEST(CorrelatedNormals, RejectsInconsistentMatrices) {
  // Pairwise plausible but jointly impossible: corr(0,1) = corr(1,2) = 0.9 forces corr(0,2) > 0.62.
  try {
    CorrelatedNormals{three_by_three(0.9, -0.9, 0.9)};
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    // Its leading 2x2 block (ρ = 0.9) is positive definite; the whole matrix is not
    // (det = 1 + 2·0.9·(−0.9)·0.9 − 3·0.81 = −2.89), so the third pivot fails.
    EXPECT_NE(std::string(error.what()).find("not positive definite (Cholesky pivot 3 "), std::string::npos)
        << error.what();
  }
  Eigen::MatrixXd asymmetric = three_by_three(0.1, 0.2, 0.3);
  asymmetric(0, 1) = 0.15;
  EXPECT_THROW(CorrelatedNormals{asymmetric}, std::invalid_argument);
  Eigen::MatrixXd bad_diagonal = three_by_three(0.1, 0.2, 0.3);
  bad_diagonal(2, 2) = 1.1;
  EXPECT_THROW(CorrelatedNormals{bad_diagonal}, std::invalid_argument);
  EXPECT_THROW(CorrelatedNormals{three_by_three(1.5, 0.0, 0.0)}, std::invalid_argument);
  EXPECT_THROW(CorrelatedNormals{Eigen::MatrixXd(2, 3)}, std::invalid_argument);
  EXPECT_THROW(CorrelatedNormals{0}, std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::distributions
