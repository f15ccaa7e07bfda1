// The window's pseudorange variance factor (covariance.pseudorange_variance_factor) on hand-made windows whose
// answer is known: the inverse on the factor's pattern and the rows' leverages against a dense inverse, and the
// factor of studentized residuals drawn at a known scale.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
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
/// pseudorange row (a metre response and a model residual, 0 until drawn). With `first_block_shared` every row also
/// touches the first block (a parameter shared by the window, ordered first), so the factor fills in completely.
WindowInformation bandedWindow(int blocks, int rows_per_pair, std::mt19937* random, bool first_block_shared = false) {
  std::normal_distribution<double> normal(0.0, 1.0);
  WindowInformation window;
  window.columns = blocks * kBlockSize;
  window.first_requested_column = window.columns - 9;
  window.information = RowMajorMatrix::Zero(window.columns, window.columns);
  for (int b = 0; b < blocks; ++b) {
    const Column block{b * kBlockSize, kBlockSize};
    window.touched.push_back({block, block});
    if (b > 0) window.touched.push_back({block, Column{(b - 1) * kBlockSize, kBlockSize}});
    if (first_block_shared && b > 1) window.touched.push_back({block, Column{0, kBlockSize}});
    for (int c = 0; c < kBlockSize; ++c) window.information(block.first + c, block.first + c) += 0.1;
  }
  for (int b = 1; b < blocks; ++b) {
    for (int r = 0; r < rows_per_pair; ++r) {
      ClusteredRow row;
      row.cluster = r;
      row.metre_response = 1.0;
      row.model_residual = 0.0;  // a pseudorange row; drawResiduals gives it a residual
      if (first_block_shared && b > 1) {
        for (int column = 0; column < kBlockSize; ++column) row.jacobian.emplace_back(column, 0.3 * normal(*random));
      }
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
  FactoredWindow(int blocks, int rows_per_pair, unsigned seed, bool first_block_shared = false)
      : random(seed), window(bandedWindow(blocks, rows_per_pair, &random, first_block_shared)) {
    factored = factorScaled(window, 1e-12, &factor, &scale);
  }
  std::mt19937 random;
  WindowInformation window;
  Factor factor;
  Eigen::VectorXd scale;
  bool factored = false;
};

/// Z = H_s^-1 from the pattern against the dense inverse, on the entries `on_pattern` selects; returns how many.
template <typename OnPattern>
int expectPatternInverseMatchesDense(const FactoredWindow& w, OnPattern on_pattern) {
  const Eigen::MatrixXd scaled = w.scale.asDiagonal() * symmetricInformation(w.window) * w.scale.asDiagonal();
  const Eigen::MatrixXd dense_inverse = scaled.inverse();
  const InverseOnFactorPattern pattern_inverse(w.factor);
  int compared = 0;
  for (int i = 0; i < w.window.columns; ++i) {
    for (int j = 0; j < w.window.columns; ++j) {
      if (!on_pattern(i / kBlockSize, j / kBlockSize)) continue;
      EXPECT_NEAR(pattern_inverse.at(i, j), dense_inverse(i, j), 1e-9 * dense_inverse.diagonal().maxCoeff())
          << i << ", " << j;
      ++compared;
    }
  }
  return compared;
}

TEST(WindowVarianceFactor, InverseOnTheFactorPatternMatchesTheDenseInverse) {
  const FactoredWindow banded(12, 4, 3);  // block tridiagonal: L has no fill
  ASSERT_TRUE(banded.factored);
  EXPECT_GT(expectPatternInverseMatchesDense(banded, [](int a, int b) { return std::abs(a - b) <= 1; }), 300);
  const FactoredWindow filled(12, 4, 5, true);  // the shared first block fills L in: every entry is on its pattern
  ASSERT_TRUE(filled.factored);
  EXPECT_EQ(expectPatternInverseMatchesDense(filled, [](int, int) { return true; }), 36 * 36);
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
  // 3192 rows on 1200 columns: leverages about 0.38, so a factor that left out the studentization would be 0.62 x;
  // the median's own scatter is about 4 % of F here.
  FactoredWindow w(400, 8, 7);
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

// Rows without a model residual (Dopplers, carrier phases) are not in the median: marking half of the rows so gives
// exactly the factor of the window without them. Pseudorange rows the loss rejects outright (zero weight, an empty
// robust-corrected Jacobian, leverage 0) are: their residuals widen the factor.
TEST(WindowVarianceFactor, OnlyPseudorangeRowsAndAllOfThemSetTheFactor) {
  FactoredWindow w(20, 30, 11);
  ASSERT_TRUE(w.factored);
  drawResiduals(2.0, 0, &w);
  WindowInformation marked = w.window, without = w.window;
  without.clustered_rows.clear();
  for (std::size_t k = 0; k < marked.clustered_rows.size(); ++k) {
    if (k % 2 == 0) {
      marked.clustered_rows[k].model_residual = std::numeric_limits<double>::quiet_NaN();  // e.g. a Doppler row
    } else {
      without.clustered_rows.push_back(marked.clustered_rows[k]);
    }
  }
  const std::vector<double> leverages = clusteredRowLeverages(marked, w.factor, w.scale);
  EXPECT_TRUE(std::isnan(leverages[0]));
  EXPECT_GT(leverages[1], 0.0);
  const double without_factor = pseudorangeVarianceFactor(without, w.factor, w.scale);
  EXPECT_DOUBLE_EQ(pseudorangeVarianceFactor(marked, w.factor, w.scale), without_factor);
  EXPECT_GT(without_factor, 4.0 * 0.8);
  EXPECT_LT(without_factor, 4.0 * 1.25);
  ClusteredRow rejected;  // the loss's weight 0: no Jacobian, a residual of 50 sigmas
  rejected.metre_response = 0.0;
  rejected.model_residual = 50.0;
  const std::size_t kept = without.clustered_rows.size();
  for (std::size_t k = 0; k < kept / 4; ++k) without.clustered_rows.push_back(rejected);
  EXPECT_EQ(clusteredRowLeverages(without, w.factor, w.scale).back(), 0.0);
  EXPECT_GT(pseudorangeVarianceFactor(without, w.factor, w.scale), 1.15 * without_factor);
  for (ClusteredRow& row : marked.clustered_rows) row.model_residual = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(pseudorangeVarianceFactor(marked, w.factor, w.scale), 1.0);  // no pseudorange: as the model says
}

// A row the fit follows wholly (leverage above 0.99: nothing else in the window measures its direction) has no
// residual scale, and its studentized residual |z| / sqrt(1 - h) would be noise over nearly nothing: it is left out.
// A window of only such rows (one row per pair of neighbouring blocks, its Jacobian ten times the banded window's,
// beside the weak prior) keeps F = 1, though its residuals of 0.05 model sigma would studentize to a median above
// 1 / 1.4826, which would set F above 1.
TEST(WindowVarianceFactor, RowsTheFitFollowsWhollyAreLeftOut) {
  std::mt19937 random(5);
  WindowInformation window = bandedWindow(20, 1, &random);
  for (ClusteredRow& row : window.clustered_rows) {
    for (auto& [column, value] : row.jacobian) value *= 10.0;
    for (const auto& [i, value_i] : row.jacobian) {
      for (const auto& [j, value_j] : row.jacobian) {
        if (j <= i) window.information(i, j) += value_i * value_j * (1.0 - 1.0 / 100.0);  // 100 x the row's share
      }
    }
    row.model_residual = 0.05;
  }
  Factor factor;
  Eigen::VectorXd scale;
  ASSERT_TRUE(factorScaled(window, 1e-12, &factor, &scale));
  const std::vector<double> leverages = clusteredRowLeverages(window, factor, scale);
  ASSERT_EQ(leverages.size(), window.clustered_rows.size());
  std::vector<double> studentized;
  for (double leverage : leverages) {
    EXPECT_GT(leverage, 0.99);
    EXPECT_LT(leverage, 1.0);
    studentized.push_back(0.05 / std::sqrt(1.0 - leverage));
  }
  std::nth_element(studentized.begin(), studentized.begin() + static_cast<long>(studentized.size() / 2),
                   studentized.end());
  EXPECT_GT(1.4826 * studentized[studentized.size() / 2], 1.0);  // in the median, these rows would have set F above 1
  EXPECT_EQ(pseudorangeVarianceFactor(window, factor, scale), 1.0);
}

}  // namespace
}  // namespace rfgo::estimator::internal
