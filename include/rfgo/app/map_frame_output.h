#pragma once
/// @file map_frame_output.h
/// The estimator's state expressed in rfgo_node's map frame (ENU at the datum) and its covariance in the
/// conventions of nav_msgs/Odometry and sensor_msgs/NavSatFix. ROS-free adapter code (Eigen only): the
/// covariance itself is the estimator's (EpochSolution::covariance_position_velocity_orientation).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>

#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/epoch_solution.h"

namespace rfgo::app {

/// Variance put on a quantity rfgo does not estimate or has no covariance for (a large, honest "unknown").
constexpr double kUnknownVariance = 1e6;

/// A solution in the map frame: ENU axes at the datum.
struct MapState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_body_to_map = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_map_m_per_s = Eigen::Vector3d::Zero();
  /// [position, velocity, orientation error as a map-frame rotation vector] (9x9), when covariance_valid.
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();
  bool covariance_valid = false;
  /// 1-sigma ENU position when only that is known (NaN otherwise) [m].
  Eigen::Vector3d position_std_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// The map frame's anchor: a configured datum, or else the estimator's own ENU origin (its first fix).
class MapDatum {
 public:
  void setDatum(const geodesy::Geodetic& datum);
  /// The datum in use; empty before the first solution when not configured.
  std::optional<geodesy::Geodetic> datum() const;
  bool configured() const { return configured_; }
  /// Expresses the solution in the map frame (adopts the solution's origin as datum if none is set).
  MapState toMap(const estimator::EpochSolution& solution);
  /// Forgets an adopted datum (a configured one stays).
  void reset();

 private:
  bool configured_ = false, have_frame_ = false;
  geodesy::LocalEnuFrame frame_;
  bool have_origin_ = false;
  geodesy::Geodetic origin_;       ///< the estimator's origin of the cached rotation
  geodesy::LocalEnuFrame origin_frame_;
};

/// Odometry.pose.covariance: 6x6 row-major [x y z, rotation about x y z] in the map frame.
std::array<double, 36> poseCovariance(const MapState& state);
/// Odometry.twist.covariance: 6x6 in the body frame; linear velocity from the velocity and orientation
/// covariance (v_body = R^T v); angular velocity not estimated (kUnknownVariance).
std::array<double, 36> twistCovariance(const MapState& state);

/// NavSatFix.position_covariance (ENU at the fix, row-major) and its type (NavSatFix constants:
/// 3 KNOWN from the full covariance, 2 DIAGONAL_KNOWN from position_std_enu_m, 0 UNKNOWN).
struct FixCovariance {
  std::array<double, 9> covariance{};
  std::uint8_t type = 0;
};
FixCovariance fixCovariance(const estimator::EpochSolution& solution);

}  // namespace rfgo::app
