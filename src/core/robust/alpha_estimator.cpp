#include "rfgo/robust/alpha_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rfgo/robust/barron_loss.h"
#include "rfgo/robust/robust_kernels.h"

namespace rfgo::robust {
namespace {

double zeta(double z, double alpha) {
  double out[3];
  evaluateBarronNormalized(z, alpha, out);
  return out[0];
}

// Σ ζ(z_i, α): only the value is needed, so the general branch is evaluated directly.
double sumOfLosses(const std::vector<double>& z, double alpha) {
  double sum = 0.0;
  if (alpha == 2.0) {
    for (double value : z) sum += 0.5 * value;
  } else if (std::fabs(alpha) < 1e-150) {
    for (double value : z) sum += std::log1p(0.5 * value);
  } else {
    const double b = std::fabs(alpha - 2.0);
    const double inverse_b = 1.0 / b;
    const double half_alpha = 0.5 * alpha;
    for (double value : z) sum += std::expm1(half_alpha * std::log1p(value * inverse_b));
    sum *= b / alpha;
  }
  return sum;
}

// ρ_H(x) for z = x²: half the Huber loss at threshold 1 (robust_kernels.h), x²/2 near 0 like ζ.
double halfHuber(double z) {
  double out[3];
  evaluateHuber(z, 1.0, out);
  return 0.5 * out[0];
}

// log of 2 ∫_0^τ exp(−loss(x²)) dx by composite Simpson.
template <typename Loss>
double integrateLogPartitionOf(const Loss& loss, double tau, int intervals) {
  const double h = tau / intervals;
  double sum = std::exp(-loss(0.0)) + std::exp(-loss(tau * tau));
  for (int k = 1; k < intervals; ++k) {
    const double x = k * h;
    sum += (k % 2 == 1 ? 4.0 : 2.0) * std::exp(-loss(x * x));
  }
  return std::log(2.0 * h / 3.0 * sum);
}

}  // namespace

double robustSpread(const std::vector<double>& residuals, double ceiling) {
  std::vector<double> magnitudes;
  magnitudes.reserve(residuals.size());
  for (const double r : residuals) {
    if (!std::isnan(r)) magnitudes.push_back(std::fabs(r));
  }
  if (magnitudes.empty()) return ceiling > 0.0 ? ceiling : 1.0;
  const std::size_t middle = magnitudes.size() / 2;  // the upper median
  std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<std::ptrdiff_t>(middle), magnitudes.end());
  double spread = std::max(1.4826 * magnitudes[middle], 1e-6);
  if (ceiling > 0.0) spread = std::min(spread, ceiling);
  return spread;
}

AlphaEstimator::AlphaEstimator(const AlphaEstimatorOptions& options) : options_(options) {
  if (!(options.alpha_max > options.alpha_min) || !std::isfinite(options.alpha_min) || !std::isfinite(options.alpha_max)) {
    throw std::invalid_argument("AlphaEstimator: need finite alpha_min < alpha_max");
  }
  if (!(options.truncation_bound > 0.0) || !(options.table_step > 0.0) || !(options.coarse_step > 0.0) ||
      !(options.tolerance > 0.0)) {
    throw std::invalid_argument("AlphaEstimator: truncation bound, steps and tolerance must be > 0");
  }
  if (options.integration_intervals < 2 || options.integration_intervals % 2 != 0) {
    throw std::invalid_argument("AlphaEstimator: integration_intervals must be even and >= 2");
  }
  // Nodes: uniform spacing table_step, refined geometrically towards α = 2 (if inside the range).
  constexpr double kGeometricRatio = 0.05;
  constexpr double kClosestToTwo = 1e-9;
  const bool two_inside = options.alpha_min < 2.0 && options.alpha_max > 2.0;
  double alpha = options.alpha_min;
  while (true) {
    table_alpha_.push_back(alpha);
    if (alpha >= options.alpha_max) break;
    double spacing = options.table_step;
    if (two_inside || options.alpha_max == 2.0 || options.alpha_min == 2.0) {
      spacing = std::min(spacing, std::max(kGeometricRatio * std::fabs(alpha - 2.0), kClosestToTwo));
    }
    double next = alpha + spacing;
    if (alpha < 2.0 && next > 2.0 - kClosestToTwo && 2.0 <= options.alpha_max) next = 2.0;
    alpha = std::min(next, options.alpha_max);
  }
  log_partition_.reserve(table_alpha_.size());
  for (double node : table_alpha_) log_partition_.push_back(integrateLogPartition(node));
  huber_log_partition_ =
      integrateLogPartitionOf(halfHuber, options.truncation_bound, options.integration_intervals);
}

double AlphaEstimator::integrateLogPartition(double alpha) const {
  // Z̃ = 2 ∫_0^τ exp(−ζ(x², α)) dx, composite Simpson.
  return integrateLogPartitionOf([alpha](double z) { return zeta(z, alpha); }, options_.truncation_bound,
                                 options_.integration_intervals);
}

