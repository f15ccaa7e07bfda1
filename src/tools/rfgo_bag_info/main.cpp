// rfgo_bag_info BAG: the topics of a bag that rfgo can use, and the roslaunch line that plays them into rfgo_node.
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "rfgo/ros/bag_inputs.h"

namespace {

constexpr const char* kUsage = R"(usage: rfgo_bag_info BAG

Lists the topics of BAG that rfgo can use (IMU, rfgo GNSS epochs and navigation data, ublox_msgs RXM-RAWX /
RXM-SFRBX, gnss_comm, references; sensor_msgs/NavSatFix, used only without raw GNSS; nav_msgs/Odometry or
geometry_msgs/TwistStamped as the wheel odometry; not what rfgo_node itself published) with their message counts,
and prints the roslaunch line that plays them into rfgo_node. Exits 1 when the bag cannot be read, 3 when it holds
no IMU together with GNSS input.
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help") {
    std::cout << kUsage;
    return argc == 2 ? 0 : 2;
  }
  const std::string path = argv[1];
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& error) {
    std::cerr << "rfgo_bag_info: " << path << ": cannot read the bag: " << error.what() << "\n";
    return 1;
  }
  const auto topics = rfgo::ros_adapter::usableBagTopics(bag);
  std::printf("%s: %zu topic%s rfgo can use\n", path.c_str(), topics.size(), topics.size() == 1 ? "" : "s");
  for (const rfgo::ros_adapter::BagInputTopic& topic : topics) {
    std::printf("  %-32s %-28s %8zu msgs  %s\n", topic.topic.c_str(), topic.datatype.c_str(), topic.messages,
                rfgo::ros_adapter::describeBagInputRole(topic.role).c_str());
  }
  const std::string line = rfgo::ros_adapter::replayLaunchLine(path, topics);
  if (line.empty()) {
    std::printf("no IMU together with GNSS input (rfgo GnssEpoch, ublox_msgs RXM-RAWX or sensor_msgs/NavSatFix): "
                "nothing to replay\n");
    return 3;
  }
  std::printf("play into rfgo_node:\n  %s\n", line.c_str());
  return 0;
}
