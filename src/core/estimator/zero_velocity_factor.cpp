#include "rfgo/estimator/zero_velocity_factor.h"

#include <Eigen/Geometry>

#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/imu/so3.h"

namespace rfgo::estimator {

bool ZeroVelocityFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  for (int i = 0; i < 3; ++i) residuals[i] = parameters[0][i] * inverse_sigma_;
  if (jacobians && jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> jacobian(jacobians[0]);
    jacobian = Eigen::Matrix3d::Identity() * inverse_sigma_;
  }
  return true;
}

bool ZeroRotationFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::Quaterniond q_i = Eigen::Map<const Eigen::Quaterniond>(parameters[0]).normalized();
  const Eigen::Quaterniond q_j = Eigen::Map<const Eigen::Quaterniond>(parameters[1]).normalized();
  const Eigen::Quaterniond relative = q_i.conjugate() * q_j;
  const Eigen::Vector3d rotation = imu::quaternionLog(relative);
  Eigen::Map<Eigen::Vector3d> residual(residuals);
  residual = rotation * inverse_sigma_;
  if (!jacobians) return true;
  // Log((R_i Exp(d_i))^T R_j Exp(d_j)) = r - Jr^-1(r) R_ij^T d_i + Jr^-1(r) d_j to first order.
  const Eigen::Matrix3d jr_inverse = imu::rightJacobianInverse(rotation);
  using RowMajor34 = Eigen::Matrix<double, 3, 4, Eigen::RowMajor>;
  if (jacobians[0]) {
    const Eigen::Matrix3d tangent = -inverse_sigma_ * jr_inverse * relative.toRotationMatrix().transpose();
    Eigen::Map<RowMajor34> jacobian(jacobians[0]);
    jacobian = imu::tangentToAmbientJacobian<3>(tangent, q_i.coeffs().data());
  }
  if (jacobians[1]) {
    const Eigen::Matrix3d tangent = inverse_sigma_ * jr_inverse;
    Eigen::Map<RowMajor34> jacobian(jacobians[1]);
    jacobian = imu::tangentToAmbientJacobian<3>(tangent, q_j.coeffs().data());
  }
  return true;
}

}  // namespace rfgo::estimator
