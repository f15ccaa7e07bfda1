#include "rfgo/estimator/receiver_geometry.h"

#include <Eigen/Geometry>

#include "rfgo/gnss/observation_model.h"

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

AntennaRange::AntennaRange(const geodesy::LocalEnuFrame& frame, const Eigen::Vector3d& lever_arm_body_m)
    : origin_ecef_m_(frame.originEcef()),
      enu_to_ecef_(frame.ecefToEnuRotation().transpose()),
      lever_arm_body_m_(lever_arm_body_m),
      lever_arm_is_zero_(lever_arm_body_m.isZero(0.0)) {}

double AntennaRange::rangeM(const Eigen::Vector3d& satellite_ecef_m, const double* position_enu,
                            const double* orientation_xyzw, Eigen::RowVector3d* d_position,
                            Eigen::Matrix<double, 1, 4>* d_orientation) const {
  Eigen::Matrix<double, 3, 4> lever_derivative = Eigen::Matrix<double, 3, 4>::Zero();
  const Eigen::Vector3d lever_enu =
      lever_arm_is_zero_ ? Eigen::Vector3d::Zero()
                         : rotateByQuaternion(orientation_xyzw, lever_arm_body_m_, d_orientation ? &lever_derivative : nullptr);
  const Eigen::Vector3d antenna_ecef =
      origin_ecef_m_ + enu_to_ecef_ * (Eigen::Map<const Eigen::Vector3d>(position_enu) + lever_enu);
  Eigen::Vector3d range_gradient;
  const double range = gnss::modelledRangeM(satellite_ecef_m, antenna_ecef, &range_gradient);
  if (d_position || d_orientation) {
    const Eigen::RowVector3d d_enu = range_gradient.transpose() * enu_to_ecef_;
    if (d_position) *d_position = d_enu;
    if (d_orientation) *d_orientation = d_enu * lever_derivative;
  }
  return range;
}

}  // namespace rfgo::estimator
