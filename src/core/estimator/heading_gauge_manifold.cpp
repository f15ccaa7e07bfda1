#include "rfgo/estimator/heading_gauge_manifold.h"

#include <Eigen/Geometry>

#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/imu/so3.h"

namespace rfgo::estimator {
namespace {

using RowMajor4x3 = Eigen::Matrix<double, 4, 3, Eigen::RowMajor>;

Eigen::Quaterniond unitQuaternion(const double* xyzw) { return Eigen::Map<const Eigen::Quaterniond>(xyzw).normalized(); }

}  // namespace

bool HeadingGaugeManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  const Eigen::Vector3d tilt_enu_rad(delta[0], delta[1], 0.0);
  Eigen::Map<Eigen::Quaterniond> result(x_plus_delta);
  result = (imu::quaternionExp(tilt_enu_rad) * unitQuaternion(x)).normalized();
  return true;
}

bool HeadingGaugeManifold::PlusJacobian(const double* x, double* jacobian) const {
  // Exp(phi) q = q Exp(R^T phi): the right-perturbation jacobian times R^T on the east and north columns.
  RowMajor4x3 right_plus_jacobian;
  const imu::OrientationManifold right;
  right.PlusJacobian(x, right_plus_jacobian.data());
  const Eigen::Matrix3d body_from_enu = unitQuaternion(x).toRotationMatrix().transpose();
  Eigen::Map<Eigen::Matrix<double, 4, 2, Eigen::RowMajor>> plus_jacobian(jacobian);
  plus_jacobian = right_plus_jacobian * body_from_enu.leftCols<2>();
  return true;
}

bool HeadingGaugeManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  const Eigen::Vector3d rotation_enu_rad = imu::quaternionLog(unitQuaternion(y) * unitQuaternion(x).conjugate());
  y_minus_x[0] = rotation_enu_rad.x();
  y_minus_x[1] = rotation_enu_rad.y();
  return true;
}

bool HeadingGaugeManifold::MinusJacobian(const double* x, double* jacobian) const {
  const Eigen::Matrix3d enu_from_body = unitQuaternion(x).toRotationMatrix();
  Eigen::Map<Eigen::Matrix<double, 2, 4, Eigen::RowMajor>> minus_jacobian(jacobian);
  minus_jacobian = (enu_from_body * imu::orientationMinusJacobian(x)).topRows<2>();
  return true;
}

}  // namespace rfgo::estimator
