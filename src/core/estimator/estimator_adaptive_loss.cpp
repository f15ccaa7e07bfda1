// EstimatorCore: the adaptive pseudorange loss (robust.adaptive) — the window's whitened residuals after a
// solve re-estimate the loss of the next solve: the Barron α of Chebrolu et al. (truncated_likelihood) or a
// line-of-sight / outlier Gaussian mixture fitted by EM (scale_mixture) — and the loss's report.
#include <cmath>
#include <limits>

#include "estimator_core.h"

namespace rfgo::estimator::internal {
namespace {

/// Fewer whitened residuals in the window than this say nothing about the shape: the loss is kept.
constexpr std::size_t kMinimumResiduals = 8;

}  // namespace

std::vector<double> EstimatorCore::windowWhitenedResiduals() const {
  std::vector<double> whitened;
  for (const auto& keyframe : window_) {
    for (const UsedSignal& signal : keyframe->signals) {
      const double residual = pseudorangeResidualMetres(*keyframe, signal);
      whitened.push_back(residual / signal.measurement.pseudorange_sigma_m);
    }
  }
  return whitened;
}

void EstimatorCore::updateAdaptiveShape() {
  std::vector<double> whitened = windowWhitenedResiduals();
  if (whitened.size() < kMinimumResiduals) return;
  if (options_.adaptive_shape.method == AdaptiveShapeOptions::Method::kScaleMixture) {
    updateScaleMixture(whitened);
  } else {
    updateTruncatedLikelihoodAlpha(std::move(whitened));
  }
}

void EstimatorCore::updateTruncatedLikelihoodAlpha(std::vector<double> whitened) {
  // Standardize by the residuals' robust spread: a variance model that is too pessimistic would otherwise push
  // alpha towards the lower bound. At most maximum_spread (robust::robustSpread): a window wider than the model
  // is NLOS-dominated, and rescaling it to unit spread would make it look Gaussian (alpha 2, L2).
  const double spread = robust::robustSpread(whitened, options_.adaptive_shape.maximum_spread);
  for (double& value : whitened) value /= spread;
  const double scale = pseudorange_loss_.options().scale;
  const robust::AlphaEstimate estimate = alpha_estimator_->estimate(whitened, scale);
  const bool huber = options_.adaptive_shape.huber_candidate &&
                     alpha_estimator_->huberNegativeLogLikelihood(whitened, scale) < estimate.negative_log_likelihood;
  const robust::KernelType type = huber ? robust::KernelType::kHuber : robust::KernelType::kBarron;
  if (pseudorange_loss_.options().type != type) {
    robust::RobustKernelOptions loss = pseudorange_loss_.options();
    loss.type = type;
    pseudorange_loss_.setOptions(loss);
  }
  if (!huber) pseudorange_loss_.setAlpha(estimate.alpha);
}

void EstimatorCore::updateScaleMixture(const std::vector<double>& whitened) {
  robust::ScaleMixtureFitOptions fit_options;
  fit_options.prior_residuals = scale_mixture_ ? options_.adaptive_shape.mixture_prior_residuals : 0.0;
  fit_options.minimum_sigma = options_.adaptive_shape.mixture_minimum_inlier_sigma;
  fit_options.maximum_inlier_sigma = options_.adaptive_shape.mixture_maximum_inlier_sigma;
  fit_options.minimum_outlier_sigma = options_.adaptive_shape.mixture_minimum_outlier_sigma;
  const robust::ScaleMixture start =
      scale_mixture_ ? *scale_mixture_ : robust::initialScaleMixture(whitened, fit_options);
  const robust::ScaleMixtureFit fit = robust::fitScaleMixture(whitened, start, fit_options);
  scale_mixture_ = fit.mixture;
  robust::RobustKernelOptions loss = pseudorange_loss_.options();
  loss.type = robust::KernelType::kScaleMixture;
  loss.mixture = fit.mixture;
  loss.scale = fit.mixture.inlier_sigma;  // reported as the loss's scale c
  pseudorange_loss_.setOptions(loss);
}

void EstimatorCore::describePseudorangeLoss(EpochSolution* solution) const {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  const robust::RobustKernelOptions& loss = pseudorange_loss_.options();
  solution->loss_name = robust::kernelName(loss.type);
  solution->robust_scale = loss.scale;
  solution->robust_alpha = loss.type == robust::KernelType::kBarron ? loss.alpha : kNan;
  const bool mixture = loss.type == robust::KernelType::kScaleMixture;
  solution->robust_inlier_share = mixture ? loss.mixture.inlier_weight : kNan;
  solution->robust_outlier_scale = mixture ? loss.mixture.outlier_sigma : kNan;
}

}  // namespace rfgo::estimator::internal
