#include "rfgo/estimator/body_origin_antenna_factors.h"

#include <stdexcept>

namespace rfgo::estimator {
namespace {
// The unused slots: any orientation and gyro bias give the same result without a lever arm.
constexpr double kIdentityOrientationXyzw[4] = {0.0, 0.0, 0.0, 1.0};
constexpr double kZeroImuBiases[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
}  // namespace

BodyOriginPseudorangeFactor::BodyOriginPseudorangeFactor(const PseudorangeFactor* factor) : factor_(factor) {
  if (!factor_->leverArmIsZero()) throw std::invalid_argument("BodyOriginPseudorangeFactor: the factor has a lever arm");
}

bool BodyOriginPseudorangeFactor::Evaluate(double const* const* parameters, double* residuals,
                                           double** jacobians) const {
  const double* full_parameters[] = {parameters[0], kIdentityOrientationXyzw, parameters[1]};
  if (!jacobians) return factor_->Evaluate(full_parameters, residuals, nullptr);
  double* full_jacobians[] = {jacobians[0], nullptr, jacobians[1]};
  return factor_->Evaluate(full_parameters, residuals, full_jacobians);
}

BodyOriginDopplerFactor::BodyOriginDopplerFactor(const DopplerFactor* factor) : factor_(factor) {
  if (!factor_->leverArmIsZero()) throw std::invalid_argument("BodyOriginDopplerFactor: the factor has a lever arm");
}

bool BodyOriginDopplerFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const double* full_parameters[] = {parameters[0], kIdentityOrientationXyzw, parameters[1], kZeroImuBiases,
                                     parameters[2]};
  if (!jacobians) return factor_->Evaluate(full_parameters, residuals, nullptr);
  double* full_jacobians[] = {jacobians[0], nullptr, jacobians[1], nullptr, jacobians[2]};
  return factor_->Evaluate(full_parameters, residuals, full_jacobians);
}

}  // namespace rfgo::estimator
