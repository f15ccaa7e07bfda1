// rfgo_make_bag: a dataset (RINEX obs + nav, rfgo IMU CSV; e.g. rfgo_sim output) as a rosbag for rfgo_node, or
// (--merge-bag) a recorded bag's IMU and other topics merged with the GNSS epochs and ephemerides of RINEX
// files (UrbanNav: docs/ros_inputs.md).
#include <iostream>
#include <string>

#include "rfgo/ros/dataset_bag_writer.h"

namespace {

bool parseNumber(const std::string& text, double* value) {
  try {
    std::size_t used = 0;
    *value = std::stod(text, &used);
    return used == text.size();
  } catch (const std::exception&) {
    return false;
  }
}

void usage() {
  std::cerr << "usage: rfgo_make_bag --obs OBS --nav NAV [--nav NAV2] (--imu IMU.csv | --merge-bag IN.bag) -o OUT.bag\n"
               "  [--imu-topic /imu] [--epoch-topic /gnss/epoch]\n"
               "  [--wheel-speed WHEEL.csv]      also the wheel speed, as nav_msgs/Odometry (child frame base_link)\n"
               "  [--wheel-topic /wheel/odometry]\n"
               "  [--copy-topic TOPIC]...        merge: topics copied from IN.bag (default /imu/data; the first\n"
               "                                 --copy-topic replaces the default)\n"
               "  [--gnss-time-offset S]         added to the ROS stamps of the GNSS messages [s] (default 0)\n"
               "  [--ephemeris-repeat S]         navigation data repeated every S of bag time (default 30; 0: once)\n"
               "  [--epoch-latency S]            epochs written S after their time tag (default 0.05)\n";
}

}  // namespace

int main(int argc, char** argv) {
  rfgo::ros_adapter::DatasetBagOptions options;
  std::string observation_path, imu_path, bag_path, merge_bag_path;
  std::vector<std::string> navigation_paths;
  bool copy_topics_given = false, bad = false;
  for (int i = 1; i < argc && !bad; ++i) {
    const std::string key = argv[i];
    const bool has_value = i + 1 < argc;
    double number = 0.0;
    if (key == "--obs" && has_value) observation_path = argv[++i];
    else if (key == "--nav" && has_value) navigation_paths.push_back(argv[++i]);
    else if (key == "--imu" && has_value) imu_path = argv[++i];
    else if (key == "--merge-bag" && has_value) merge_bag_path = argv[++i];
    else if ((key == "-o" || key == "--output") && has_value) bag_path = argv[++i];
    else if (key == "--imu-topic" && has_value) options.imu_topic = argv[++i];
    else if (key == "--wheel-speed" && has_value) options.wheel_speed_path = argv[++i];
    else if (key == "--wheel-topic" && has_value) options.wheel_topic = argv[++i];
    else if (key == "--epoch-topic" && has_value) options.epoch_topic = argv[++i];
    else if (key == "--copy-topic" && has_value) {
      if (!copy_topics_given) options.copy_topics.clear();
      copy_topics_given = true;
      options.copy_topics.push_back(argv[++i]);
    } else if ((key == "--gnss-time-offset" || key == "--ephemeris-repeat" || key == "--epoch-latency") && has_value &&
               parseNumber(argv[i + 1], &number)) {
      ++i;
      if (key == "--gnss-time-offset") options.gnss_time_offset_s = number;
      else if (key == "--ephemeris-repeat") options.ephemeris_repeat_s = number;
      else options.epoch_latency_s = number;
    } else {
      std::cerr << "rfgo_make_bag: unknown or incomplete option " << key << "\n";
      bad = true;
    }
  }
  const bool one_imu_source = imu_path.empty() != merge_bag_path.empty();
  if (bad || observation_path.empty() || navigation_paths.empty() || !one_imu_source || bag_path.empty()) {
    usage();
    return 2;
  }
  try {
    const auto summary =
        merge_bag_path.empty()
            ? rfgo::ros_adapter::writeDatasetBag(observation_path, navigation_paths, imu_path, bag_path, options)
            : rfgo::ros_adapter::writeMergedBag(merge_bag_path, observation_path, navigation_paths, bag_path, options);
    for (const rfgo::InputIssue& issue : summary.report.issues) std::cerr << "rfgo_make_bag: warning: " << issue.toString() << "\n";
    std::cerr << "rfgo_make_bag: wrote " << bag_path << ": " << summary.imu_messages
              << (merge_bag_path.empty() ? " IMU, " : " copied messages, ") << summary.epoch_messages << " GNSS epochs, "
              << summary.ephemeris_messages << " ephemeris messages (" << summary.navigation_repeats << " repeats)";
    if (summary.wheel_messages > 0) std::cerr << ", " << summary.wheel_messages << " wheel odometry";
    std::cerr << "\n";
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "rfgo_make_bag: error: " << error.what() << "\n";
    return 1;
  }
}
