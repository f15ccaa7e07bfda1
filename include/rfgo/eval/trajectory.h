#pragma once
/// @file trajectory.h
/// A time-stamped trajectory as rfgo_eval and the simulator exchange it: positions always, velocity,
/// attitude and standard deviations when known. See docs/formats.md for the file formats.
///
/// Conventions: velocities and position standard deviations are in the local-level ENU frame at the
/// point; the attitude is body (forward-left-up, REP-103) -> local-level ENU; attitude standard deviations
/// are roll, pitch, heading (aerospace Euler angles: heading clockwise from north, pitch nose up, roll right
/// side down).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "rfgo/common/geodesy.h"
#include "rfgo/gnss/gnss_time.h"

namespace rfgo::eval {

struct TrajectoryPoint {
  gnss::GnssTime time;                                       ///< GPST
  Eigen::Vector3d position_ecef_m = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> velocity_enu_m_per_s;       ///< local-level ENU [m/s]
  std::optional<Eigen::Quaterniond> attitude_enu_body;       ///< body FLU -> local ENU
  std::optional<Eigen::Vector3d> position_std_enu_m;         ///< 1-sigma E, N, U [m]
  std::optional<Eigen::Vector3d> velocity_std_enu_m_per_s;   ///< 1-sigma E, N, U [m/s]
  std::optional<Eigen::Vector3d> attitude_std_rad;           ///< 1-sigma roll, pitch, heading [rad]
  std::optional<double> position_covariance_east_north_m2;   ///< E-N covariance [m^2] (with position_std_enu_m)
  std::optional<double> horizontal_protection_level_m;       ///< [m]
  std::optional<double> vertical_protection_level_m;         ///< [m]
  std::vector<double> extra_values;                          ///< one per Trajectory::extra_columns (NaN = absent)
};

struct Trajectory {
  std::string name;                          ///< method or file name, used in tables and legends
  std::optional<geodesy::Geodetic> enu_origin;  ///< tangent-frame origin the file declared (ENU columns)
  std::vector<std::string> extra_columns;    ///< names of additional per-point values (e.g. true IMU biases)
  std::vector<TrajectoryPoint> points;       ///< ascending time
};

/// Roll (right side down), pitch (nose up) and heading (clockwise from north) [rad] of a body-FLU -> ENU attitude.
Eigen::Vector3d rollPitchHeadingFromAttitude(const Eigen::Quaterniond& attitude_enu_body);
/// The inverse: attitude body FLU -> ENU from roll, pitch, heading [rad].
Eigen::Quaterniond attitudeFromRollPitchHeading(double roll_rad, double pitch_rad, double heading_rad);

}  // namespace rfgo::eval
