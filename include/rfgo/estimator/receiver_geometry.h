#pragma once
/// @file receiver_geometry.h
/// Geometry of the receiver states shared by the GNSS factors: the rotation of the body-frame lever arm and
/// the modelled range to the antenna of a keyframe. The range, range rate and Sagnac term are
/// gnss/observation_model.h's.

#include <Eigen/Core>

#include "rfgo/common/geodesy.h"

namespace rfgo::estimator {

/// Rotates a body-frame vector by a unit quaternion stored as (x, y, z, w), and the 3x4 derivative of the
/// rotated vector with respect to the four stored coefficients (valid on the unit sphere).
Eigen::Vector3d rotateByQuaternion(const double* quaternion_xyzw, const Eigen::Vector3d& vector_body,
                                   Eigen::Matrix<double, 3, 4>* derivative_xyzw = nullptr);

/// The modelled range (gnss::modelledRangeM: distance + Sagnac) from a satellite to the antenna of a keyframe,
///   p_antenna_ecef = origin_ecef + R_enu_to_ecef ( p_enu + R(q) lever_arm_body ),
/// with its derivatives with respect to the position block (ENU) and the four stored orientation coefficients.
/// Used by the pseudorange and the time-differenced carrier-phase factors.
class AntennaRange {
 public:
  AntennaRange(const geodesy::LocalEnuFrame& frame, const Eigen::Vector3d& lever_arm_body_m);

  /// The range [m]; `d_position` (d range / d p_enu) and `d_orientation` (d range / d q) when not null.
  double rangeM(const Eigen::Vector3d& satellite_ecef_m, const double* position_enu, const double* orientation_xyzw,
                Eigen::RowVector3d* d_position, Eigen::Matrix<double, 1, 4>* d_orientation) const;
  /// The antenna is at the body origin: the range does not depend on the orientation.
  bool leverArmIsZero() const { return lever_arm_is_zero_; }

 private:
  Eigen::Vector3d origin_ecef_m_;
  Eigen::Matrix3d enu_to_ecef_;
  Eigen::Vector3d lever_arm_body_m_;
  bool lever_arm_is_zero_;
};

}  // namespace rfgo::estimator
