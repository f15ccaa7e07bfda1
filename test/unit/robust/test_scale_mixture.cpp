// The line-of-sight / outlier Gaussian scale mixture: its loss (convention, derivatives against finite
// differences, the weight it gives), the EM fit recovering known mixtures from synthetic residuals, the
// prior, and the kernel inside RobustLoss.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "rfgo/robust/robust_loss.h"
#include "rfgo/robust/scale_mixture.h"

namespace rfgo::robust {
namespace {

/// `count` residuals: a share `inlier_weight` from N(0, inlier_sigma²), the rest from N(0, outlier_sigma²).
std::vector<double> mixtureResiduals(int count, const ScaleMixture& truth, unsigned seed) {
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> inlier(0.0, truth.inlier_sigma);
  std::normal_distribution<double> outlier(0.0, truth.outlier_sigma);
  std::bernoulli_distribution is_inlier(truth.inlier_weight);
  std::vector<double> residuals(count);
  for (double& r : residuals) r = is_inlier(generator) ? inlier(generator) : outlier(generator);
  return residuals;
}

TEST(ScaleMixtureLoss, HasTheUnitCurvatureConventionAtZero) {
  const ScaleMixture mixture{0.7, 0.6, 6.0};
  double out[3];
  evaluateScaleMixture(0.0, mixture, out);
  EXPECT_NEAR(out[0], 0.0, 1e-15);
  EXPECT_NEAR(out[1], 1.0, 1e-15);
  EXPECT_LT(out[2], 0.0);  // redescending: the weight falls as the residual grows
}

TEST(ScaleMixtureLoss, DerivativesMatchFiniteDifferences) {
  for (const ScaleMixture& mixture : {ScaleMixture{0.7, 0.6, 6.0}, ScaleMixture{0.95, 1.0, 2.5},
                                      ScaleMixture{0.2, 0.3, 30.0}}) {
    for (const double s : {0.01, 0.3, 1.0, 4.0, 25.0, 400.0}) {
      const double h = 1e-6 * std::max(1.0, s);
      double at[3], plus[3], minus[3];
      evaluateScaleMixture(s, mixture, at);
      evaluateScaleMixture(s + h, mixture, plus);
      evaluateScaleMixture(s - h, mixture, minus);
      EXPECT_NEAR(at[1], (plus[0] - minus[0]) / (2.0 * h), 1e-6 * std::max(1.0, std::fabs(at[1]))) << "s=" << s;
      EXPECT_NEAR(at[2], (plus[1] - minus[1]) / (2.0 * h), 1e-6 * std::max(1.0, std::fabs(at[2]))) << "s=" << s;
    }
  }
}

TEST(ScaleMixtureLoss, WeightFallsToTheRatioOfTheVariances) {
  const ScaleMixture mixture{0.7, 0.5, 5.0};
  double out[3];
  evaluateScaleMixture(0.25, mixture, out);  // one inlier sigma: still mostly line of sight
  EXPECT_GT(out[1], 0.8);
  // Far out the outlier component alone: its precision relative to the posterior-mean precision at 0,
  // ≈ (σ_in / σ_out)² = 0.01.
  const double p0 = inlierProbability(0.0, mixture);
  const double precision_at_zero = p0 / (0.5 * 0.5) + (1.0 - p0) / (5.0 * 5.0);
  evaluateScaleMixture(1e4, mixture, out);
  EXPECT_NEAR(out[1], (1.0 / 25.0) / precision_at_zero, 1e-9);
  EXPECT_NEAR(out[1], 0.01, 5e-4);
  // Finite for enormous residuals (log-sum-exp).
  evaluateScaleMixture(1e300, mixture, out);
  EXPECT_TRUE(std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]));
}

TEST(ScaleMixtureLoss, InlierProbabilityIsThePosterior) {
  const ScaleMixture mixture{0.6, 1.0, 4.0};
  const double r = 2.0;
  const double inlier = 0.6 / 1.0 * std::exp(-0.5 * r * r);
  const double outlier = 0.4 / 4.0 * std::exp(-0.5 * r * r / 16.0);
  EXPECT_NEAR(inlierProbability(r * r, mixture), inlier / (inlier + outlier), 1e-14);
}

TEST(ScaleMixtureFit, RecoversAKnownMixtureFromSyntheticResiduals) {
  const ScaleMixture truth{0.7, 0.6, 6.0};
  const std::vector<double> residuals = mixtureResiduals(20000, truth, 7);
  const ScaleMixtureFit fit = fitScaleMixture(residuals, initialScaleMixture(residuals));
  EXPECT_TRUE(fit.converged);
  EXPECT_EQ(fit.residual_count, 20000);
  EXPECT_NEAR(fit.mixture.inlier_weight, 0.7, 0.02);
  EXPECT_NEAR(fit.mixture.inlier_sigma, 0.6, 0.02);
  EXPECT_NEAR(fit.mixture.outlier_sigma, 6.0, 0.2);
}

TEST(ScaleMixtureFit, RecoversAMajorityOfOutliersAtAWindowsSize) {
  // 300 residuals (a window of 20 epochs), 45 % outliers: the narrow component is still found.
  const ScaleMixture truth{0.55, 1.0, 10.0};
  const std::vector<double> residuals = mixtureResiduals(300, truth, 11);
  const ScaleMixtureFit fit = fitScaleMixture(residuals, initialScaleMixture(residuals));
  EXPECT_NEAR(fit.mixture.inlier_weight, 0.55, 0.08);
  EXPECT_NEAR(fit.mixture.inlier_sigma, 1.0, 0.15);
  EXPECT_NEAR(fit.mixture.outlier_sigma, 10.0, 1.5);
}

