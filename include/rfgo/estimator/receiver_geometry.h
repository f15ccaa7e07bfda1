#pragma once
/// @file receiver_geometry.h
/// Geometry of the receiver states shared by the GNSS factors: the rotation of the body-frame lever arm.
/// The range, range rate and Sagnac term are gnss/observation_model.h's.

#include <Eigen/Core>

namespace rfgo::estimator {

/// Rotates a body-frame vector by a unit quaternion stored as (x, y, z, w), and the 3x4 derivative of the
/// rotated vector with respect to the four stored coefficients (valid on the unit sphere).
Eigen::Vector3d rotateByQuaternion(const double* quaternion_xyzw, const Eigen::Vector3d& vector_body,
                                   Eigen::Matrix<double, 3, 4>* derivative_xyzw = nullptr);

}  // namespace rfgo::estimator
