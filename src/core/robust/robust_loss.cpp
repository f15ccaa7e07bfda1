#include "rfgo/robust/robust_loss.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "rfgo/robust/robust_kernels.h"

namespace rfgo::robust {
namespace {

std::string toLower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char character) { return static_cast<char>(std::tolower(character)); });
  std::replace(text.begin(), text.end(), '-', '_');
  return text;
}

}  // namespace

KernelType kernelTypeFromName(const std::string& name) {
  const std::string key = toLower(name);
  if (key == "l2" || key == "none" || key == "trivial" || key == "squared") return KernelType::kL2;
  if (key == "huber") return KernelType::kHuber;
  if (key == "cauchy") return KernelType::kCauchy;
  if (key == "tukey") return KernelType::kTukey;
  if (key == "geman_mcclure" || key == "gm") return KernelType::kGemanMcClure;
  if (key == "welsch") return KernelType::kWelsch;
  if (key == "pseudo_huber" || key == "charbonnier") return KernelType::kPseudoHuber;
  if (key == "barron" || key == "adaptive" || key == "general") return KernelType::kBarron;
  std::string known;
  for (const std::string& known_name : kernelNames()) known += (known.empty() ? "" : ", ") + known_name;
  throw std::invalid_argument("unknown robust kernel '" + name + "' (known: " + known + ")");
}

std::string kernelName(KernelType type) {
  switch (type) {
    case KernelType::kL2: return "l2";
    case KernelType::kHuber: return "huber";
    case KernelType::kCauchy: return "cauchy";
    case KernelType::kTukey: return "tukey";
    case KernelType::kGemanMcClure: return "geman_mcclure";
    case KernelType::kWelsch: return "welsch";
    case KernelType::kPseudoHuber: return "pseudo_huber";
    case KernelType::kBarron: return "barron";
    case KernelType::kScaleMixture: return "scale_mixture";
  }
  return "unknown";
}

std::vector<std::string> kernelNames() {
  return {"l2", "huber", "cauchy", "tukey", "geman_mcclure", "welsch", "pseudo_huber", "barron"};
}

void validateKernelOptions(const RobustKernelOptions& options) {
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) {
    throw std::invalid_argument("robust kernel " + kernelName(options.type) +
                                ": scale must be finite and > 0, got " + std::to_string(options.scale));
  }
  if (std::isnan(options.alpha)) {
    throw std::invalid_argument("robust kernel " + kernelName(options.type) + ": alpha is NaN");
  }
  if (options.type == KernelType::kScaleMixture) validateScaleMixture(options.mixture);
}

RobustKernelOptions makeKernelOptions(const std::string& name, double alpha, double scale,
                                      BarronScaling barron_scaling) {
  RobustKernelOptions options;
  options.type = kernelTypeFromName(name);
  options.alpha = alpha;
  options.scale = scale;
  options.barron_scaling = barron_scaling;
  validateKernelOptions(options);
  return options;
}

void evaluateKernel(const RobustKernelOptions& options, double s, double out[3]) {
  const double a = options.scale;
  switch (options.type) {
    case KernelType::kL2: evaluateL2(s, out); return;
    case KernelType::kHuber: evaluateHuber(s, a, out); return;
    case KernelType::kCauchy: evaluateCauchy(s, a, out); return;
    case KernelType::kTukey: evaluateTukey(s, a, out); return;
    case KernelType::kGemanMcClure: evaluateGemanMcClure(s, a, out); return;
    case KernelType::kWelsch: evaluateWelsch(s, a, out); return;
    case KernelType::kPseudoHuber: evaluatePseudoHuber(s, a, out); return;
    case KernelType::kBarron:
      evaluateBarron(s, BarronParameters{options.alpha, options.scale, options.barron_scaling}, out);
      return;
    case KernelType::kScaleMixture: evaluateScaleMixture(s, options.mixture, out); return;
  }
  evaluateL2(s, out);
}

RobustLoss::RobustLoss(const RobustKernelOptions& options) { setOptions(options); }

std::unique_ptr<RobustLoss> makeRobustLoss(const std::string& name, double alpha, double scale,
                                           BarronScaling barron_scaling) {
  return std::make_unique<RobustLoss>(makeKernelOptions(name, alpha, scale, barron_scaling));
}

void RobustLoss::Evaluate(double squared_residual, double out[3]) const {
  evaluateKernel(options_, squared_residual, out);
}

void RobustLoss::setOptions(const RobustKernelOptions& options) {
  validateKernelOptions(options);
  options_ = options;
}

void RobustLoss::setAlpha(double alpha) {
  RobustKernelOptions updated = options_;
  updated.alpha = alpha;
  setOptions(updated);
}

void RobustLoss::setScale(double scale) {
  RobustKernelOptions updated = options_;
  updated.scale = scale;
  setOptions(updated);
}

double relativeWeight(const ceres::LossFunction& loss, double squared_residual) {
  double rho[3], rho_at_zero[3];
  loss.Evaluate(squared_residual, rho);
  loss.Evaluate(0.0, rho_at_zero);
  return rho_at_zero[1] > 0.0 ? rho[1] / rho_at_zero[1] : rho[1];
}

double expectedWeightOfModelResiduals(const ceres::LossFunction& loss) {
  constexpr int kIntervals = 160;  // even, for Simpson's rule
  constexpr double kUpper = 8.0, kStep = kUpper / kIntervals;
  double sum = 0.0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double z = i * kStep;
    double rho[3] = {0.0, 1.0, 0.0};
    loss.Evaluate(z * z, rho);
    const double simpson = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += simpson * std::exp(-0.5 * z * z) * (std::isfinite(rho[1]) ? rho[1] : 0.0);
  }
  return 2.0 * sum * kStep / 3.0 / std::sqrt(2.0 * M_PI);  // both halves of the symmetric density
}

}  // namespace rfgo::robust
