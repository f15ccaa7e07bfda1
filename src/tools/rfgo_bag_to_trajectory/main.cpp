// rfgo_bag_to_trajectory: the sensor_msgs/NavSatFix messages of a recorded bag as an rfgo trajectory CSV
// (docs/formats.md), e.g. to score a live run of rfgo_node with rfgo_eval.
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>

#include <iostream>

#include "rfgo/eval/trajectory_io.h"
#include "rfgo/ros/message_conversion.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: rfgo_bag_to_trajectory IN.bag OUT.csv [FIX_TOPIC (default /fix)]\n";
    return 2;
  }
  const std::string topic = argc > 3 ? argv[3] : "/fix";
  try {
    rosbag::Bag bag;
    bag.open(argv[1], rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{topic}));
    const rfgo::gnss::LeapSecondTable leap_seconds;
    rfgo::eval::Trajectory trajectory;
    trajectory.name = "rfgo_node";
    for (const rosbag::MessageInstance& instance : view) {
      const auto fix = instance.instantiate<sensor_msgs::NavSatFix>();
      if (!fix) continue;
      rfgo::eval::TrajectoryPoint point;
      point.time = rfgo::ros_adapter::fromRosTime(fix->header.stamp, leap_seconds);
      point.position_ecef_m = rfgo::geodesy::geodeticToEcef({rfgo::geodesy::degToRad(fix->latitude),
                                                             rfgo::geodesy::degToRad(fix->longitude), fix->altitude});
      trajectory.points.push_back(point);
    }
    bag.close();
    rfgo::eval::writeRfgoTrajectoryCsv(argv[2], trajectory);
    std::cerr << "rfgo_bag_to_trajectory: " << trajectory.points.size() << " fixes from " << topic << " -> " << argv[2] << "\n";
    return trajectory.points.empty() ? 1 : 0;
  } catch (const std::exception& error) {
    std::cerr << "rfgo_bag_to_trajectory: error: " << error.what() << "\n";
    return 1;
  }
}
