#pragma once
/// @file node_options.h
/// rfgo_node's outputs, queues and monitoring: the `node:` section of the configuration file (read by
/// rfgo_node only; frames and topics are ROS parameters of the launch file). ROS-free data: src/ros/ uses it,
/// the loader (configuration_loader.h) fills it.

#include <Eigen/Core>

namespace rfgo::app {

struct NodeOptions {
  /// odometry/imu is published for every this many accepted IMU samples (1 = the IMU rate).
  int imu_output_decimation = 1;
  /// CPU bound of the IMU-rate output (estimator/imu_rate_predictor.h): each output integrates one IMU
  /// interval; beyond this many outputs per wall second (an IMU flood, accelerated playback) they are thinned
  /// (token bucket, counted) [1/s].
  double imu_output_budget_samples_per_s = 200000.0;
  /// TF at the IMU rate (from odometry/imu) instead of at the epoch rate.
  bool tf_at_imu_rate = false;
  int path_max_poses = 2000;           ///< nav_msgs/Path length bound (oldest poses dropped)
  double path_min_spacing_m = 0.5;     ///< a path pose is added after moving this far [m]
  /// ENU datum of map_frame: `datum` = [latitude deg, longitude deg, height m] when use_datum, else the
  /// estimator's anchor (the first fix).
  bool use_datum = false;
  Eigen::Vector3d datum = Eigen::Vector3d::Zero();
  int imu_queue_size = 4000;           ///< IMU samples queued for the solver thread (beyond: dropped, counted)
  int epoch_queue_size = 50;           ///< GNSS epochs queued for the solver thread
  int navigation_queue_size = 2000;    ///< ephemerides and ionosphere messages queued
  /// An input WARN (rejected messages) clears once the input has been clean this long [s].
  double input_warn_clear_after_s = 10.0;
  /// Waiting for ephemerides longer than this after the first epoch is a diagnostic ERROR (WARN before) [s].
  double ephemeris_wait_error_after_s = 30.0;
};

}  // namespace rfgo::app
