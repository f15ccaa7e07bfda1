#pragma once
/// @file output_publisher.h
/// rfgo_node's outputs, from the solver thread (epoch rate) and from the IMU callback's thread (odometry/imu;
/// one mutex serializes them, both share the datum and the TF stamps):
///   odometry (nav_msgs/Odometry, epoch rate: processed epochs and IMU-only outputs across GNSS gaps),
///   odometry/imu (nav_msgs/Odometry, IMU rate or node.imu_output_decimation, estimator/imu_rate_predictor.h),
///   path (nav_msgs/Path, bounded), fix (sensor_msgs/NavSatFix), fusion_status (rfgo/FusionStatus), TF.
/// Poses are in world_frame (map_frame: ENU at the datum); twists in base_link_frame. Covariances are the
/// estimator's marginal covariance when it is valid, else the position standard deviations with a large
/// variance (app/map_frame_output.h: kUnknownVariance) for what is not known.
/// NavSatFix.status is STATUS_FIX only for a fused epoch in RUNNING; NO_FIX while waiting, aligning
/// (single-point position), re-initializing, and for IMU-only outputs (GNSS gaps, DEGRADED).

#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>

#include <mutex>
#include <string>

#include "rfgo/app/node_options.h"
#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/gnss/gnss_time.h"
#include "rfgo/ros/fusion/node_parameters.h"
#include "rfgo/app/map_frame_output.h"

namespace rfgo::ros_adapter {

/// Node-level figures carried by FusionStatus next to the solution.
struct NodeStatusFigures {
  double latency_s = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t imu_samples_dropped = 0, epochs_dropped = 0;
};

class OutputPublisher {
 public:
  OutputPublisher(ros::NodeHandle& node, const NodeParameters& parameters, const app::NodeOptions& options,
                  const tf2_ros::Buffer& tf_buffer);

  /// An epoch-rate output (processed epoch or IMU-only gap output).
  void publishEpoch(const estimator::EpochSolution& solution, const NodeStatusFigures& figures);
  /// An IMU-rate output (estimator::ImuRatePredictor).
  void publishImuRate(const estimator::EpochSolution& prediction);
  /// Starts the path over and forgets an adopted datum (after a reset).
  void reset();
  /// The datum in use (for diagnostics); empty before the first solution when not configured.
  std::optional<geodesy::Geodetic> datum() const;
  /// What the last TF published: "map -> base_link", "map -> odom", ...
  std::string tfMode() const;

 private:
  nav_msgs::Odometry toOdometry(const estimator::EpochSolution& solution, const std::string& child_frame);
  void publishTf(const nav_msgs::Odometry& odometry);
  void appendToPath(const nav_msgs::Odometry& odometry);

  const NodeParameters parameters_;
  const app::NodeOptions options_;
  const tf2_ros::Buffer& tf_buffer_;
  gnss::LeapSecondTable leap_seconds_;
  mutable std::mutex mutex_;   ///< every member below
  app::MapDatum datum_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Publisher odometry_publisher_, imu_odometry_publisher_, path_publisher_, fix_publisher_, status_publisher_;
  nav_msgs::Path path_;
  ros::WallTime last_path_publish_;
  ros::Time last_tf_stamp_;
  std::string tf_mode_ = "none yet";
};

}  // namespace rfgo::ros_adapter
