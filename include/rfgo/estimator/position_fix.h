#pragma once
/// @file position_fix.h
/// Position fixes of a receiver that gives no raw measurements (sensor_msgs/NavSatFix in rfgo_node): the
/// estimator fuses them loosely coupled, one robust position factor per fix (the PositionVelocityFactor of
/// loosely_coupled_factor.h with its velocity rows off), in the same window as the IMU.
///
/// What a fix must be: a latitude, longitude and altitude that are finite (and a latitude within +-90
/// deg), a status other than "no fix", and a position covariance (East, North, Up) whose diagonal is
/// finite and positive and which is positive definite. A fix whose receiver gives no covariance takes
/// `default_horizontal_std_m` / `default_vertical_std_m`. makePositionFix() checks all of it and names the
/// field of every problem.
///
/// Raw epochs win: a fix is ignored (counted, not fused) when a raw GNSS epoch has been received whose time
/// is within `raw_epoch_precedence_s` of the fix's time (epoch_sequencer.h).

#include <Eigen/Core>

#include <array>
#include <string>

#include "rfgo/common/input_error.h"
#include "rfgo/gnss/gnss_time.h"
#include "rfgo/robust/robust_loss.h"

namespace rfgo::estimator {

/// YAML section `position_fix:` (keys = field names).
struct PositionFixOptions {
  /// Fuse position fixes (NavSatFix) when no raw epochs arrive; false: every fix is counted as ignored.
  bool enabled = true;
  /// 1-sigma of a fix whose covariance is unknown: East and North [m], Up [m].
  double default_horizontal_std_m = 5.0;
  double default_vertical_std_m = 8.0;
  /// Floor on every position sigma of a fix (an RTK box reporting millimetres must not freeze the window) [m].
  double position_sigma_floor_m = 0.05;
  /// Robust loss on the squared whitened 3-D fix residual: Cauchy at 3 (a fix many sigma away, e.g. a
  /// multipath jump in a street canyon, loses its weight).
  robust::RobustKernelOptions loss = robust::makeKernelOptions("cauchy", 2.0, 3.0);
  /// A fix within this of a raw epoch's time is ignored: raw epochs win [s].
  double raw_epoch_precedence_s = 5.0;
  /// Alignment without raw epochs: the heading of a moving vehicle is that of the displacement between the
  /// fixes over this span [s] ...
  double heading_baseline_s = 3.0;
  /// ... once that displacement's speed exceeds both initialization.minimum_speed_for_yaw_m_per_s and this
  /// many of its own sigmas (from the fixes' covariances).
  double heading_speed_sigmas = 3.0;
};

/// One fix as the estimator takes it (GNSS time; the antenna position).
struct PositionFix {
  gnss::GnssTime time;
  Eigen::Vector3d position_ecef_m = Eigen::Vector3d::Zero();
  /// Covariance of the position in the local East, North, Up axes at the fix [m^2].
  Eigen::Matrix3d covariance_enu_m2 = Eigen::Matrix3d::Identity();
  bool covariance_from_default = false;  ///< the receiver gave none: the configured default
};

/// A fix as a receiver reports it (the fields of sensor_msgs/NavSatFix, ROS-free).
struct PositionFixReading {
  gnss::GnssTime time;
  bool has_fix = true;                   ///< status is not "no fix"
  double latitude_deg = 0.0, longitude_deg = 0.0, altitude_m = 0.0;  ///< WGS-84, altitude above the ellipsoid
  bool covariance_known = true;          ///< covariance type is not "unknown"
  std::array<double, 9> covariance_enu_m2{};  ///< East, North, Up, row-major [m^2]
};

/// Checks a reading and makes the fix from it. False (fix untouched) when it is refused; every problem is
/// added to `report` with `source` (the topic) and the field ("status", "latitude", "position_covariance[4]",
/// ...).
bool makePositionFix(const PositionFixReading& reading, const PositionFixOptions& options, const std::string& source,
                     PositionFix* fix, InputReport* report);

}  // namespace rfgo::estimator
