// rfgo_make_bag: a dataset (RINEX obs + nav, rfgo IMU CSV; e.g. rfgo_sim output) as a rosbag for rfgo_node.
#include <iostream>

#include "rfgo/ros/dataset_bag_writer.h"

int main(int argc, char** argv) {
  rfgo::ros_adapter::DatasetBagOptions options;
  std::string observation_path, imu_path, bag_path;
  std::vector<std::string> navigation_paths;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    const bool has_value = i + 1 < argc;
    if (key == "--obs" && has_value) observation_path = argv[++i];
    else if (key == "--nav" && has_value) navigation_paths.push_back(argv[++i]);
    else if (key == "--imu" && has_value) imu_path = argv[++i];
    else if ((key == "-o" || key == "--output") && has_value) bag_path = argv[++i];
    else if (key == "--imu-topic" && has_value) options.imu_topic = argv[++i];
    else if (key == "--epoch-topic" && has_value) options.epoch_topic = argv[++i];
    else {
      std::cerr << "rfgo_make_bag: unknown or incomplete option " << key << "\n";
      observation_path.clear();
      break;
    }
  }
  if (observation_path.empty() || navigation_paths.empty() || imu_path.empty() || bag_path.empty()) {
    std::cerr << "usage: rfgo_make_bag --obs OBS --nav NAV [--nav NAV2] --imu IMU.csv -o OUT.bag "
                 "[--imu-topic /imu] [--epoch-topic /gnss/epoch]\n";
    return 2;
  }
  try {
    const auto summary = rfgo::ros_adapter::writeDatasetBag(observation_path, navigation_paths, imu_path, bag_path, options);
    for (const rfgo::InputIssue& issue : summary.report.issues) std::cerr << "rfgo_make_bag: warning: " << issue.toString() << "\n";
    std::cerr << "rfgo_make_bag: wrote " << bag_path << ": " << summary.imu_messages << " IMU, " << summary.epoch_messages
              << " GNSS epochs, " << summary.ephemeris_messages << " ephemerides\n";
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "rfgo_make_bag: error: " << error.what() << "\n";
    return 1;
  }
}