TEST(ScaleMixtureFit, GaussianResidualsGiveAnAlmostUnitWeightLoss) {
  // No outliers: the narrow component takes nearly everything, and the loss keeps full weight out to 2σ.
  const std::vector<double> residuals = mixtureResiduals(5000, ScaleMixture{0.999, 1.0, 2.0}, 3);
  const ScaleMixtureFit fit = fitScaleMixture(residuals, initialScaleMixture(residuals));
  double out[3];
  evaluateScaleMixture(4.0, fit.mixture, out);
  EXPECT_GT(out[1], 0.75);
  EXPECT_NEAR(fit.mixture.inlier_sigma, 1.0, 0.1);
}

TEST(ScaleMixtureFit, ThePriorHoldsTheEstimateAgainstOneEpoch) {
  const ScaleMixture previous{0.8, 0.5, 5.0};
  // A handful of residuals that alone would say "all wide".
  const std::vector<double> residuals = {4.0, -6.0, 5.0, -3.5, 7.0, -5.5, 4.5, -4.0};
  ScaleMixtureFitOptions free_fit;
  ScaleMixtureFitOptions with_prior;
  with_prior.prior_residuals = 300.0;
  const ScaleMixtureFit unregularized = fitScaleMixture(residuals, previous, free_fit);
  const ScaleMixtureFit regularized = fitScaleMixture(residuals, previous, with_prior);
  EXPECT_GT(std::fabs(unregularized.mixture.inlier_sigma - 0.5), 0.5);
  EXPECT_NEAR(regularized.mixture.inlier_sigma, 0.5, 0.05);
  EXPECT_NEAR(regularized.mixture.inlier_weight, 0.8, 0.05);
}

TEST(ScaleMixtureFit, KeepsItsBoundsAndSkipsNonFiniteResiduals) {
  std::vector<double> residuals(50, 0.0);  // identical residuals: σ_in would collapse to 0
  residuals.push_back(std::nan(""));
  const ScaleMixtureFit fit = fitScaleMixture(residuals, ScaleMixture{});
  const ScaleMixtureFitOptions bounds;
  EXPECT_EQ(fit.residual_count, 50);
  EXPECT_GE(fit.mixture.inlier_sigma, bounds.minimum_sigma);
  EXPECT_GE(fit.mixture.outlier_sigma, bounds.minimum_sigma_ratio * fit.mixture.inlier_sigma - 1e-12);
  EXPECT_LE(fit.mixture.inlier_weight, 1.0 - bounds.minimum_weight);
  EXPECT_NO_THROW(validateScaleMixture(fit.mixture));
  // Too few residuals: the previous mixture, unchanged.
  const ScaleMixture previous{0.6, 0.8, 4.0};
  const ScaleMixtureFit nothing = fitScaleMixture({1.0}, previous);
  EXPECT_DOUBLE_EQ(nothing.mixture.inlier_sigma, 0.8);
  EXPECT_EQ(nothing.iterations, 0);
}

TEST(ScaleMixtureKernel, IsARobustLossKernelWithValidation) {
  RobustKernelOptions options;
  options.type = KernelType::kScaleMixture;
  options.mixture = ScaleMixture{0.7, 0.6, 6.0};
  RobustLoss loss(options);
  double direct[3], through_loss[3];
  evaluateScaleMixture(2.0, options.mixture, direct);
  loss.Evaluate(2.0, through_loss);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(direct[k], through_loss[k]);
  EXPECT_EQ(kernelName(KernelType::kScaleMixture), "scale_mixture");
  EXPECT_NEAR(relativeWeight(loss, 0.0), 1.0, 1e-15);
  options.mixture.outlier_sigma = 0.5;  // not wider than the inlier component
  EXPECT_THROW(loss.setOptions(options), std::invalid_argument);
  EXPECT_THROW(validateScaleMixture(ScaleMixture{1.0, 1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace rfgo::robust

namespace rfgo::robust {
namespace {

TEST(ScaleMixtureFit, HeldInlierSigmaFitsOnlyTheOutlierShareAndSpread) {
  // σ_in held at the variance model's 1 (what the estimator does by default): w and σ_out are still recovered.
  const ScaleMixture truth{0.75, 1.0, 8.0};
  const std::vector<double> residuals = mixtureResiduals(20000, truth, 21);
  ScaleMixtureFitOptions options;
  options.minimum_sigma = 1.0;
  options.maximum_inlier_sigma = 1.0;
  options.minimum_outlier_sigma = 2.0;
  const ScaleMixtureFit fit = fitScaleMixture(residuals, initialScaleMixture(residuals, options), options);
  EXPECT_DOUBLE_EQ(fit.mixture.inlier_sigma, 1.0);
  EXPECT_NEAR(fit.mixture.inlier_weight, 0.75, 0.02);
  EXPECT_NEAR(fit.mixture.outlier_sigma, 8.0, 0.3);
  // No outliers at all: the outlier component sits at its floor of 2 model sigmas.
  const std::vector<double> clean = mixtureResiduals(5000, ScaleMixture{0.999, 0.5, 1.0}, 4);
  const ScaleMixtureFit clean_fit = fitScaleMixture(clean, initialScaleMixture(clean, options), options);
  EXPECT_DOUBLE_EQ(clean_fit.mixture.outlier_sigma, 2.0);
  EXPECT_DOUBLE_EQ(clean_fit.mixture.inlier_sigma, 1.0);
}

}  // namespace
}  // namespace rfgo::robust
