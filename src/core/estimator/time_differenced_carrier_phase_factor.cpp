#include "rfgo/estimator/time_differenced_carrier_phase_factor.h"

#include <stdexcept>

namespace rfgo::estimator {

TimeDifferencedCarrierPhaseFactor::TimeDifferencedCarrierPhaseFactor(const GnssMeasurement& previous,
                                                                     const GnssMeasurement& current,
                                                                     const geodesy::LocalEnuFrame& frame,
                                                                     const Eigen::Vector3d& lever_arm_body_m,
                                                                     double sigma_m)
    : satellite_(current.satellite),
      previous_satellite_ecef_m_(previous.satellite_position_ecef_m),
      current_satellite_ecef_m_(current.satellite_position_ecef_m),
      phase_change_m_(current.corrected_carrier_phase_m - previous.corrected_carrier_phase_m),
      sigma_m_(sigma_m),
      antenna_range_(frame, lever_arm_body_m) {
  if (!(sigma_m > 0.0) || !std::isfinite(phase_change_m_)) {
    throw std::invalid_argument("TimeDifferencedCarrierPhaseFactor: needs two phases and a positive sigma");
  }
}

bool TimeDifferencedCarrierPhaseFactor::Evaluate(double const* const* parameters, double* residuals,
                                                 double** jacobians) const {
  Eigen::RowVector3d d_position_i, d_position_j;
  Eigen::Matrix<double, 1, 4> d_orientation_i, d_orientation_j;
  auto wanted = [jacobians](int block) { return jacobians != nullptr && jacobians[block] != nullptr; };
  const double range_i = antenna_range_.rangeM(previous_satellite_ecef_m_, parameters[0], parameters[1],
                                               wanted(0) ? &d_position_i : nullptr, wanted(1) ? &d_orientation_i : nullptr);
  const double range_j = antenna_range_.rangeM(current_satellite_ecef_m_, parameters[3], parameters[4],
                                               wanted(3) ? &d_position_j : nullptr, wanted(4) ? &d_orientation_j : nullptr);
  const double inverse_sigma = 1.0 / sigma_m_;
  const double clock_change_m = parameters[5][0] - parameters[2][0];
  residuals[0] = (phase_change_m_ - (range_j - range_i) - clock_change_m) * inverse_sigma;
  if (!jacobians) return true;
  if (wanted(0)) Eigen::Map<Eigen::RowVector3d>{jacobians[0]} = inverse_sigma * d_position_i;
  if (wanted(1)) Eigen::Map<Eigen::Matrix<double, 1, 4>>{jacobians[1]} = inverse_sigma * d_orientation_i;
  if (wanted(2)) jacobians[2][0] = inverse_sigma;
  if (wanted(3)) Eigen::Map<Eigen::RowVector3d>{jacobians[3]} = -inverse_sigma * d_position_j;
  if (wanted(4)) Eigen::Map<Eigen::Matrix<double, 1, 4>>{jacobians[4]} = -inverse_sigma * d_orientation_j;
  if (wanted(5)) jacobians[5][0] = -inverse_sigma;
  return true;
}

double TimeDifferencedCarrierPhaseFactor::residualMetres(const double* position_i, const double* orientation_i,
                                                         const double* clock_i, const double* position_j,
                                                         const double* orientation_j, const double* clock_j) const {
  double residual = 0.0;
  const double* parameters[] = {position_i, orientation_i, clock_i, position_j, orientation_j, clock_j};
  Evaluate(parameters, &residual, nullptr);
  return residual * sigma_m_;
}

namespace {
constexpr double kIdentityOrientationXyzw[4] = {0.0, 0.0, 0.0, 1.0};  // any orientation: no lever arm
}  // namespace

BodyOriginTimeDifferencedCarrierPhaseFactor::BodyOriginTimeDifferencedCarrierPhaseFactor(
    const TimeDifferencedCarrierPhaseFactor* factor)
    : factor_(factor) {
  if (!factor_->leverArmIsZero()) {
    throw std::invalid_argument("BodyOriginTimeDifferencedCarrierPhaseFactor: the factor has a lever arm");
  }
}

bool BodyOriginTimeDifferencedCarrierPhaseFactor::Evaluate(double const* const* parameters, double* residuals,
                                                           double** jacobians) const {
  const double* full_parameters[] = {parameters[0], kIdentityOrientationXyzw, parameters[1],
                                     parameters[2], kIdentityOrientationXyzw, parameters[3]};
  if (!jacobians) return factor_->Evaluate(full_parameters, residuals, nullptr);
  double* full_jacobians[] = {jacobians[0], nullptr, jacobians[1], jacobians[2], nullptr, jacobians[3]};
  return factor_->Evaluate(full_parameters, residuals, full_jacobians);
}

}  // namespace rfgo::estimator
