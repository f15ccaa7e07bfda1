#pragma once
/// @file scale_mixture.h
/// A two-component Gaussian scale mixture of the whitened residuals — a narrow "line-of-sight" population and
/// a wide "outlier" (NLOS, multipath) population — fitted online by expectation-maximization, and the robust
/// loss it defines (the sum-mixture of Pfeifer, Lange, Protzel, "Advancing Mixture Models for Least Squares
/// Optimization", RA-L 2021, as in libRSF's adaptive mixtures).
///
/// Model (whitened residual r, dimensionless; both components zero-mean, since a loss only sees r²):
///   p(r) = w · N(r; 0, σ_in²) + (1 − w) · N(r; 0, σ_out²),   σ_out > σ_in > 0,  0 < w < 1.
/// The loss is the mixture's negative log-likelihood as a function of s = r², shifted and scaled so that it
/// has the convention of every other rfgo kernel (ρ(0) = 0, ρ'(0) = 1: residuals near zero keep the
/// information 1/σ² of the variance model):
///   L(s) = −log Σ_k a_k exp(−λ_k s),  a_k = w_k / σ_k,  λ_k = 1 / (2σ_k²)
///   ρ(s) = (L(s) − L(0)) / L'(0),  ρ'(s) = Σ_k p_k(s) λ_k / L'(0),  ρ''(s) = −Var_p(λ) / L'(0)
/// with p_k(s) the posterior probability of component k at s. The relative weight ρ'(s) therefore falls from 1
/// to about (σ_in/σ_out)² where the outlier component starts to explain the residual better.
///
/// Fit: EM on the window's whitened residuals, warm-started from the previous estimate, which also acts as a
/// conjugate prior worth `prior_residuals` residuals (so that one epoch's residuals cannot flip the kernel).

#include <cstddef>
#include <vector>

namespace rfgo::robust {

/// Parameters of the mixture (whitened units).
struct ScaleMixture {
  double inlier_weight = 0.8;  ///< w: share of the line-of-sight (narrow) component, in (0, 1)
  double inlier_sigma = 1.0;   ///< σ_in: standard deviation of the narrow component [whitened units]
  double outlier_sigma = 5.0;  ///< σ_out > σ_in: standard deviation of the wide component [whitened units]
};

/// Throws std::invalid_argument unless 0 < w < 1, σ_in > 0 finite and σ_out > σ_in finite.
void validateScaleMixture(const ScaleMixture& mixture);

/// ρ(s), ρ'(s), ρ''(s) of the mixture loss (file comment) for a squared whitened residual s >= 0.
void evaluateScaleMixture(double squared_residual, const ScaleMixture& mixture, double out[3]);

/// Posterior probability that a squared whitened residual s belongs to the narrow (line-of-sight) component.
double inlierProbability(double squared_residual, const ScaleMixture& mixture);

struct ScaleMixtureFitOptions {
  int max_iterations = 100;          ///< EM iterations at most
  double tolerance = 1e-6;           ///< stop when no parameter moves by more than this (relative)
  /// Weight of the previous estimate, as a number of residuals (a conjugate prior on w and both variances).
  double prior_residuals = 0.0;
  double minimum_sigma = 0.02;       ///< floor of σ_in [whitened units]: residuals that coincide do not collapse it
  double minimum_sigma_ratio = 2.0;  ///< σ_out >= this · σ_in, so that the two components stay distinct
  double minimum_weight = 0.05;      ///< w is kept in [minimum_weight, 1 − minimum_weight]
  /// > 0: ceiling of σ_in (e.g. 1, the variance model's own standard deviation: the line-of-sight population is
  /// not allowed to be wider than the model says, so it cannot grow over an NLOS population); <= 0: none.
  /// minimum_sigma, the floor, wins over it (both 1: σ_in held at 1).
  double maximum_inlier_sigma = 0.0;
  /// Floor of σ_out [whitened units] (e.g. 2: an outlier is at least twice the variance model's noise, so that
  /// the shoulders of a heterogeneous line-of-sight population are not taken for outliers); 0: none.
  double minimum_outlier_sigma = 0.0;
};

struct ScaleMixtureFit {
  ScaleMixture mixture;
  int residual_count = 0;  ///< finite residuals used
  int iterations = 0;      ///< EM iterations spent
  bool converged = false;  ///< the tolerance was reached within max_iterations
};

/// A starting point from the data alone: σ_in from the median absolute residual, σ_out from the RMS (at least
/// 3σ_in); then put inside the bounds of `options`.
ScaleMixture initialScaleMixture(const std::vector<double>& residuals,
                                 const ScaleMixtureFitOptions& options = ScaleMixtureFitOptions());

/// EM fit of the mixture to whitened residuals, starting from (and, with prior_residuals > 0, regularized
/// towards) `previous`. Fewer than two finite residuals return `previous` unchanged.
ScaleMixtureFit fitScaleMixture(const std::vector<double>& residuals, const ScaleMixture& previous,
                                const ScaleMixtureFitOptions& options = ScaleMixtureFitOptions());

}  // namespace rfgo::robust
