#pragma once
/// @file node_parameters.h
/// rfgo_node's ROS parameters, read in one place (node_parameters.cpp). Estimation settings are not ROS
/// parameters: they come from the YAML file named by `config_file` (config/rfgo.yaml format), the same file
/// rfgo_replay reads.

#include <ros/node_handle.h>

#include <optional>
#include <string>

#include "rfgo/estimator/epoch_sequencer.h"

namespace rfgo::ros_adapter {

struct NodeParameters {
  std::string config_file;              ///< ~config_file: rfgo YAML; empty = built-in defaults
  std::string map_frame = "enu";        ///< ~map_frame: the local ENU frame anchored at the first fix
  std::string base_frame = "base_link"; ///< ~base_frame: the body (forward-left-up)
  bool publish_tf = true;               ///< ~publish_tf: map_frame -> base_frame
  double imu_stale_after_s = 0.5;       ///< ~imu_stale_after_s: diagnostics warn beyond [s]
  double gnss_stale_after_s = 3.0;      ///< ~gnss_stale_after_s [s]
  /// ~imu_lead_s, ~imu_wait_s: when set, override the config's sequencer.imu_lead_s / sequencer.imu_wait_s
  /// (the epoch sequencer's IMU lead and wall-time wait limit [s], estimator/epoch_sequencer.h).
  std::optional<double> imu_lead_s, imu_wait_s;
  std::string hardware_id = "rfgo";     ///< ~hardware_id for diagnostics
};

/// Reads the private parameters (defaults above for absent ones).
NodeParameters loadNodeParameters(const ros::NodeHandle& private_node);

/// The estimator options with the node's sequencer overrides applied.
estimator::EstimatorOptions withNodeSequencing(estimator::EstimatorOptions options, const NodeParameters& parameters);

}  // namespace rfgo::ros_adapter
