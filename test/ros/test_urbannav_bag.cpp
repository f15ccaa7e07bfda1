// UrbanNav playback without UrbanNav: a small bag with UrbanNav's topics and types (/imu/data sensor_msgs/Imu,
// /novatel_data/inspvax novatel_msgs/INSPVAX written under its own type name and MD5, and an unrelated topic) is
// merged by `rfgo_make_bag --merge-bag` with the GNSS of RINEX files, and `rfgo_bag_to_trajectory` reads the
// INSPVAX reference back as ground truth. The drive is the simulator's tunnel scenario.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>
#include <topic_tools/shape_shifter.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "rfgo/NovatelInspvax.h"
#include "rfgo/eval/trajectory_io.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/ros/message_conversion.h"
#include "test_support.h"

namespace rfgo::ros_adapter {
namespace {
namespace fs = std::filesystem;

constexpr float kUndulationM = -2.5f;

/// Writes `message` as `type` (its real package's name) with the same MD5 and definition.
template <typename Message>
void writeAs(rosbag::Bag* bag, const std::string& topic, const ros::Time& time, const Message& message, const std::string& type) {
  std::vector<std::uint8_t> buffer(ros::serialization::serializationLength(message));
  ros::serialization::OStream out(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
  ros::serialization::serialize(out, message);
  std::string definition = ros::message_traits::Definition<Message>::value();
  for (std::size_t at = definition.find("rfgo/NovatelCommonHeader"); at != std::string::npos;
       at = definition.find("rfgo/NovatelCommonHeader")) {
    definition.replace(at, 24, "novatel_msgs/CommonHeader");
  }
  topic_tools::ShapeShifter shifter;
  shifter.morph(ros::message_traits::MD5Sum<Message>::value(), type, definition, "0");
  ros::serialization::IStream in(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
  shifter.read(in);
  bag->write(topic, time, shifter);
}

/// Runs a tool; its output is shown when it fails.
int run(const std::string& command) {
  const std::string log = fs::temp_directory_path() / ("rfgo_urbannav_tool_" + std::to_string(::getpid()) + ".log");
  const int status = std::system((command + " > " + log + " 2>&1").c_str());
  if (status != 0) {
    std::ifstream stream(log);
    std::cerr << command << " failed:\n" << stream.rdbuf() << "\n";
  }
  fs::remove(log);
  return status;
}

TEST(UrbanNavBag, MergedBagCarriesTheImuTheReferenceAndTheRinexGnss) {
  const test::SimulatedDataset simulated = test::simulate("tunnel_outage");
  ASSERT_TRUE(simulated.ok()) << simulated.describe();
  const fs::path& directory = simulated.directory;
  const std::string obs = simulated.observation_file.string(), nav = simulated.navigation_file.string();
  InputReport report;
  const std::vector<imu::ImuSample> samples = imu::readImuCsv(simulated.imu_file.string(), &report);
  const eval::Trajectory truth = eval::readRfgoTrajectoryCsv(simulated.truth_file.string(), &report);
  const gnss::RinexObservationFile observations = gnss::readRinexObservationFile(obs);
  const gnss::LeapSecondTable leap_seconds;

  // The recorded bag, as UrbanNav's.
  const std::string urbannav_path = (directory / "urbannav.bag").string();
  {
    rosbag::Bag bag;
    bag.open(urbannav_path, rosbag::bagmode::Write);
    for (const imu::ImuSample& sample : samples) {
      sensor_msgs::Imu message;
      message.header.stamp = toRosTime(gnss::GnssTime::fromGpsSeconds(sample.time_s), leap_seconds);
      message.header.frame_id = "imu";
      message.linear_acceleration.z = sample.specific_force_m_per_s2.z();
      message.angular_velocity.z = sample.angular_rate_rad_per_s.z();
      bag.write("/imu/data", message.header.stamp, message);
    }
    for (const eval::TrajectoryPoint& point : truth.points) {
      rfgo::NovatelInspvax message;
      message.header.gps_week = static_cast<std::uint16_t>(point.time.gpsWeek());
      message.header.gps_week_seconds = static_cast<std::uint32_t>(std::lround(point.time.gpsTimeOfWeek() * 1000.0));
      const geodesy::Geodetic geodetic = geodesy::ecefToGeodetic(point.position_ecef_m);
      message.latitude = geodesy::radToDeg(geodetic.latitude_rad);
      message.longitude = geodesy::radToDeg(geodetic.longitude_rad);
      message.undulation = kUndulationM;
      message.altitude = geodetic.height_m - kUndulationM;
      message.ins_status = rfgo::NovatelInspvax::INS_STATUS_SOLUTION_GOOD;
      writeAs(&bag, "/novatel_data/inspvax", toRosTime(point.time, leap_seconds), message, "novatel_msgs/INSPVAX");
    }
    std_msgs::String other;
    other.data = "not asked for";
    bag.write("/velodyne_points", toRosTime(truth.points.front().time, leap_seconds), other);
    bag.close();
  }

  // Merge with the RINEX GNSS, 0.25 s later than GPST says.
  const std::string merged_path = (directory / "merged.bag").string();
  ASSERT_EQ(run(test::toolPath("rfgo_make_bag").string() + " --merge-bag " + urbannav_path + " --obs " + obs + " --nav " +
                nav + " --copy-topic /imu/data --copy-topic /novatel_data/inspvax --gnss-time-offset 0.25 -o " +
                merged_path), 0);
  rosbag::Bag merged;
  merged.open(merged_path, rosbag::bagmode::Read);
  std::map<std::string, std::size_t> count;
  std::size_t epoch_index = 0;
  for (const rosbag::MessageInstance& instance : rosbag::View(merged)) {
    ++count[instance.getTopic()];
    if (instance.getTopic() == "/novatel_data/inspvax") {
      EXPECT_EQ(instance.getDataType(), "novatel_msgs/INSPVAX");
    }
    if (const auto epoch = instance.instantiate<rfgo::GnssEpoch>()) {
      const gnss::GnssTime gpst = observations.epochs[epoch_index++].time;
      const double expected_ros_s = gpst.gpsSeconds() - leap_seconds.gpsMinusUtcAtGps(gpst) + 315964800.0 + 0.25;
      EXPECT_NEAR(epoch->header.stamp.toSec(), expected_ros_s, 1e-6);
      EXPECT_NEAR(instance.getTime().toSec(), expected_ros_s + 0.05, 1e-6) << "written after the epoch latency";
    }
  }
  merged.close();
  EXPECT_EQ(count["/imu/data"], samples.size());
  EXPECT_EQ(count["/novatel_data/inspvax"], truth.points.size());
  EXPECT_EQ(count["/gnss/epoch"], observations.epochs.size());
  EXPECT_GT(count["/gnss/kepler_ephemeris"], 0u);
  EXPECT_GE(count["/gnss/ionosphere"], 2u) << "navigation data repeated";
  EXPECT_EQ(count.count("/velodyne_points"), 0u) << "only the requested topics are copied";

  // The INSPVAX reference back as ground truth.
  const std::string truth_path = (directory / "span_truth.csv").string();
  ASSERT_EQ(run(test::toolPath("rfgo_bag_to_trajectory").string() + " " + merged_path + " " + truth_path +
                " /novatel_data/inspvax"), 0);
  const eval::Trajectory span = eval::readRfgoTrajectoryCsv(truth_path, &report);
  ASSERT_EQ(span.points.size(), truth.points.size());
  double max_error_m = 0.0, max_time_error_s = 0.0;
  for (std::size_t i = 0; i < span.points.size(); ++i) {
    max_error_m = std::max(max_error_m, (span.points[i].position_ecef_m - truth.points[i].position_ecef_m).norm());
    max_time_error_s = std::max(max_time_error_s, std::abs(span.points[i].time - truth.points[i].time));
  }
  EXPECT_LT(max_error_m, 1e-3) << "ellipsoidal height = altitude + undulation";
  EXPECT_LT(max_time_error_s, 1e-3);
  test::removeSimulatedDataset(simulated);
}

}  // namespace
}  // namespace rfgo::ros_adapter
