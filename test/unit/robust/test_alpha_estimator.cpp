// Online α estimation (Chebrolu et al. 2021): the truncated partition function, the behaviour on
// Gaussian and on outlier-contaminated residuals, and the minimiser against a brute-force scan.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include <ceres/ceres.h>

#include "rfgo/robust/alpha_estimator.h"
#include "rfgo/robust/robust_loss.h"

namespace rfgo::robust {
namespace {

std::vector<double> gaussianResiduals(int count, unsigned seed, double sigma = 1.0) {
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> residuals(count);
  for (double& r : residuals) r = normal(generator);
  return residuals;
}

// 70 % N(0, 1) inliers and 30 % heavy-tailed outliers: Cauchy with scale 5.
std::vector<double> contaminatedResiduals(int count, unsigned seed) {
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::cauchy_distribution<double> heavy(0.0, 5.0);
  std::bernoulli_distribution is_outlier(0.3);
  std::vector<double> residuals(count);
  for (double& r : residuals) r = is_outlier(generator) ? heavy(generator) : normal(generator);
  return residuals;
}

const AlphaEstimator& defaultEstimator() {
  static const AlphaEstimator estimator;  // the table is built once and shared by the tests (read-only)
  return estimator;
}

TEST(AlphaEstimator, TruncatedPartitionFunctionMatchesClosedForms) {
  const AlphaEstimator& estimator = defaultEstimator();
  const double tau = estimator.options().truncation_bound;
  // α = 2: ∫ exp(−x²/2) over [−τ, τ] = √(2π)·erf(τ/√2).
  EXPECT_NEAR(estimator.logPartition(2.0), std::log(std::sqrt(2 * M_PI) * std::erf(tau / std::sqrt(2.0))), 1e-10);
  // α = 0: ∫ 1/(1 + x²/2) = 2√2·atan(τ/√2).
  EXPECT_NEAR(estimator.logPartition(0.0), std::log(2 * std::sqrt(2.0) * std::atan(tau / std::sqrt(2.0))), 1e-9);
  // α = −2 (Geman-McClure): ∫ exp(−2x²/(x² + 4)) has no elementary form; compare the table between
  // nodes with direct integration.
  for (double alpha : {-9.873, -2.0, -0.755, 0.3333, 1.5, 1.95, 1.99, 1.999, 1.9999999, 2.0}) {
    EXPECT_NEAR(estimator.logPartition(alpha), estimator.integrateLogPartition(alpha), 2e-5) << alpha;
  }
}

TEST(AlphaEstimator, GaussianResidualsGoToTheTopOfTheRange) {
  const AlphaEstimator& estimator = defaultEstimator();
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const AlphaEstimate estimate = estimator.estimate(gaussianResiduals(300, seed));
    std::cout << "Gaussian seed " << seed << ": alpha " << estimate.alpha << "\n";
    EXPECT_GT(estimate.alpha, 1.9) << "seed " << seed;
    EXPECT_EQ(estimate.residual_count, 300);
    EXPECT_EQ(estimate.clipped_count, 0);
  }
  // With more data the estimate converges to the top.
  EXPECT_GT(estimator.estimate(gaussianResiduals(5000, 11)).alpha, 1.9);
}

TEST(AlphaEstimator, HeavyTailedOutliersDriveAlphaClearlyBelowZero) {
  const AlphaEstimator& estimator = defaultEstimator();
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const AlphaEstimate estimate = estimator.estimate(contaminatedResiduals(300, seed));
    std::cout << "30 % outliers seed " << seed << ": alpha " << estimate.alpha << " (clipped "
              << estimate.clipped_count << ")\n";
    EXPECT_LT(estimate.alpha, -1.0) << "seed " << seed;
    EXPECT_GT(estimate.clipped_count, 30);
  }
}

TEST(AlphaEstimator, FindsTheGlobalMinimumOfTheLikelihood) {
  const AlphaEstimator& estimator = defaultEstimator();
  for (unsigned seed : {7u, 8u}) {
    for (const std::vector<double>& residuals : {gaussianResiduals(300, seed, 1.3), contaminatedResiduals(300, seed)}) {
      std::vector<double> squared;
      for (double r : residuals) squared.push_back(r * r);
      const AlphaEstimate estimate = estimator.estimate(residuals, 1.2);
      double best_alpha = 0.0;
      double best_value = INFINITY;
      for (double alpha = -10.0; alpha <= 2.0 + 1e-12; alpha += 0.005) {
        const double value = estimator.negativeLogLikelihood(squared.data(), squared.size(), alpha, 1.2);
        if (value < best_value) {
          best_value = value;
          best_alpha = alpha;
        }
      }
      EXPECT_NEAR(estimate.alpha, best_alpha, 0.01);
      EXPECT_LE(estimate.negative_log_likelihood, best_value + 1e-9);
      EXPECT_LT(estimate.evaluations, 60);
    }
  }
}

