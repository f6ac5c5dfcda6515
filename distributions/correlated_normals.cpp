#include "distributions/correlated_normals.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "distributions/inverse_normal_cdf.hpp"

namespace ergopop::distributions {
namespace {
constexpr double kSymmetryTolerance = 1e-12;

std::string entry(Eigen::Index row, Eigen::Index column) {
  std::string text = std::to_string(row + 1);
  text.append(", ").append(std::to_string(column + 1));
  return "(" + text + ")";
}
}  // namespace

CorrelatedNormals::CorrelatedNormals(std::size_t dimension)
    : dimension_(dimension), factor_(dimension * dimension, 0.0) {
  if (dimension == 0) throw std::invalid_argument("correlated normal scores: expected a dimension >= 1");
  for (std::size_t i = 0; i < dimension; ++i) factor_[i * dimension + i] = 1.0;
}

CorrelatedNormals::CorrelatedNormals(const Eigen::MatrixXd& correlation)
    : dimension_(static_cast<std::size_t>(correlation.rows())) {
  const std::string where = "correlation matrix: ";
  if (correlation.rows() == 0 || correlation.rows() != correlation.cols()) {
    throw std::invalid_argument(where + "expected a non-empty square matrix, got " +
                                std::to_string(correlation.rows()) + "x" +
                                std::to_string(correlation.cols()));
  }
  for (Eigen::Index i = 0; i < correlation.rows(); ++i) {
    for (Eigen::Index j = 0; j < correlation.cols(); ++j) {
      const double value = correlation(i, j);
      if (!std::isfinite(value))
        throw std::invalid_argument(where + "entry " + entry(i, j) + " is not finite");
      if (i == j && value != 1.0) {
        throw std::invalid_argument(where + "diagonal entry " + entry(i, j) + " is " + std::to_string(value) +
                                    ", expected 1");
      }
      if (value < -1.0 || value > 1.0) {
        throw std::invalid_argument(where + "entry " + entry(i, j) + " is " + std::to_string(value) +
                                    ", expected a correlation in [-1, 1]");
      }
      if (std::fabs(value - correlation(j, i)) > kSymmetryTolerance) {
        throw std::invalid_argument(where + "not symmetric: entry " + entry(i, j) + " differs from " +
                                    entry(j, i));
      }
    }
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(correlation);
  const Eigen::MatrixXd lower = llt.matrixL();
  if (llt.info() != Eigen::Success || !(lower.diagonal().array() > 0.0).all()) {
    // Eigen does not say which pivot failed: it is the order of the smallest leading block that is
    // not positive definite.
    Eigen::Index pivot = 1;
    while (pivot < correlation.rows() &&
           Eigen::LLT<Eigen::MatrixXd>(correlation.topLeftCorner(pivot, pivot)).info() == Eigen::Success)
      ++pivot;
    throw std::invalid_argument(where + "not positive definite (Cholesky pivot " + std::to_string(pivot) +
                                " is not > 0); check that the correlations are mutually consistent");
  }
  factor_.assign(dimension_ * dimension_, 0.0);
  for (std::size_t i = 0; i < dimension_; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      factor_[i * dimension_ + j] = lower(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    }
  }
}

void CorrelatedNormals::correlate(std::span<double> scores) const noexcept {
  // Bottom row first: row i of L·w uses w_0..w_i only, so each w_i is overwritten after its last use.
  for (std::size_t row = dimension_; row-- > 0;) {
    const double* factor_row = factor_.data() + row * dimension_;
    double sum = 0.0;
    for (std::size_t column = 0; column <= row; ++column) sum += factor_row[column] * scores[column];
    scores[row] = sum;
  }
}

void CorrelatedNormals::sample(WorkerStream& stream, std::span<double> out) const noexcept {
  for (std::size_t i = 0; i < dimension_; ++i) out[i] = inverse_normal_cdf(stream.uniform01());
  correlate(out);
}

}  // namespace ergopop::distributions
