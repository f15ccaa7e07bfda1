#include "rfgo/estimator/doppler_factor.h"

#include <Eigen/Geometry>

#include "rfgo/estimator/receiver_geometry.h"
#include "rfgo/gnss/observation_model.h"
#include "rfgo/imu/so3.h"

namespace rfgo::estimator {
namespace {

using imu::skew;

}  // namespace

DopplerFactor::DopplerFactor(const GnssMeasurement& measurement, const geodesy::LocalEnuFrame& frame,
                             const Eigen::Vector3d& lever_arm_body_m,
                             const Eigen::Vector3d& measured_angular_rate_body_rad_per_s)
    : measurement_(measurement),
      origin_ecef_m_(frame.originEcef()),
      enu_to_ecef_(frame.ecefToEnuRotation().transpose()),
      lever_arm_body_m_(lever_arm_body_m),
      measured_angular_rate_body_rad_per_s_(measured_angular_rate_body_rad_per_s),
      lever_arm_is_zero_(lever_arm_body_m.isZero(0.0)) {}

bool DopplerFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> position_enu(parameters[0]);
  const double* orientation_xyzw = parameters[1];
  const Eigen::Map<const Eigen::Vector3d> velocity_enu(parameters[2]);
  const Eigen::Map<const Eigen::Vector3d> gyro_bias(parameters[3] + 3);
  const double drift_m_per_s = parameters[4][0];

  // Antenna position and velocity: p + R l and v + R (omega x l) (p and v without a lever arm).
  Eigen::Matrix<double, 3, 4> lever_derivative = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Matrix<double, 3, 4> rotation_velocity_derivative = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Vector3d lever_enu = Eigen::Vector3d::Zero(), rotation_velocity_enu = Eigen::Vector3d::Zero();
  if (!lever_arm_is_zero_) {
    const Eigen::Vector3d angular_rate = measured_angular_rate_body_rad_per_s_ - gyro_bias;
    const Eigen::Vector3d rotation_velocity_body = angular_rate.cross(lever_arm_body_m_);
    lever_enu = rotateByQuaternion(orientation_xyzw, lever_arm_body_m_, &lever_derivative);
    rotation_velocity_enu = rotateByQuaternion(orientation_xyzw, rotation_velocity_body, &rotation_velocity_derivative);
  }
  const Eigen::Vector3d receiver_ecef = origin_ecef_m_ + enu_to_ecef_ * (position_enu + lever_enu);
  const Eigen::Vector3d receiver_velocity_ecef = enu_to_ecef_ * (velocity_enu + rotation_velocity_enu);

  Eigen::Vector3d gradient_position, gradient_velocity;
  const double rate = gnss::modelledRangeRateMPerS(measurement_.satellite_position_ecef_m,
                                                   measurement_.satellite_velocity_ecef_m_per_s, receiver_ecef,
                                                   receiver_velocity_ecef, &gradient_position, &gradient_velocity);
  const double inverse_sigma = 1.0 / measurement_.range_rate_sigma_m_per_s;
  residuals[0] = (measurement_.corrected_range_rate_m_per_s - (rate + drift_m_per_s)) * inverse_sigma;
  if (!jacobians) return true;
  const Eigen::RowVector3d position_row = -inverse_sigma * gradient_position.transpose() * enu_to_ecef_;
  const Eigen::RowVector3d velocity_row = -inverse_sigma * gradient_velocity.transpose() * enu_to_ecef_;
  if (jacobians[0]) Eigen::Map<Eigen::RowVector3d>{jacobians[0]} = position_row;
  if (jacobians[1]) {
    Eigen::Map<Eigen::RowVector4d>{jacobians[1]} =
        position_row * lever_derivative + velocity_row * rotation_velocity_derivative;
  }
  if (jacobians[2]) Eigen::Map<Eigen::RowVector3d>{jacobians[2]} = velocity_row;
  if (jacobians[3]) {
    // d (omega x l) / d b_g = d (-[l]x omega) / d b_g = [l]x, rotated by R (zero without a lever arm).
    Eigen::Map<Eigen::Matrix<double, 1, 6>> bias_row(jacobians[3]);
    bias_row.setZero();
    if (!lever_arm_is_zero_) {
      const Eigen::Quaterniond rotation(orientation_xyzw[3], orientation_xyzw[0], orientation_xyzw[1], orientation_xyzw[2]);
      bias_row.tail<3>() = velocity_row * rotation.normalized().toRotationMatrix() * skew(lever_arm_body_m_);
    }
  }
  if (jacobians[4]) jacobians[4][0] = -inverse_sigma;
  return true;
}

double DopplerFactor::residualMetresPerSecond(const double* position_enu, const double* orientation_xyzw,
                                              const double* velocity_enu, const double* imu_biases,
                                              const double* drift) const {
  double residual = 0.0;
  const double* parameters[] = {position_enu, orientation_xyzw, velocity_enu, imu_biases, drift};
  Evaluate(parameters, &residual, nullptr);
  return residual * measurement_.range_rate_sigma_m_per_s;
}

}  // namespace rfgo::estimator
