#pragma once
/// @file robust_loss.h
/// One robust loss object whose kernel and parameters can be changed between solves, and the factory
/// that builds it from configuration (name + parameters).
///
/// Typical use in an estimator:
///   rfgo::robust::RobustLoss gnss_loss(rfgo::robust::makeKernelOptions("barron", -0.75, 1.2));
///   problem.AddResidualBlock(cost, &gnss_loss, ...);   // Problem::Options::loss_function_ownership
///                                                      // = ceres::DO_NOT_TAKE_OWNERSHIP
///   ... solve ...
///   gnss_loss.setOptions(new_options);                 // e.g. a new α from AlphaEstimator; no rebuild
///   ... solve again ...
/// If the problem should own a loss, wrap a RobustLoss* in ceres::LossFunctionWrapper(ptr,
/// ceres::DO_NOT_TAKE_OWNERSHIP) instead. The object must not be modified while a solve is running
/// (Ceres reads it from its evaluation threads); reading it concurrently is safe.
///
/// Conventions (see robust_kernels.h and barron_loss.h): every kernel is a function ρ(s) of the squared
/// whitened residual, the Ceres cost is ½ρ(s); for the m-estimators that is exactly the paper's ζ(r)
/// (eqs. 3-5); for Barron it is c²·ζ(r, α, c) (BarronScaling::kUnitCurvature, the default everywhere) or the
/// paper's ζ of eq. 23 (kPaper, explicitly requested).

#include <ceres/loss_function.h>

#include <memory>
#include <string>
#include <vector>

#include "rfgo/robust/barron_loss.h"
#include "rfgo/robust/scale_mixture.h"

namespace rfgo::robust {

/// The available kernels.
/// kScaleMixture is the loss of a fitted line-of-sight / outlier Gaussian mixture (scale_mixture.h); it is set by
/// the estimator's adaptive mode (robust.adaptive.method: scale_mixture), not chosen by name.
enum class KernelType { kL2, kHuber, kCauchy, kTukey, kGemanMcClure, kWelsch, kPseudoHuber, kBarron, kScaleMixture };

/// Configuration of one kernel.
struct RobustKernelOptions {
  KernelType type = KernelType::kL2;
  /// Threshold / scale a of the m-estimators, or Barron's c, in units of the whitened residual (> 0).
  /// Paper defaults: Huber 1.345, Cauchy 2.3849, Tukey 4.6851 (95 % Gaussian efficiency); Barron c = 1.2.
  double scale = 1.0;
  /// Barron shape α (any real or ±infinity); ignored by the other kernels. Paper's tuned value: −0.75.
  double alpha = 2.0;
  /// Barron only: whether the cost is the paper's ζ or c²·ζ (barron_loss.h). Default unit curvature
  /// (ρ'(0) = 1), as every other kernel and the estimator: inliers keep the information 1/σ².
  BarronScaling barron_scaling = BarronScaling::kUnitCurvature;
  /// kScaleMixture only: the mixture whose negative log-likelihood is the loss (unit curvature at 0).
  ScaleMixture mixture;
};

/// Kernel name <-> type. Names (case-insensitive): "l2" (also "none", "trivial", "squared"), "huber",
/// "cauchy", "tukey", "geman_mcclure" (also "gm"), "welsch", "pseudo_huber" (also "charbonnier"),
/// "barron" (also "adaptive", "general"). Throws std::invalid_argument on an unknown name. kernelName() also
/// names kScaleMixture ("scale_mixture"), which is not selectable by name (it needs a fitted mixture).
KernelType kernelTypeFromName(const std::string& name);
std::string kernelName(KernelType type);
/// All canonical names, e.g. for error messages and help texts.
std::vector<std::string> kernelNames();

/// Builds validated options from a name and its parameters; throws std::invalid_argument for an unknown
/// name, a scale that is not finite and > 0, or a NaN α.
RobustKernelOptions makeKernelOptions(const std::string& name, double alpha = 2.0, double scale = 1.0,
                                      BarronScaling barron_scaling = BarronScaling::kUnitCurvature);

/// ρ(s), ρ'(s), ρ''(s) of the configured kernel.
void evaluateKernel(const RobustKernelOptions& options, double squared_residual, double out[3]);

/// A ceres::LossFunction whose kernel is chosen, and can be re-chosen, at run time.
class RobustLoss final : public ceres::LossFunction {
 public:
  RobustLoss() = default;
  explicit RobustLoss(const RobustKernelOptions& options);
  void Evaluate(double squared_residual, double out[3]) const override;

  /// Replaces the kernel and its parameters (validated; throws std::invalid_argument).
  void setOptions(const RobustKernelOptions& options);
  /// Changes only the Barron shape / the scale, keeping the kernel type.
  void setAlpha(double alpha);
  void setScale(double scale);
  const RobustKernelOptions& options() const { return options_; }

 private:
  RobustKernelOptions options_;
};

/// The factory: a RobustLoss for kernel `name` with its parameters (see makeKernelOptions).
std::unique_ptr<RobustLoss> makeRobustLoss(const std::string& name, double alpha = 2.0, double scale = 1.0,
                                           BarronScaling barron_scaling = BarronScaling::kUnitCurvature);

/// The weight a loss gives a squared whitened residual relative to a zero residual, rho'(s) / rho'(0)
/// (1 = full weight; rho'(s) itself where rho'(0) is not positive).
double relativeWeight(const ceres::LossFunction& loss, double squared_residual);

/// E[rho'(z^2)] for a whitened residual z ~ N(0, 1): the weight the loss gives, on average, to residuals that
/// follow their variance model (1 for L2; below 1 for a robust loss, whose weight falls from the first sigma on).
/// Simpson's rule on |z| <= 8.
double expectedWeightOfModelResiduals(const ceres::LossFunction& loss);

/// Validates the options (the checks of makeKernelOptions); throws std::invalid_argument.
void validateKernelOptions(const RobustKernelOptions& options);

}  // namespace rfgo::robust
