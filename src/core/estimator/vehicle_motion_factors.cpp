#include "rfgo/estimator/vehicle_motion_factors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/imu/so3.h"

namespace rfgo::estimator {
namespace {

constexpr int RowMajor = Eigen::RowMajor;

// Fills the Jacobians of rows `selected` (k x 3) of v_odo, scaled per row, into the factor's blocks 0..2.
template <int Rows>
void fillStateJacobians(const OdometerVelocity& odo, const Eigen::Matrix<double, Rows, 3>& selected,
                        const double* orientation_xyzw, double** jacobians) {
  if (jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, Rows, 4, RowMajor>> j(jacobians[0]);
    const Eigen::Matrix<double, Rows, 3> tangent = selected * odo.d_orientation;
    j = imu::tangentToAmbientJacobian<Rows>(tangent, orientation_xyzw);
  }
  if (jacobians[1]) {
    Eigen::Map<Eigen::Matrix<double, Rows, 3, RowMajor>> j(jacobians[1]);
    j = selected * odo.d_velocity;
  }
  if (jacobians[2]) {
    Eigen::Map<Eigen::Matrix<double, Rows, 6, RowMajor>> j(jacobians[2]);
    j.template leftCols<3>().setZero();
    j.template rightCols<3>() = selected * odo.d_gyro_bias;
  }
}

}  // namespace

OdometerVelocity odometerVelocity(const double* orientation_xyzw, const double* velocity_enu, const double* imu_biases,
                                  const OdometerGeometry& geometry) {
  const Eigen::Matrix3d rotation = Eigen::Map<const Eigen::Quaterniond>(orientation_xyzw).normalized().toRotationMatrix();
  const Eigen::Vector3d velocity_body = rotation.transpose() * Eigen::Map<const Eigen::Vector3d>(velocity_enu);
  const Eigen::Vector3d gyro_bias = Eigen::Map<const Eigen::Vector3d>(imu_biases + 3);
  const Eigen::Vector3d angular_rate = geometry.angular_rate_body_rad_per_s - gyro_bias;
  OdometerVelocity odo;
  odo.value = velocity_body + angular_rate.cross(geometry.lever_arm_body_m);
  // (R Exp(d))^T v = Exp(-d) R^T v ~ v_b + v_b x d; d(w x l)/d b_g = -d(w x l)/d w = [l]x.
  odo.d_orientation = imu::skew(velocity_body);
  odo.d_velocity = rotation.transpose();
  odo.d_gyro_bias = imu::skew(geometry.lever_arm_body_m);
  return odo;
}

bool WheelSpeedFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const OdometerVelocity odo = odometerVelocity(parameters[0], parameters[1], parameters[2], geometry_);
  const double scale = parameters[3][0];
  residuals[0] = (odo.value.x() - scale * measured_) * inverse_sigma_;
  if (!jacobians) return true;
  const Eigen::Matrix<double, 1, 3> selected = Eigen::RowVector3d::UnitX() * inverse_sigma_;
  fillStateJacobians<1>(odo, selected, parameters[0], jacobians);
  if (jacobians[3]) jacobians[3][0] = -measured_ * inverse_sigma_;
  return true;
}

bool NonHolonomicFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const OdometerVelocity odo = odometerVelocity(parameters[0], parameters[1], parameters[2], geometry_);
  residuals[0] = odo.value.y() * inverse_sigmas_.x();
  residuals[1] = odo.value.z() * inverse_sigmas_.y();
  if (!jacobians) return true;
  Eigen::Matrix<double, 2, 3> selected = Eigen::Matrix<double, 2, 3>::Zero();
  selected(0, 1) = inverse_sigmas_.x();
  selected(1, 2) = inverse_sigmas_.y();
  fillStateJacobians<2>(odo, selected, parameters[0], jacobians);
  return true;
}

OdometerScaleRandomWalkFactor::OdometerScaleRandomWalkFactor(double interval_s, double random_walk_per_sqrt_s)
    : inverse_sigma_(1.0 / (random_walk_per_sqrt_s * std::sqrt(std::max(interval_s, 1e-3)))) {}

bool OdometerScaleRandomWalkFactor::Evaluate(double const* const* parameters, double* residuals,
                                             double** jacobians) const {
  residuals[0] = (parameters[1][0] - parameters[0][0]) * inverse_sigma_;
  if (jacobians && jacobians[0]) jacobians[0][0] = -inverse_sigma_;
  if (jacobians && jacobians[1]) jacobians[1][0] = inverse_sigma_;
  return true;
}

}  // namespace rfgo::estimator
