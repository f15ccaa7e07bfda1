#include "rfgo/estimator/clock_factors.h"

#include <algorithm>
#include <cmath>

namespace rfgo::estimator {

ClockBiasRandomWalkFactor::ClockBiasRandomWalkFactor(double dt_s, const ClockModelOptions& options) : dt_s_(dt_s) {
  const double variance = options.bias_noise_density_m2_per_s * std::abs(dt_s) +
                          options.drift_noise_density_m2_per_s3 * std::pow(std::abs(dt_s), 3) / 3.0;
  inverse_sigma_ = 1.0 / std::max(std::sqrt(variance), options.minimum_sigma_m);
}

bool ClockBiasRandomWalkFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const double bias_i = parameters[0][0], drift_i = parameters[1][0], bias_j = parameters[2][0];
  residuals[0] = (bias_j - bias_i - drift_i * dt_s_) * inverse_sigma_;
  if (jacobians) {
    if (jacobians[0]) jacobians[0][0] = -inverse_sigma_;
    if (jacobians[1]) jacobians[1][0] = -dt_s_ * inverse_sigma_;
    if (jacobians[2]) jacobians[2][0] = inverse_sigma_;
  }
  return true;
}

ClockDriftRandomWalkFactor::ClockDriftRandomWalkFactor(double dt_s, const ClockModelOptions& options) {
  const double variance = options.drift_noise_density_m2_per_s3 * std::abs(dt_s);
  inverse_sigma_ = 1.0 / std::max(std::sqrt(variance), options.minimum_sigma_m);
}

bool ClockDriftRandomWalkFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  residuals[0] = (parameters[1][0] - parameters[0][0]) * inverse_sigma_;
  if (jacobians) {
    if (jacobians[0]) jacobians[0][0] = -inverse_sigma_;
    if (jacobians[1]) jacobians[1][0] = inverse_sigma_;
  }
  return true;
}

InterSystemBiasRandomWalkFactor::InterSystemBiasRandomWalkFactor(double dt_s, const ClockModelOptions& options) {
  const double variance = options.inter_system_bias_noise_density_m2_per_s * std::abs(dt_s);
  inverse_sigma_ = 1.0 / std::max(std::sqrt(variance), options.minimum_sigma_m);
}

bool InterSystemBiasRandomWalkFactor::Evaluate(double const* const* parameters, double* residuals,
                                               double** jacobians) const {
  const double bias_i = parameters[0][0], reference_i = parameters[1][0];
  const double bias_j = parameters[2][0], reference_j = parameters[3][0];
  residuals[0] = ((bias_j - reference_j) - (bias_i - reference_i)) * inverse_sigma_;
  if (jacobians) {
    const double signs[4] = {-1.0, 1.0, 1.0, -1.0};
    for (int b = 0; b < 4; ++b) {
      if (jacobians[b]) jacobians[b][0] = signs[b] * inverse_sigma_;
    }
  }
  return true;
}

}  // namespace rfgo::estimator
