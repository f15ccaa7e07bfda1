// The numerical core must not include any ROS header: scans the core sources and headers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

TEST(CoreLibrary, IncludesNoRosHeader) {
  const std::filesystem::path root(RFGO_SOURCE_DIR);
  const std::regex ros_include(
      R"(^\s*#\s*include\s*[<"](ros/|rosbag/|tf2|tf2_ros/|sensor_msgs/|nav_msgs/|std_msgs/|geometry_msgs/|diagnostic_|rfgo/[A-Z]))");
  std::size_t files_checked = 0;
  for (const char* folder : {"src/core", "include/rfgo/app", "include/rfgo/common", "include/rfgo/gnss", "include/rfgo/imu",
                             "include/rfgo/robust", "include/rfgo/estimator", "include/rfgo/baselines",
                             "include/rfgo/sim", "include/rfgo/eval"}) {
    const std::filesystem::path directory = root / folder;
    if (!std::filesystem::exists(directory)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(directory)) {
      if (!entry.is_regular_file()) continue;
      const std::string extension = entry.path().extension().string();
      if (extension != ".h" && extension != ".hpp" && extension != ".cpp") continue;
      ++files_checked;
      std::ifstream stream(entry.path());
      std::string line;
      int line_number = 0;
      while (std::getline(stream, line)) {
        ++line_number;
        EXPECT_FALSE(std::regex_search(line, ros_include))
            << entry.path().string() << ":" << line_number << " includes a ROS header: " << line;
      }
    }
  }
  EXPECT_GT(files_checked, 5u) << "the core sources were not found under " << root;
}

}  // namespace
