#include "rfgo/estimator/doppler_factor.h"

#include "rfgo/gnss/observation_model.h"

namespace rfgo::estimator {

DopplerFactor::DopplerFactor(const GnssMeasurement& measurement, const geodesy::LocalEnuFrame& frame)
    : measurement_(measurement),
      origin_ecef_m_(frame.originEcef()),
      enu_to_ecef_(frame.ecefToEnuRotation().transpose()) {}

bool DopplerFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> position_enu(parameters[0]);
  const Eigen::Map<const Eigen::Vector3d> velocity_enu(parameters[1]);
  const double drift_m_per_s = parameters[2][0];
  const Eigen::Vector3d receiver_ecef = origin_ecef_m_ + enu_to_ecef_ * position_enu;
  const Eigen::Vector3d receiver_velocity_ecef = enu_to_ecef_ * velocity_enu;
  Eigen::Vector3d gradient_position, gradient_velocity;
  const double rate = gnss::modelledRangeRateMPerS(measurement_.satellite_position_ecef_m,
                                                   measurement_.satellite_velocity_ecef_m_per_s, receiver_ecef,
                                                   receiver_velocity_ecef, &gradient_position, &gradient_velocity);
  const double inverse_sigma = 1.0 / measurement_.range_rate_sigma_m_per_s;
  residuals[0] = (measurement_.corrected_range_rate_m_per_s - (rate + drift_m_per_s)) * inverse_sigma;
  if (jacobians) {
    if (jacobians[0]) {
      Eigen::Map<Eigen::RowVector3d>{jacobians[0]} = -inverse_sigma * gradient_position.transpose() * enu_to_ecef_;
    }
    if (jacobians[1]) {
      Eigen::Map<Eigen::RowVector3d>{jacobians[1]} = -inverse_sigma * gradient_velocity.transpose() * enu_to_ecef_;
    }
    if (jacobians[2]) jacobians[2][0] = -inverse_sigma;
  }
  return true;
}

double DopplerFactor::residualMetresPerSecond(const double* position_enu, const double* velocity_enu,
                                              const double* drift) const {
  double residual = 0.0;
  const double* parameters[] = {position_enu, velocity_enu, drift};
  Evaluate(parameters, &residual, nullptr);
  return residual * measurement_.range_rate_sigma_m_per_s;
}

}  // namespace rfgo::estimator
