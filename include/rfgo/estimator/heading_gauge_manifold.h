#pragma once
/// @file heading_gauge_manifold.h
/// An orientation manifold that holds the heading: a gauge for the window of a vehicle at rest whose yaw is
/// unknown.
///
/// At a standstill with the heading not yet observed, one rotation of the whole window about the vertical
/// changes no measurement: GNSS sees positions and velocities only, gravity is vertical, and the IMU and
/// zero-rotation factors see relative rotations. The yaw is held only by the prior (sigma pi) and by the
/// GNSS and accelerometer noise of the standing keyframes, a shallow valley along which Levenberg-Marquardt
/// creeps by tenths of a degree per iteration until the iteration cap (docs/estimator.md, "Standstill").
/// Putting one keyframe's orientation on this manifold removes that direction: each step may tilt it, about
/// the ENU east and north axes, but not turn it about the ENU up axis (steps composed over the iterations turn
/// it by a second-order amount, about tilt^2 / 2: the tilt steps at rest are milliradians).
///
/// Storage as imu::OrientationManifold: q[4] = (x, y, z, w), body to ENU. Tangent: a rotation vector
/// (east, north) [rad] in the ENU frame, applied on the left:
///   Plus(q, d) = Exp([d_e, d_n, 0]) (x) q,      Minus(q2, q1) = the east, north part of Log(q2 (x) q1^-1).
/// The jacobians are those of imu::OrientationManifold (right perturbation t = R^T [d_e, d_n, 0]):
///   PlusJacobian = P_right(q) R^T E,  MinusJacobian = E^T R M_right(q),  E = [e_east e_north] (3 x 2),
/// so that the factors' ambient jacobians (J_tangent M_right, imu/orientation_manifold.h) work unchanged.

#include <ceres/manifold.h>

namespace rfgo::estimator {

class HeadingGaugeManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 4; }
  int TangentSize() const override { return 2; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace rfgo::estimator
