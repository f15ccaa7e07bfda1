// rfgo_node: tightly coupled GNSS/IMU fusion. All numerical work lives in rfgo_core; FusionNode
// (src/ros/fusion_node.cpp) only wires ROS to it.
#include <ros/ros.h>

#include "rfgo/ros/fusion/fusion_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "rfgo_node");
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  try {
    rfgo::ros_adapter::FusionNode fusion_node(node, private_node);
    ros::spin();
  } catch (const std::exception& error) {
    ROS_FATAL_STREAM("rfgo_node: " << error.what());
    return 1;
  }
  return 0;
}
