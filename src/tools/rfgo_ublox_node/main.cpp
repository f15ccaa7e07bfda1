// rfgo_ublox_node: a u-blox receiver (serial, TCP) or UBX log to rfgo_node (include/rfgo/ros/ublox/ublox_node.h),
// or, with ~source: ublox_msgs, the ublox driver's RXM-RAWX / RXM-SFRBX topics (include/rfgo/ros/ublox/ublox_msgs_input.h).
#include <ros/ros.h>

#include "rfgo/ros/ublox/ublox_msgs_input.h"
#include "rfgo/ros/ublox/ublox_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "rfgo_ublox_node");
  ros::NodeHandle node, private_node("~");
  try {
    if (private_node.param<std::string>("source", "") == "ublox_msgs") {
      rfgo::ros_adapter::UbloxMessagesInput input(node, private_node);
      ros::spin();
    } else {
      rfgo::ros_adapter::UbloxNode ublox(node, private_node);
      ros::spin();
    }
  } catch (const std::exception& error) {
    ROS_FATAL_STREAM("rfgo_ublox_node: " << error.what());
    return 1;
  }
  return 0;
}
