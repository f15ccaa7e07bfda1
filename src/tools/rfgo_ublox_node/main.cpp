// rfgo_ublox_node: a u-blox receiver (serial, TCP) or UBX log to rfgo_node (include/rfgo/ros/ublox/ublox_node.h).
#include <ros/ros.h>

#include "rfgo/ros/ublox/ublox_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "rfgo_ublox_node");
  ros::NodeHandle node, private_node("~");
  try {
    rfgo::ros_adapter::UbloxNode ublox(node, private_node);
    ros::spin();
  } catch (const std::exception& error) {
    ROS_FATAL_STREAM("rfgo_ublox_node: " << error.what());
    return 1;
  }
  return 0;
}