TEST(AlphaEstimator, RangeIsConfigurableAndScaleConsistent) {
  AlphaEstimatorOptions options;
  options.alpha_min = -3.0;
  options.alpha_max = 1.0;
  const AlphaEstimator narrow(options);
  EXPECT_DOUBLE_EQ(narrow.estimate(gaussianResiduals(2000, 3)).alpha, 1.0);
  const double contaminated_alpha = narrow.estimate(contaminatedResiduals(300, 3)).alpha;
  EXPECT_GE(contaminated_alpha, -3.0);
  EXPECT_LT(contaminated_alpha, 0.0);
  // Residuals in other units with the scale in the same units give the same shape.
  std::vector<double> residuals = contaminatedResiduals(300, 9);
  const double alpha_unit = defaultEstimator().estimate(residuals, 1.0).alpha;
  for (double& r : residuals) r *= 7.5;
  EXPECT_NEAR(defaultEstimator().estimate(residuals, 7.5).alpha, alpha_unit, 1e-9);
  // Non-finite residuals are skipped; no residual returns the top of the range.
  residuals.push_back(std::nan(""));
  EXPECT_EQ(defaultEstimator().estimate(residuals, 7.5).residual_count, 300);
  EXPECT_DOUBLE_EQ(defaultEstimator().estimate({}).alpha, 2.0);
  options.alpha_max = -4.0;
  EXPECT_THROW(AlphaEstimator{options}, std::invalid_argument);
}

// The Huber density exp(−ρ_H(x)), ρ_H = x²/2 to 1 and |x| − 1/2 beyond, truncated to [−τ, τ]:
// Z̃ = 2(√(π/2)·erf(1/√2) + e^{1/2}(e^{−1} − e^{−τ})).
TEST(AlphaEstimator, HuberPartitionFunctionMatchesItsClosedForm) {
  for (double tau : {2.5, 5.0, 10.0}) {
    AlphaEstimatorOptions options;
    options.truncation_bound = tau;
    const AlphaEstimator estimator(options);
    const double closed_form = 2.0 * (std::sqrt(M_PI / 2.0) * std::erf(1.0 / std::sqrt(2.0)) +
                                      std::exp(0.5) * (std::exp(-1.0) - std::exp(-tau)));
    EXPECT_NEAR(estimator.huberLogPartition(), std::log(closed_form), 1e-9) << "tau " << tau;
  }
  // The NLL: Σ ρ_H(min(|r|/c, τ)) + N(log Z̃ + log c), NaN skipped.
  const AlphaEstimator& estimator = defaultEstimator();
  const double c = 1.2;
  const std::vector<double> residuals = {0.3, -1.0, 2.4, -30.0, std::nan("")};
  double expected = 0.0;
  for (double x : {0.3 / c, 1.0 / c, 2.4 / c, 5.0}) expected += x <= 1.0 ? 0.5 * x * x : x - 0.5;
  expected += 4.0 * (estimator.huberLogPartition() + std::log(c));
  EXPECT_NEAR(estimator.huberNegativeLogLikelihood(residuals, c), expected, 1e-12);
}

// Huber as a candidate beside α ≤ 1 (robust.adaptive.huber_candidate): a Gaussian with a few gross errors is
// Huber's case (its likelihood beats every α of the bounded-influence range), a window with 30 % heavy-tailed
// outliers is not (a redescending α wins).
TEST(AlphaEstimator, HuberWinsForAFewGrossErrorsAndLosesToRedescendingShapesForMany) {
  AlphaEstimatorOptions options;
  options.alpha_min = -4.0;
  options.alpha_max = 1.0;
  const AlphaEstimator estimator(options);
  for (unsigned seed : {1u, 2u, 3u}) {
    std::vector<double> few = gaussianResiduals(380, seed);
    for (int k = 0; k < 4; ++k) few[static_cast<std::size_t>(k) * 90] = 12.0 + 3.0 * k;  // 1 % gross errors
    const double huber_few = estimator.huberNegativeLogLikelihood(few, 1.2);
    const AlphaEstimate alpha_few = estimator.estimate(few, 1.2);
    EXPECT_LT(huber_few, alpha_few.negative_log_likelihood) << "seed " << seed << ", alpha " << alpha_few.alpha;
    const std::vector<double> many = contaminatedResiduals(380, seed);
    const AlphaEstimate alpha_many = estimator.estimate(many, 1.2);
    EXPECT_GT(estimator.huberNegativeLogLikelihood(many, 1.2), alpha_many.negative_log_likelihood) << "seed " << seed;
    EXPECT_LT(alpha_many.alpha, 0.0);
  }
}

