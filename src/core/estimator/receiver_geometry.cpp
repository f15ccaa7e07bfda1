#include "rfgo/estimator/receiver_geometry.h"

#include <Eigen/Geometry>

namespace rfgo::estimator {

Eigen::Vector3d rotateByQuaternion(const double* quaternion_xyzw, const Eigen::Vector3d& vector_body,
                                   Eigen::Matrix<double, 3, 4>* derivative_xyzw) {
  const Eigen::Vector3d v(quaternion_xyzw[0], quaternion_xyzw[1], quaternion_xyzw[2]);
  const double w = quaternion_xyzw[3];
  const Eigen::Vector3d& l = vector_body;
  // R(q) l = (w^2 - v.v) l + 2 (v.l) v + 2 w (v x l), exact for unit quaternions.
  const Eigen::Vector3d rotated = (w * w - v.dot(v)) * l + 2.0 * v.dot(l) * v + 2.0 * w * v.cross(l);
  if (derivative_xyzw) {
    Eigen::Matrix3d l_cross;
    l_cross << 0.0, -l.z(), l.y(), l.z(), 0.0, -l.x(), -l.y(), l.x(), 0.0;
    derivative_xyzw->leftCols<3>() = -2.0 * l * v.transpose() + 2.0 * v.dot(l) * Eigen::Matrix3d::Identity() +
                                     2.0 * v * l.transpose() - 2.0 * w * l_cross;
    derivative_xyzw->col(3) = 2.0 * w * l + 2.0 * v.cross(l);
  }
  return rotated;
}

}  // namespace rfgo::estimator
