// The window's pseudorange variance factor (covariance.pseudorange_variance_factor) on hand-made windows whose
// answer is known: the inverse on the factor's pattern and the rows' leverages against a dense inverse, and the
// factor of studentized residuals drawn at a known scale.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <random>

#include "estimator/window_information.h"
#include "estimator/window_variance_factor.h"

namespace rfgo::estimator::internal {
namespace {

constexpr int kBlockSize = 3;

/// A banded window: `blocks` blocks of 3 columns, each row touching two neighbouring blocks (as a keyframe's
/// factors touch it and the next), plus a weak prior on every column so that it is well determined. Every row is a
/// pseudorange row (a metre response), with no residual yet.
WindowInformation bandedWindow(int blocks, int rows_per_pair, std::mt19937* random) {
  std::normal_distribution<double> normal(0.0, 1.0);
  WindowInformation window;
  window.columns = blocks * kBlockSize;
  window.first_requested_column = window.columns - 9;
  window.information = RowMajorMatrix::Zero(window.columns, window.columns);
  for (int b = 0; b < blocks; ++b) {
    const Column block{b * kBlockSize, kBlockSize};
    window.touched.push_back({block, block});
    if (b > 0) window.touched.push_back({block, Column{(b - 1) * kBlockSize, kBlockSize}});
    for (int c = 0; c < kBlockSize; ++c) window.information(block.first + c, block.first + c) += 0.1;
  }
  for (int b = 1; b < blocks; ++b) {
    for (int r = 0; r < rows_per_pair; ++r) {
      ClusteredRow row;
      row.cluster = r;
      row.metre_response = 1.0;
      for (int column = (b - 1) * kBlockSize; column < (b + 1) * kBlockSize; ++column) {
        row.jacobian.emplace_back(column, normal(*random));
      }
      for (const auto& [i, value_i] : row.jacobian) {
        for (const auto& [j, value_j] : row.jacobian) {
          if (j <= i) window.information(i, j) += value_i * value_j;
        }
      }
      window.clustered_rows.push_back(std::move(row));
    }
  }
  return window;
}

/// The full symmetric information of a window (its lower block triangle mirrored).
Eigen::MatrixXd symmetricInformation(const WindowInformation& window) {
  Eigen::MatrixXd full = window.information;
  for (int i = 0; i < window.columns; ++i) {
    for (int j = i + 1; j < window.columns; ++j) full(i, j) = full(j, i);
  }
  return full;
}

/// A banded window (bandedWindow) drawn from `seed` and its Jacobi-scaled factor.
struct FactoredWindow {
  FactoredWindow(int blocks, int rows_per_pair, unsigned seed)
      : random(seed), window(bandedWindow(blocks, rows_per_pair, &random)) {
    factored = factorScaled(window, 1e-12, &factor, &scale);
  }
  std::mt19937 random;
  WindowInformation window;
  Factor factor;
  Eigen::VectorXd scale;
  bool factored = false;
};

TEST(WindowVarianceFactor, InverseOnTheFactorPatternMatchesTheDenseInverse) {
  FactoredWindow w(12, 4, 3);
  ASSERT_TRUE(w.factored);
  WindowInformation& window = w.window;
  const Eigen::MatrixXd scaled = w.scale.asDiagonal() * symmetricInformation(window) * w.scale.asDiagonal();
  const Eigen::MatrixXd dense_inverse = scaled.inverse();
  const InverseOnFactorPattern pattern_inverse(w.factor);
  int compared = 0;
  for (int i = 0; i < window.columns; ++i) {
    for (int j = 0; j < window.columns; ++j) {
      if (std::abs(i / kBlockSize - j / kBlockSize) > 1) continue;  // the band: on the factor's pattern
      EXPECT_NEAR(pattern_inverse.at(i, j), dense_inverse(i, j), 1e-9 * dense_inverse.diagonal().maxCoeff())
          << i << ", " << j;
      ++compared;
    }
  }
  EXPECT_GT(compared, 300);
}

TEST(WindowVarianceFactor, LeveragesAreTheHatMatrixDiagonal) {
  FactoredWindow w(10, 5, 5);
  ASSERT_TRUE(w.factored);
  WindowInformation& window = w.window;
  const Eigen::MatrixXd inverse = symmetricInformation(window).inverse();
  const std::vector<double> leverages = clusteredRowLeverages(window, w.factor, w.scale);
  ASSERT_EQ(leverages.size(), window.clustered_rows.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < leverages.size(); ++k) {
    Eigen::VectorXd row = Eigen::VectorXd::Zero(window.columns);
    for (const auto& [column, value] : window.clustered_rows[k].jacobian) row(column) = value;
    EXPECT_NEAR(leverages[k], row.dot(inverse * row), 1e-9) << "row " << k;
    EXPECT_GT(leverages[k], 0.0);
    EXPECT_LT(leverages[k], 1.0);
    sum += leverages[k];
  }
  // The rows hold nearly all the information (the prior is weak): their leverages sum to nearly the columns.
  EXPECT_GT(sum, 0.9 * window.columns);
  EXPECT_LT(sum, window.columns);
}

/// Gives every row a residual of `sigma` times a standard normal draw times sqrt(1 - h_k), the spread a fitted
/// residual has when its measurement's error has the standard deviation `sigma` (in model sigmas); every
/// `outlier_every`-th row (0: none) instead gets 50 sigmas.
void drawResiduals(double sigma, int outlier_every, FactoredWindow* w) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::vector<double> leverages = clusteredRowLeverages(w->window, w->factor, w->scale);
  for (std::size_t k = 0; k < leverages.size(); ++k) {
    const bool outlier = outlier_every > 0 && k % static_cast<std::size_t>(outlier_every) == 0;
    w->window.clustered_rows[k].model_residual =
        outlier ? 50.0 : sigma * normal(w->random) * std::sqrt(1.0 - leverages[k]);
  }
}

TEST(WindowVarianceFactor, IsTheSquaredScaleOfResidualsWiderThanTheModelAndOneOtherwise) {
  // 1592 rows on 600 columns: leverages about 0.38, so a factor that left out the studentization would be 0.62 x.
  FactoredWindow w(200, 8, 7);
  ASSERT_TRUE(w.factored);
  WindowInformation& window = w.window;
  for (const double sigma : {1.5, 2.0, 3.0}) {
    drawResiduals(sigma, 0, &w);
    const double factor_estimate = pseudorangeVarianceFactor(window, w.factor, w.scale);
    EXPECT_NEAR(factor_estimate, sigma * sigma, 0.12 * sigma * sigma) << "sigma " << sigma;
  }
  drawResiduals(0.6, 0, &w);  // smaller than the model: left as the model says
  EXPECT_EQ(pseudorangeVarianceFactor(window, w.factor, w.scale), 1.0);
  // A tenth of the rows 50 sigmas off moves the median to the inliers' quantile q with 0.9 (2 Phi(q) - 1) = 0.5,
  // q = 0.765 sigma: (1.4826 x 0.765)^2 = 1.29 x.
  drawResiduals(2.0, 10, &w);
  const double with_outliers = pseudorangeVarianceFactor(window, w.factor, w.scale);
  EXPECT_GT(with_outliers, 4.0 * 1.1);
  EXPECT_LT(with_outliers, 4.0 * 1.5);
}

TEST(WindowVarianceFactor, RowsOtherThanPseudorangesAndUnevaluatedOnesAreLeftOut) {
  FactoredWindow w(20, 30, 11);
  ASSERT_TRUE(w.factored);
  WindowInformation& window = w.window;
  drawResiduals(2.0, 0, &w);
  const double pseudoranges_only = pseudorangeVarianceFactor(window, w.factor, w.scale);
  for (std::size_t k = 0; k < window.clustered_rows.size(); k += 2) {
    window.clustered_rows[k].metre_response = 0.0;  // a Doppler row: its residual is not a pseudorange's
    window.clustered_rows[k].model_residual = 100.0;
  }
  for (std::size_t k = 1; k < window.clustered_rows.size(); k += 4) {
    window.clustered_rows[k].model_residual = std::numeric_limits<double>::quiet_NaN();  // not evaluated
  }
  const std::vector<double> leverages = clusteredRowLeverages(window, w.factor, w.scale);
  EXPECT_TRUE(std::isnan(leverages[0]));  // no leverage for a row that is not a pseudorange's
  EXPECT_GT(leverages[1], 0.0);
  const double half = pseudorangeVarianceFactor(window, w.factor, w.scale);
  EXPECT_GT(half, 0.8 * pseudoranges_only);
  EXPECT_LT(half, 1.2 * pseudoranges_only);
  for (ClusteredRow& row : window.clustered_rows) row.metre_response = 0.0;
  EXPECT_EQ(pseudorangeVarianceFactor(window, w.factor, w.scale), 1.0);  // no pseudorange: as the model says
}

}  // namespace
}  // namespace rfgo::estimator::internal