// Chebrolu et al.'s alternation: solve with the current α, estimate α from the residuals, repeat.
struct LineResidual {
  LineResidual(double x, double y) : x_(x), y_(y) {}
  template <typename T>
  bool operator()(const T* const line, T* residual) const {
    residual[0] = T(y_) - (line[0] * T(x_) + line[1]);
    return true;
  }
  double x_, y_;
};

TEST(AlphaEstimator, AlternatingWithTheSolverRejectsOutliers) {
  std::mt19937_64 generator(42);
  std::normal_distribution<double> normal(0.0, 1.0);  // whitened: σ = 1
  std::cauchy_distribution<double> outlier(15.0, 5.0);  // one-sided, heavy-tailed
  std::bernoulli_distribution is_outlier(0.3);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  RobustLoss loss(makeKernelOptions("barron", 2.0, 1.0));
  double line[2] = {0.0, 0.0};
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i < 300; ++i) {
    const double x = -5.0 + i / 30.0;
    const double y = 0.7 * x - 2.0 + (is_outlier(generator) ? outlier(generator) : normal(generator));
    points.emplace_back(x, y);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LineResidual, 1, 2>(new LineResidual(x, y)), &loss, line);
  }
  const AlphaEstimator& estimator = defaultEstimator();
  ceres::Solver::Options solver_options;
  ceres::Solver::Summary summary;
  double alpha = 2.0;
  for (int round = 0; round < 8; ++round) {
    ceres::Solve(solver_options, &problem, &summary);
    std::vector<double> residuals;
    for (const auto& [x, y] : points) residuals.push_back(y - (line[0] * x + line[1]));
    alpha = estimator.estimate(residuals).alpha;
    loss.setAlpha(alpha);
  }
  ceres::Solve(solver_options, &problem, &summary);
  EXPECT_LT(alpha, 0.0);
  EXPECT_NEAR(line[0], 0.7, 0.03);
  EXPECT_NEAR(line[1], -2.0, 0.2);
}

}  // namespace
}  // namespace rfgo::robust

namespace rfgo::robust {
namespace {

TEST(RobustSpread, IsTheGaussianSigmaOfTheMedianAbsoluteResidualUpToItsCeiling) {
  std::mt19937_64 generator(5);
  std::normal_distribution<double> narrow(0.0, 0.5), wide(0.0, 3.0);
  std::vector<double> pessimistic_model(20000), nlos_dominated(20000);
  for (double& r : pessimistic_model) r = narrow(generator);
  for (double& r : nlos_dominated) r = wide(generator);
  EXPECT_NEAR(robustSpread(pessimistic_model), 0.5, 0.02);
  EXPECT_NEAR(robustSpread(pessimistic_model, 1.0), 0.5, 0.02);  // below the ceiling: unchanged
  EXPECT_NEAR(robustSpread(nlos_dominated), 3.0, 0.1);
  EXPECT_DOUBLE_EQ(robustSpread(nlos_dominated, 1.0), 1.0);       // wider than the model: held at it
  nlos_dominated.push_back(std::nan(""));
  EXPECT_NEAR(robustSpread(nlos_dominated), 3.0, 0.1);             // NaN skipped
  EXPECT_DOUBLE_EQ(robustSpread({}, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(robustSpread({0.0, 0.0, 0.0}), 1e-6);           // floor
}

// The ceiling keeps the estimate robust on a window dominated by wide residuals: standardized to unit spread
// (no ceiling) 60 % N(0, 3²) + 40 % N(0, 1) looks nearly Gaussian; held at the model's σ it does not.
TEST(RobustSpread, CeilingKeepsAnOutlierDominatedWindowFromLookingGaussian) {
  std::mt19937_64 generator(9);
  std::normal_distribution<double> inlier(0.0, 1.0), outlier(0.0, 3.0);
  std::bernoulli_distribution is_outlier(0.6);
  std::vector<double> residuals(400);
  for (double& r : residuals) r = is_outlier(generator) ? outlier(generator) : inlier(generator);
  const AlphaEstimator estimator;
  auto standardized = [&](double ceiling) {
    std::vector<double> z = residuals;
    const double spread = robustSpread(z, ceiling);
    for (double& value : z) value /= spread;
    return estimator.estimate(z, 1.2).alpha;
  };
  EXPECT_LT(standardized(1.0), standardized(0.0) - 1.0);
}

}  // namespace
}  // namespace rfgo::robust
