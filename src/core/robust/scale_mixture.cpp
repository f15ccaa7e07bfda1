#include "rfgo/robust/scale_mixture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rfgo::robust {
namespace {

/// The two components' log a_k = log(w_k / σ_k) and λ_k = 1 / (2σ_k²).
struct Components {
  double log_amplitude[2];
  double precision_half[2];
};

Components components(const ScaleMixture& mixture) {
  Components c{};
  const double weights[2] = {mixture.inlier_weight, 1.0 - mixture.inlier_weight};
  const double sigmas[2] = {mixture.inlier_sigma, mixture.outlier_sigma};
  for (int k = 0; k < 2; ++k) {
    c.log_amplitude[k] = std::log(weights[k]) - std::log(sigmas[k]);
    c.precision_half[k] = 0.5 / (sigmas[k] * sigmas[k]);
  }
  return c;
}

/// L(s) = −log Σ a_k exp(−λ_k s) and the posterior p_0(s) of the narrow component, by log-sum-exp.
double negativeLogMixture(const Components& c, double s, double* inlier_posterior) {
  const double e0 = c.log_amplitude[0] - c.precision_half[0] * s;
  const double e1 = c.log_amplitude[1] - c.precision_half[1] * s;
  const double top = std::max(e0, e1);
  const double log_sum = top + std::log(std::exp(e0 - top) + std::exp(e1 - top));
  *inlier_posterior = std::exp(e0 - log_sum);
  return -log_sum;
}

double clampedRatio(double numerator, double denominator, double fallback) {
  return denominator > 0.0 ? numerator / denominator : fallback;
}

double upperMedianOf(std::vector<double> values) {
  const std::size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle), values.end());
  return values[middle];
}

/// Keeps a mixture inside the fit's bounds (weight range, σ_in floor, σ_out / σ_in ratio).
ScaleMixture bounded(ScaleMixture mixture, const ScaleMixtureFitOptions& options) {
  mixture.inlier_weight = std::clamp(mixture.inlier_weight, options.minimum_weight, 1.0 - options.minimum_weight);
  if (options.maximum_inlier_sigma > 0.0) mixture.inlier_sigma = std::min(mixture.inlier_sigma, options.maximum_inlier_sigma);
  mixture.inlier_sigma = std::max(mixture.inlier_sigma, options.minimum_sigma);
  mixture.outlier_sigma = std::max({mixture.outlier_sigma, options.minimum_sigma_ratio * mixture.inlier_sigma,
                                    options.minimum_outlier_sigma});
  return mixture;
}

}  // namespace

void validateScaleMixture(const ScaleMixture& mixture) {
  const bool weight_ok = mixture.inlier_weight > 0.0 && mixture.inlier_weight < 1.0;
  const bool sigma_ok = mixture.inlier_sigma > 0.0 && std::isfinite(mixture.inlier_sigma);
  const bool ratio_ok = mixture.outlier_sigma > mixture.inlier_sigma && std::isfinite(mixture.outlier_sigma);
  if (!weight_ok || !sigma_ok || !ratio_ok) {
    throw std::invalid_argument("scale mixture: need 0 < w < 1 and 0 < sigma_in < sigma_out, got w " +
                                std::to_string(mixture.inlier_weight) + ", sigma_in " +
                                std::to_string(mixture.inlier_sigma) + ", sigma_out " +
                                std::to_string(mixture.outlier_sigma));
  }
}

void evaluateScaleMixture(double squared_residual, const ScaleMixture& mixture, double out[3]) {
  const Components c = components(mixture);
  const double s = std::max(0.0, squared_residual);
  double posterior_at_zero = 0.0;
  const double at_zero = negativeLogMixture(c, 0.0, &posterior_at_zero);
  const double slope_at_zero =
      posterior_at_zero * c.precision_half[0] + (1.0 - posterior_at_zero) * c.precision_half[1];
  double posterior = 0.0;
  const double value = negativeLogMixture(c, s, &posterior);
  const double mean_precision = posterior * c.precision_half[0] + (1.0 - posterior) * c.precision_half[1];
  const double mean_square_precision = posterior * c.precision_half[0] * c.precision_half[0] +
                                       (1.0 - posterior) * c.precision_half[1] * c.precision_half[1];
  out[0] = (value - at_zero) / slope_at_zero;
  out[1] = mean_precision / slope_at_zero;
  out[2] = -(mean_square_precision - mean_precision * mean_precision) / slope_at_zero;
}

