#pragma once
/// @file vehicle_trajectory.h
/// A smooth ground-vehicle trajectory: position as a jerk-penalized cubic spline, attitude of a car
/// (heading along the velocity but for an optional side slip in turns, pitch from the slope, zero roll), and from it the true
/// IMU outputs (specific force and angular rate in the body frame, Earth rotation included).
///
/// Frames: the body frame is forward-left-up (FLU, REP-103), as everywhere in rfgo; attitudes are body ->
/// local-level ENU at the vehicle's own position (not the fixed tangent plane of the trajectory origin).
/// Heading is clockwise from north, pitch positive nose up, roll positive right side down (the aerospace
/// Z-Y-X Euler angles of the forward-right-down axes w.r.t. NED).

#include <Eigen/Core>

#include <vector>

#include "rfgo/common/geodesy.h"
#include "rfgo/sim/smoothing_spline.h"

namespace rfgo::sim {

struct VehicleTrajectoryOptions {
  /// Position spline: knot spacing [s] and white-jerk PSD [m^2/s^5].
  SmoothingSplineOptions position_spline{0.5, 2.0};
  double position_std_m = 0.02;                 ///< 1-sigma of the input positions (the fit's weight)
  double attitude_sample_interval_s = 0.1;      ///< how densely heading/pitch are sampled from the course
  SmoothingSplineOptions heading_spline{0.25, 1.0};  ///< heading spline: knots [s], jerk PSD [rad^2/s^5]
  SmoothingSplineOptions pitch_spline{0.5, 0.01};    ///< pitch spline (the road slope changes slowly)
  double course_std_rad = 0.002;                ///< how tightly heading follows the course when moving
  double full_weight_speed_m_per_s = 3.0;       ///< below it the course weight falls as (v / this)^4 and the attitude is not held from it
  double minimum_speed_m_per_s = 0.3;           ///< below it the course is ignored and attitude is held
  double hold_speed_m_per_s = 1.0;              ///< the held attitude is the last course at or above this speed
  double held_attitude_std_rad = 0.05;          ///< weight of the held heading/pitch while (nearly) stopped
  double default_heading_rad = 0.0;             ///< heading used if the vehicle never moves
  /// Side slip in turns: the nose points into the turn by this angle per m/s^2 of lateral acceleration, so the
  /// velocity has a body-lateral component (what the non-holonomic constraint must allow) [rad per m/s^2].
  double side_slip_rad_per_m_per_s2 = 0.0;
};

/// Everything known about the vehicle at one instant.
struct VehicleState {
  double time_s = 0.0;                          ///< GPST seconds since the GPS epoch
  geodesy::Geodetic geodetic;
  Eigen::Vector3d position_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ecef_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_ecef_m_per_s2 = Eigen::Vector3d::Zero();  ///< d^2/dt^2 of the ECEF position
  Eigen::Vector3d position_enu_m = Eigen::Vector3d::Zero();  ///< in the trajectory's fixed tangent frame
  Eigen::Vector3d velocity_enu_m_per_s = Eigen::Vector3d::Zero();  ///< in the local-level ENU frame
  double heading_rad = 0.0;   ///< clockwise from north
  double pitch_rad = 0.0;     ///< nose up positive
  double roll_rad = 0.0;      ///< always 0 for this vehicle model
  Eigen::Matrix3d rotation_enu_body = Eigen::Matrix3d::Identity();   ///< body (FLU) -> local ENU
  Eigen::Matrix3d rotation_ecef_body = Eigen::Matrix3d::Identity();  ///< body (FLU) -> ECEF
  Eigen::Vector3d angular_rate_body_rad_per_s = Eigen::Vector3d::Zero();    ///< true gyro: omega_ib^b
  Eigen::Vector3d specific_force_body_m_per_s2 = Eigen::Vector3d::Zero();   ///< true accelerometer: f^b
};

class VehicleTrajectory {
 public:
  VehicleTrajectory() = default;

  /// Fits a smooth trajectory to positions given in the tangent frame `frame` at ascending GPST times
  /// [s since the GPS epoch]. Throws std::invalid_argument on fewer than 4 positions or unsorted times.
  static VehicleTrajectory fitToPositions(const geodesy::LocalEnuFrame& frame, const std::vector<double>& times_s,
                                          const std::vector<Eigen::Vector3d>& positions_enu_m,
                                          const VehicleTrajectoryOptions& options = {});

  /// The state at a time (inside [startTime, endTime]; outside, the boundary pieces are extended).
  VehicleState state(double time_s) const;

  double startTime() const { return reference_time_s_ + position_spline_.startTime(); }
  double endTime() const { return reference_time_s_ + position_spline_.endTime(); }
  const geodesy::LocalEnuFrame& frame() const { return frame_; }

 private:
  geodesy::LocalEnuFrame frame_;
  double reference_time_s_ = 0.0;      ///< splines run on time - reference (keeps their arithmetic exact)
  UniformCubicSpline position_spline_;  ///< tangent-frame ENU position [m]
  UniformCubicSpline heading_spline_;   ///< unwrapped heading [rad]
  UniformCubicSpline pitch_spline_;     ///< pitch [rad]
};

/// Rotation body (FLU) -> local ENU for heading (clockwise from north), pitch (nose up) and roll (right down).
Eigen::Matrix3d enuFromBodyRotation(double heading_rad, double pitch_rad, double roll_rad);

/// Rotation local ENU -> ECEF at a geodetic position (the transpose of geodesy::ecefToEnuRotation).
Eigen::Matrix3d ecefFromEnuRotation(const geodesy::Geodetic& position);

}  // namespace rfgo::sim
