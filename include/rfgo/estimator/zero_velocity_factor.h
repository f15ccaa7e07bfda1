#pragma once
/// @file zero_velocity_factor.h
/// Standstill constraints for keyframes at which the IMU shows a vehicle at rest:
///   - ZeroVelocityFactor on one keyframe:            r = v / sigma_v                         (3 residuals)
///   - ZeroRotationFactor between two such keyframes:  r = Log(R_i^T R_j) / sigma_theta        (3 residuals)
/// The zero-velocity factor keeps a standing receiver from drifting on IMU noise and biases (and makes the
/// accelerometer bias and tilt observable against gravity); the zero-rotation link pins the gyro bias, so
/// that the unobservable yaw of a vehicle aligned at rest does not wander until motion makes it observable.
/// Parameter blocks: velocity v [3] (ENU, m/s); orientations q_i, q_j [4] (x, y, z, w, body to ENU, right
/// perturbation: imu/orientation_manifold.h).

#include <ceres/sized_cost_function.h>

namespace rfgo::estimator {

class ZeroVelocityFactor final : public ceres::SizedCostFunction<3, 3> {
 public:
  explicit ZeroVelocityFactor(double velocity_std_m_per_s) : inverse_sigma_(1.0 / velocity_std_m_per_s) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  double inverse_sigma_;
};

class ZeroRotationFactor final : public ceres::SizedCostFunction<3, 4, 4> {
 public:
  explicit ZeroRotationFactor(double rotation_std_rad) : inverse_sigma_(1.0 / rotation_std_rad) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  double inverse_sigma_;
};

}  // namespace rfgo::estimator
