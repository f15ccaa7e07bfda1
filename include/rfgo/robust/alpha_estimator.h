#pragma once
/// @file alpha_estimator.h
/// Online estimation of the Barron shape α from the current residuals (Chebrolu, Läbe, Vysotska,
/// Behley, Stachniss, "Adaptive Robust Kernels for Non-Linear Least Squares Problems", RA-L 2021).
///
/// Barron's loss defines the density p(r | α, c) = exp(−ζ((r/c)², α)) / (c·Z(α)). For α < 0 the loss is
/// bounded, Z(α) = ∞ and the density cannot be normalised; Chebrolu et al. therefore truncate it to
/// |r|/c <= τ:  Z̃(α) = ∫_{−τ}^{τ} exp(−ζ(x², α)) dx.  Given residuals r_1..r_N (whitened, in the same
/// units as c), α̂ minimises the negative log-likelihood
///   NLL(α) = Σ_i ζ(min(r_i², τ²c²)/c², α) + N·(log Z̃(α) + log c)
/// over [alpha_min, alpha_max]. Residuals beyond the truncation are clipped to it (counted). The
/// estimate is then given to the robust loss of the next solve (RobustLoss::setAlpha), alternating with
/// the least-squares solution as in the paper.
///
/// Implementation: log Z̃(α) is tabulated once, in the constructor (~50 ms), by composite Simpson
/// integration on nodes spaced table_step apart, refined geometrically towards α = 2 (spacing
/// min(table_step, 0.05·|α − 2|), where log Z̃ has a (α−2)·log|α−2| singularity), and interpolated
/// linearly: < 2e-5 error everywhere. The NLL is evaluated on a coarse α grid, then refined by golden-section search in the
/// bracket around the best coarse node to `tolerance`. ~45 NLL evaluations; for 300 residuals about
/// 0.1-0.3 ms (bench/bench_imu_preintegration.cpp, BM_AlphaEstimator300).

#include <cstddef>
#include <vector>

namespace rfgo::robust {

struct AlphaEstimatorOptions {
  double alpha_min = -10.0;       ///< lower end of the α range (Chebrolu et al. use a bounded range)
  double alpha_max = 2.0;         ///< upper end; 2 (Gaussian) is the natural top
  /// τ: the density is truncated to |r|/c <= τ and larger residuals are clipped to τ. It sets how
  /// aggressive the estimate is: a smaller τ makes the flat tails of α < 0 cheaper. 5 suits whitened
  /// residuals at c ≈ 1 (inliers within ±4σ); with 30 % outliers τ = 5 gives α̂ ≈ −2..−4, τ = 10 about −0.5..−1.
  double truncation_bound = 5.0;
  double table_step = 0.01;       ///< α spacing of the log-partition table
  int integration_intervals = 1000;  ///< Simpson intervals over [0, τ] per table node (even)
  double coarse_step = 0.5;       ///< α spacing of the coarse search
  double tolerance = 1e-3;        ///< final bracket width of the golden-section refinement
};

struct AlphaEstimate {
  double alpha = 2.0;                    ///< the minimiser of the NLL in [alpha_min, alpha_max]
  double negative_log_likelihood = 0.0;  ///< NLL at alpha
  int residual_count = 0;                ///< residuals used (non-finite ones are skipped)
  int clipped_count = 0;                 ///< residuals beyond the truncation bound, clipped to it
  int evaluations = 0;                   ///< NLL evaluations spent
};

/// The residuals' robust spread 1.4826 · median |r| (the σ of a Gaussian with that median absolute value), at
/// most `ceiling` when it is > 0 and at least 1e-6; the estimator standardizes the residuals by it before the
/// α estimate. A ceiling of 1 (in whitened units: the variance model's own σ) keeps a window whose residuals
/// are wider than the model says — dominated by NLOS, not a wider Gaussian — from being rescaled to look
/// Gaussian, which would send α̂ to 2 (L2) exactly when the outliers are most. NaN residuals are skipped.
double robustSpread(const std::vector<double>& residuals, double ceiling = 0.0);

class AlphaEstimator {
 public:
  /// Builds the log-partition table. Throws std::invalid_argument for an empty range, a non-positive
  /// truncation bound or step, or an odd/non-positive number of integration intervals.
  explicit AlphaEstimator(const AlphaEstimatorOptions& options = AlphaEstimatorOptions());

  /// α̂ from residuals r_i (whitened) at scale c > 0.
  AlphaEstimate estimate(const std::vector<double>& residuals, double scale = 1.0) const;
  /// The same from squared residual norms s_i = ‖r_i‖² (e.g. what a Ceres loss sees).
  AlphaEstimate estimateFromSquared(const double* squared_residuals, std::size_t count, double scale = 1.0) const;

  /// NLL(α) for squared residuals (as defined above), α inside the table range.
  double negativeLogLikelihood(const double* squared_residuals, std::size_t count, double alpha,
                               double scale = 1.0) const;
  /// NLL of the truncated Huber density p(r) ∝ exp(−ρ_H(r/c)) on |r|/c <= τ for residuals r_i (whitened) at
  /// scale c > 0, with ρ_H(x) = x²/2 for |x| <= 1 and |x| − 1/2 beyond (the half Huber loss at threshold c, as the
  /// Barron ζ is the half loss: both are x²/2 near 0), residuals clipped to τ as for α. Comparable with
  /// AlphaEstimate::negative_log_likelihood of the same residuals and scale. NaN residuals are skipped.
  double huberNegativeLogLikelihood(const std::vector<double>& residuals, double scale = 1.0) const;
  /// log Z̃ of that Huber density at c = 1.
  double huberLogPartition() const { return huber_log_partition_; }

  /// log Z̃(α), interpolated from the table (α clamped to the range).
  double logPartition(double alpha) const;
  /// log Z̃(α) by direct integration (what the table holds at its nodes).
  double integrateLogPartition(double alpha) const;

  const AlphaEstimatorOptions& options() const { return options_; }

 private:
  double nllNormalized(const std::vector<double>& z, double alpha) const;

  AlphaEstimatorOptions options_;
  std::vector<double> table_alpha_;
  std::vector<double> log_partition_;
  double huber_log_partition_ = 0.0;
};

}  // namespace rfgo::robust
