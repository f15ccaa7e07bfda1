#pragma once
/// @file vehicle_motion_factors.h
/// What a wheeled vehicle knows about its own motion, as factors on one keyframe (docs/estimator.md, "Vehicle
/// constraints"). Both constrain the velocity of the odometer's reference point in the body frame,
///   v_odo = R^T v + (w_meas - b_g) x l_odo
/// (R, v: the keyframe's orientation body -> ENU and ENU velocity; w_meas: the gyro at the keyframe, body frame;
/// b_g: the keyframe's gyro bias; l_odo: the odometer in the body frame, vehicle.odometer_lever_arm_body_m):
///   - WheelSpeedFactor:     r = (e_x . v_odo - s * m) / sigma          (1 residual)
///     m: the measured forward speed, s: the odometer scale (true = s * measured), a keyframe block;
///   - NonHolonomicFactor:   r = (e_y . v_odo / sigma_lateral, e_z . v_odo / sigma_vertical)   (2 residuals)
///     the vehicle neither slides sideways nor lifts off; sigma_lateral grows in turns to allow for slip;
///   - OdometerScaleRandomWalkFactor between consecutive keyframes: r = (s_j - s_i) / (q sqrt(dt)).
/// Parameter blocks: orientation q [4] (x, y, z, w; right perturbation, imu/orientation_manifold.h), velocity v [3]
/// (ENU, m/s), IMU biases [6] (accel, gyro), odometer scale s [1].

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

namespace rfgo::estimator {

/// The odometer's geometry and the gyro reading at the keyframe, shared by the two factors.
struct OdometerGeometry {
  Eigen::Vector3d lever_arm_body_m = Eigen::Vector3d::Zero();          ///< l_odo
  Eigen::Vector3d angular_rate_body_rad_per_s = Eigen::Vector3d::Zero();  ///< w_meas (IMU rotated to the body)
};

/// v_odo at the state, with its Jacobians with respect to the right orientation perturbation, the velocity and
/// the gyro bias (each 3x3).
struct OdometerVelocity {
  Eigen::Vector3d value;
  Eigen::Matrix3d d_orientation, d_velocity, d_gyro_bias;
};
OdometerVelocity odometerVelocity(const double* orientation_xyzw, const double* velocity_enu, const double* imu_biases,
                                  const OdometerGeometry& geometry);

class WheelSpeedFactor final : public ceres::SizedCostFunction<1, 4, 3, 6, 1> {
 public:
  WheelSpeedFactor(double measured_speed_m_per_s, double speed_std_m_per_s, const OdometerGeometry& geometry)
      : measured_(measured_speed_m_per_s), inverse_sigma_(1.0 / speed_std_m_per_s), geometry_(geometry) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;
  double measuredSpeed() const { return measured_; }
  double sigma() const { return 1.0 / inverse_sigma_; }

 private:
  double measured_;
  double inverse_sigma_;
  OdometerGeometry geometry_;
};

class NonHolonomicFactor final : public ceres::SizedCostFunction<2, 4, 3, 6> {
 public:
  NonHolonomicFactor(double lateral_std_m_per_s, double vertical_std_m_per_s, const OdometerGeometry& geometry)
      : inverse_sigmas_(1.0 / lateral_std_m_per_s, 1.0 / vertical_std_m_per_s), geometry_(geometry) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;
  double lateralSigma() const { return 1.0 / inverse_sigmas_.x(); }

 private:
  Eigen::Vector2d inverse_sigmas_;
  OdometerGeometry geometry_;
};

class OdometerScaleRandomWalkFactor final : public ceres::SizedCostFunction<1, 1, 1> {
 public:
  /// `random_walk_per_sqrt_s`: q [1/sqrt(s)]; `interval_s`: dt between the keyframes [s].
  OdometerScaleRandomWalkFactor(double interval_s, double random_walk_per_sqrt_s);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  double inverse_sigma_;
};

}  // namespace rfgo::estimator
