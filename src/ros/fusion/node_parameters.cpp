#include "rfgo/ros/fusion/node_parameters.h"

#include "rfgo/common/input_error.h"

namespace rfgo::ros_adapter {

NodeParameters loadNodeParameters(const ros::NodeHandle& private_node) {
  NodeParameters parameters;
  private_node.param("config_file", parameters.config_file, parameters.config_file);
  private_node.param("map_frame", parameters.map_frame, parameters.map_frame);
  private_node.param("odom_frame", parameters.odom_frame, parameters.odom_frame);
  private_node.param("base_frame", parameters.base_link_frame, parameters.base_link_frame);
  private_node.param("base_link_frame", parameters.base_link_frame, parameters.base_link_frame);
  parameters.world_frame = parameters.map_frame;
  private_node.param("world_frame", parameters.world_frame, parameters.world_frame);
  if (parameters.world_frame != parameters.map_frame && parameters.world_frame != parameters.odom_frame) {
    throw InputError({private_node.resolveName("world_frame"), 0, "world_frame",
                      "'" + parameters.world_frame + "' is neither map_frame '" + parameters.map_frame +
                          "' nor odom_frame '" + parameters.odom_frame + "'"});
  }
  private_node.param("publish_tf", parameters.publish_tf, parameters.publish_tf);
  private_node.param("imu_frame", parameters.imu_frame, parameters.imu_frame);
  private_node.param("gnss_frame", parameters.gnss_frame, parameters.gnss_frame);
  private_node.param("tf_lookup_timeout_s", parameters.tf_lookup_timeout_s, parameters.tf_lookup_timeout_s);
  private_node.param("imu_stale_after_s", parameters.imu_stale_after_s, parameters.imu_stale_after_s);
  private_node.param("gnss_stale_after_s", parameters.gnss_stale_after_s, parameters.gnss_stale_after_s);
  double seconds = 0.0;
  if (private_node.getParam("imu_wait_s", seconds)) parameters.imu_wait_s = seconds;
  if (private_node.getParam("imu_lead_s", seconds)) parameters.imu_lead_s = seconds;
  private_node.param("hardware_id", parameters.hardware_id, parameters.hardware_id);
  private_node.param("navsatfix_topic", parameters.navsatfix_topic, parameters.navsatfix_topic);
  private_node.param("wheel_odometry_topic", parameters.wheel_odometry_topic, parameters.wheel_odometry_topic);
  private_node.param("wheel_odometry_type", parameters.wheel_odometry_type, parameters.wheel_odometry_type);
  if (parameters.wheel_odometry_type != "odometry" && parameters.wheel_odometry_type != "twist_stamped") {
    throw InputError({private_node.resolveName("wheel_odometry_type"), 0, "wheel_odometry_type",
                      "'" + parameters.wheel_odometry_type + "' is neither 'odometry' (nav_msgs/Odometry) nor "
                      "'twist_stamped' (geometry_msgs/TwistStamped)"});
  }
  parameters.wheel_odometry_frame = parameters.base_link_frame;
  private_node.param("wheel_odometry_frame", parameters.wheel_odometry_frame, parameters.wheel_odometry_frame);
  private_node.param("wheel_stale_after_s", parameters.wheel_stale_after_s, parameters.wheel_stale_after_s);
  return parameters;
}

estimator::EstimatorOptions withNodeSequencing(estimator::EstimatorOptions options, const NodeParameters& parameters) {
  if (!parameters.wheel_odometry_topic.empty()) options.vehicle.wheel_speed.enabled = true;
  if (parameters.imu_lead_s) options.sequencer.imu_lead_s = *parameters.imu_lead_s;
  if (parameters.imu_wait_s) options.sequencer.imu_wait_s = *parameters.imu_wait_s;
  return options;
}

}  // namespace rfgo::ros_adapter