double AlphaEstimator::huberNegativeLogLikelihood(const std::vector<double>& residuals, double scale) const {
  if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("AlphaEstimator: scale must be > 0");
  const double tau2 = options_.truncation_bound * options_.truncation_bound;
  double sum = 0.0;
  std::size_t count = 0;
  for (const double r : residuals) {
    if (std::isnan(r)) continue;
    sum += halfHuber(std::min(r * r / (scale * scale), tau2));
    ++count;
  }
  return sum + static_cast<double>(count) * (huber_log_partition_ + std::log(scale));
}

double AlphaEstimator::logPartition(double alpha) const {
  if (table_alpha_.size() == 1) return log_partition_.front();
  const double clamped = std::clamp(alpha, options_.alpha_min, options_.alpha_max);
  const auto upper = std::upper_bound(table_alpha_.begin(), table_alpha_.end(), clamped);
  const std::size_t index =
      std::min<std::size_t>(std::max<std::ptrdiff_t>(upper - table_alpha_.begin() - 1, 0), table_alpha_.size() - 2);
  const double weight = (clamped - table_alpha_[index]) / (table_alpha_[index + 1] - table_alpha_[index]);
  return (1.0 - weight) * log_partition_[index] + weight * log_partition_[index + 1];
}

double AlphaEstimator::nllNormalized(const std::vector<double>& z, double alpha) const {
  return sumOfLosses(z, alpha) + static_cast<double>(z.size()) * logPartition(alpha);
}

double AlphaEstimator::negativeLogLikelihood(const double* squared, std::size_t count, double alpha,
                                             double scale) const {
  const double tau2 = options_.truncation_bound * options_.truncation_bound;
  std::vector<double> z;
  z.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (std::isfinite(squared[i])) z.push_back(std::min(squared[i] / (scale * scale), tau2));
  }
  return nllNormalized(z, alpha) + static_cast<double>(z.size()) * std::log(scale);
}

AlphaEstimate AlphaEstimator::estimateFromSquared(const double* squared, std::size_t count, double scale) const {
  if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("AlphaEstimator: scale must be > 0");
  AlphaEstimate result;
  const double tau2 = options_.truncation_bound * options_.truncation_bound;
  std::vector<double> z;
  z.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(squared[i])) continue;
    const double value = std::max(0.0, squared[i]) / (scale * scale);
    if (value > tau2) ++result.clipped_count;
    z.push_back(std::min(value, tau2));
  }
  result.residual_count = static_cast<int>(z.size());
  if (z.empty()) {
    result.alpha = options_.alpha_max;
    return result;
  }
  auto nll = [&](double alpha) {
    ++result.evaluations;
    return nllNormalized(z, alpha);
  };
  // Coarse grid (both range ends included).
  const double lo = options_.alpha_min;
  const double hi = options_.alpha_max;
  const int coarse_count = std::max(2, static_cast<int>(std::ceil((hi - lo) / options_.coarse_step - 1e-9)) + 1);
  std::vector<double> coarse_alpha(coarse_count);
  std::vector<double> coarse_value(coarse_count);
  int best = 0;
  for (int k = 0; k < coarse_count; ++k) {
    coarse_alpha[k] = std::min(lo + k * options_.coarse_step, hi);
    coarse_value[k] = nll(coarse_alpha[k]);
    if (coarse_value[k] < coarse_value[best]) best = k;
  }
  // Golden-section refinement in the bracket of the best node's neighbours.
  double a = coarse_alpha[std::max(0, best - 1)];
  double b = coarse_alpha[std::min(coarse_count - 1, best + 1)];
  const double inverse_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = b - inverse_phi * (b - a);
  double x2 = a + inverse_phi * (b - a);
  double f1 = nll(x1);
  double f2 = nll(x2);
  while (b - a > options_.tolerance) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - inverse_phi * (b - a);
      f1 = nll(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + inverse_phi * (b - a);
      f2 = nll(x2);
    }
  }
  double alpha = f1 < f2 ? x1 : x2;
  double value = std::min(f1, f2);
  // A boundary optimum: the range end itself may be better than the last interior probe.
  if (coarse_value[best] <= value) {
    alpha = coarse_alpha[best];
    value = coarse_value[best];
  }
  result.alpha = alpha;
  result.negative_log_likelihood = value + static_cast<double>(z.size()) * std::log(scale);
  return result;
}

AlphaEstimate AlphaEstimator::estimate(const std::vector<double>& residuals, double scale) const {
  std::vector<double> squared(residuals.size());
  for (std::size_t i = 0; i < residuals.size(); ++i) squared[i] = residuals[i] * residuals[i];
  return estimateFromSquared(squared.data(), squared.size(), scale);
}

}  // namespace rfgo::robust
