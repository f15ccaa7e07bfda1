#pragma once
/// @file doppler_factor.h
/// DopplerFactor: constrains a keyframe's velocity (and, through the line of sight and the lever arm, its
/// position, orientation and gyro bias) and the receiver clock drift by one Doppler-derived range rate.
///
///   r = ( rate_corrected - ( rate(p_sat, v_sat, p_ant, v_ant) + drift_m_per_s ) ) / sigma
/// with rate = gnss::modelledRangeRateMPerS (observation_model.h), rate_corrected the measurement's
/// corrected range rate (Doppler range rate + satellite clock drift), and the antenna state
///   p_ant = p + R l,   v_ant = v + R (omega x l),   omega = omega_measured - b_g
/// for the lever arm l (body frame) and the body angular rate omega at the epoch. At 0.5 rad/s a 1 m lever
/// arm moves the antenna 0.5 m/s relative to the body, against a Doppler sigma of about 0.1 m/s.
/// Parameter blocks: position p [3] (ENU, m), orientation q [4] (body to ENU, x y z w), velocity v [3]
/// (ENU, m/s), IMU biases [6] (accelerometer [m/s^2], gyro [rad/s]; only the gyro bias enters), clock drift
/// [1] (m/s). Residual: 1.

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/gnss_measurement.h"

namespace rfgo::estimator {

class DopplerFactor final : public ceres::SizedCostFunction<1, 3, 4, 3, 6, 1> {
 public:
  /// @param lever_arm_body_m  GNSS antenna in the body frame [m]
  /// @param measured_angular_rate_body_rad_per_s  gyro reading (body frame) at the epoch, bias not removed [rad/s]
  DopplerFactor(const GnssMeasurement& measurement, const geodesy::LocalEnuFrame& frame,
                const Eigen::Vector3d& lever_arm_body_m = Eigen::Vector3d::Zero(),
                const Eigen::Vector3d& measured_angular_rate_body_rad_per_s = Eigen::Vector3d::Zero());

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  /// Unwhitened residual [m/s] at the given blocks (same order as the parameter blocks).
  double residualMetresPerSecond(const double* position_enu, const double* orientation_xyzw, const double* velocity_enu,
                                 const double* imu_biases, const double* drift) const;
  /// The antenna is at the body origin: the residual depends on neither the orientation nor the gyro bias.
  bool leverArmIsZero() const { return lever_arm_is_zero_; }

 private:
  GnssMeasurement measurement_;
  Eigen::Vector3d origin_ecef_m_;
  Eigen::Matrix3d enu_to_ecef_;
  Eigen::Vector3d lever_arm_body_m_;
  Eigen::Vector3d measured_angular_rate_body_rad_per_s_;
  bool lever_arm_is_zero_;
};

}  // namespace rfgo::estimator