double inlierProbability(double squared_residual, const ScaleMixture& mixture) {
  double posterior = 0.0;
  negativeLogMixture(components(mixture), std::max(0.0, squared_residual), &posterior);
  return posterior;
}

ScaleMixture initialScaleMixture(const std::vector<double>& residuals, const ScaleMixtureFitOptions& options) {
  std::vector<double> magnitudes;
  double sum_of_squares = 0.0;
  for (const double r : residuals) {
    if (!std::isfinite(r)) continue;
    magnitudes.push_back(std::fabs(r));
    sum_of_squares += r * r;
  }
  ScaleMixture mixture;
  if (magnitudes.empty()) return mixture;
  // 1.4826 · median |r|: the standard deviation of a Gaussian with that median absolute value.
  mixture.inlier_sigma = std::max(1.4826 * upperMedianOf(magnitudes), 1e-3);
  mixture.outlier_sigma = std::max(std::sqrt(sum_of_squares / static_cast<double>(magnitudes.size())),
                                   3.0 * mixture.inlier_sigma);
  return bounded(mixture, options);
}

ScaleMixtureFit fitScaleMixture(const std::vector<double>& residuals, const ScaleMixture& previous,
                                const ScaleMixtureFitOptions& options) {
  ScaleMixtureFit fit;
  std::vector<double> squares;
  squares.reserve(residuals.size());
  for (const double r : residuals) {
    if (std::isfinite(r)) squares.push_back(r * r);
  }
  fit.residual_count = static_cast<int>(squares.size());
  const ScaleMixture prior = bounded(previous, options);
  fit.mixture = prior;
  if (squares.size() < 2) return fit;
  const double kappa = std::max(0.0, options.prior_residuals);
  // Prior pseudo-statistics: κ residuals distributed as the previous mixture.
  const double prior_count_in = kappa * prior.inlier_weight;
  const double prior_count_out = kappa * (1.0 - prior.inlier_weight);
  const double prior_sum_in = prior_count_in * prior.inlier_sigma * prior.inlier_sigma;
  const double prior_sum_out = prior_count_out * prior.outlier_sigma * prior.outlier_sigma;
  for (fit.iterations = 1; fit.iterations <= options.max_iterations; ++fit.iterations) {
    double count_in = prior_count_in, count_out = prior_count_out;
    double sum_in = prior_sum_in, sum_out = prior_sum_out;
    for (const double s : squares) {  // E step: the posterior of the narrow component, accumulated (M step)
      const double gamma = inlierProbability(s, fit.mixture);
      count_in += gamma;
      count_out += 1.0 - gamma;
      sum_in += gamma * s;
      sum_out += (1.0 - gamma) * s;
    }
    ScaleMixture next;
    next.inlier_weight = count_in / (count_in + count_out);
    next.inlier_sigma = std::sqrt(clampedRatio(sum_in, count_in, fit.mixture.inlier_sigma * fit.mixture.inlier_sigma));
    next.outlier_sigma =
        std::sqrt(clampedRatio(sum_out, count_out, fit.mixture.outlier_sigma * fit.mixture.outlier_sigma));
    next = bounded(next, options);
    const double change = std::max({std::fabs(next.inlier_weight - fit.mixture.inlier_weight),
                                    std::fabs(next.inlier_sigma / fit.mixture.inlier_sigma - 1.0),
                                    std::fabs(next.outlier_sigma / fit.mixture.outlier_sigma - 1.0)});
    fit.mixture = next;
    if (change < options.tolerance) {
      fit.converged = true;
      break;
    }
  }
  fit.iterations = std::min(fit.iterations, options.max_iterations);
  return fit;
}

}  // namespace rfgo::robust
