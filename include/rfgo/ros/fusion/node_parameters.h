#pragma once
/// @file node_parameters.h
/// rfgo_node's ROS parameters, read in one place (node_parameters.cpp): only what belongs to the launch
/// (the configuration file, frames of the robot's TF tree, diagnostics thresholds). Estimation and node
/// options (rates, queues, datum) come from the YAML file named by `config_file` (config/rfgo.yaml format,
/// section `node:` for the node), the same file rfgo_replay reads.

#include <ros/node_handle.h>

#include <optional>
#include <string>

#include "rfgo/estimator/epoch_sequencer.h"

namespace rfgo::ros_adapter {

struct NodeParameters {
  std::string config_file;                ///< ~config_file: rfgo YAML; empty = built-in defaults
  // Frames (REP-105).
  std::string map_frame = "map";          ///< ~map_frame: ENU at the datum (node.datum, or the first fix)
  std::string odom_frame = "odom";        ///< ~odom_frame
  std::string base_link_frame = "base_link";  ///< ~base_link_frame (~base_frame accepted as the old name)
  /// ~world_frame: the frame of odometry and of rfgo's TF (map_frame or odom_frame). With map_frame, when
  /// another node publishes odom_frame -> base_link_frame, rfgo publishes map_frame -> odom_frame instead
  /// of map_frame -> base_link_frame.
  std::string world_frame = "map";
  bool publish_tf = true;                 ///< ~publish_tf
  /// ~imu_frame, ~gnss_frame: when set, base_link_frame -> imu_frame (rotation: imu.imu_to_body_rpy_deg)
  /// and base_link_frame -> gnss_frame (translation: imu.antenna_lever_arm_body_m) are looked up in TF at
  /// start-up; the configuration's values are the fallback.
  std::string imu_frame, gnss_frame;
  double tf_lookup_timeout_s = 2.0;       ///< ~tf_lookup_timeout_s [s]
  double imu_stale_after_s = 0.5;         ///< ~imu_stale_after_s: diagnostics warn beyond [s]
  double gnss_stale_after_s = 3.0;        ///< ~gnss_stale_after_s [s]
  /// ~imu_lead_s, ~imu_wait_s: when set, override the config's sequencer.imu_lead_s / sequencer.imu_wait_s
  /// (the epoch sequencer's IMU lead and wall-time wait limit [s], estimator/epoch_sequencer.h).
  std::optional<double> imu_lead_s, imu_wait_s;
  std::string hardware_id = "rfgo";       ///< ~hardware_id for diagnostics
  /// ~navsatfix_topic: sensor_msgs/NavSatFix of a receiver without raw measurements, fused loosely coupled
  /// (YAML section position_fix) when no raw epochs come; relative to the node's namespace, remappable; empty:
  /// not subscribed.
  std::string navsatfix_topic = "gnss/navsatfix";
  /// ~wheel_odometry_topic: the vehicle's wheel odometry (its forward speed, twist.linear.x), fused as the
  /// wheel-speed factor (YAML section vehicle.wheel_speed, turned on when this is set); empty: not subscribed.
  std::string wheel_odometry_topic;
  /// ~wheel_odometry_type: "odometry" (nav_msgs/Odometry, twist in child_frame_id) or "twist_stamped"
  /// (geometry_msgs/TwistStamped, twist in header.frame_id).
  std::string wheel_odometry_type = "odometry";
  /// ~wheel_odometry_frame: the frame the twist must be in (default: base_link_frame); a message in another
  /// frame is refused (field child_frame_id / header.frame_id), one with an empty frame is taken as in it.
  std::string wheel_odometry_frame;
  double wheel_stale_after_s = 1.0;       ///< ~wheel_stale_after_s: diagnostics warn beyond [s] (odometry: 10-50 Hz)
};

/// Reads the private parameters (defaults above for absent ones). Throws rfgo::InputError for a
/// world_frame that is neither map_frame nor odom_frame.
NodeParameters loadNodeParameters(const ros::NodeHandle& private_node);

/// The estimator options with the node's sequencer overrides applied (and the wheel speed on with a wheel topic).
estimator::EstimatorOptions withNodeSequencing(estimator::EstimatorOptions options, const NodeParameters& parameters);

}  // namespace rfgo::ros_adapter
