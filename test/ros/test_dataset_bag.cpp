// A simulated dataset written as a rosbag: every IMU sample and epoch arrives, in time order, and the
// messages convert back to the same observations and ephemerides; the navigation data come before the first
// epoch and are repeated every 30 s of bag time on latched connections (ephemerides sent once get lost).
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cstdlib>
#include <filesystem>

#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/ros/dataset_bag_writer.h"
#include "rfgo/ros/message_conversion.h"
#include "rfgo/ros/wheel_odometry_input.h"
#include "rfgo/vehicle/wheel_speed_csv.h"
#include "test_support.h"

namespace rfgo::ros_adapter {
namespace {

namespace fs = std::filesystem;

TEST(DatasetBag, SimulatedDriveReplaysCompletelyAndInOrder) {
  const test::SimulatedDataset simulated = test::simulate("tunnel_outage");
  ASSERT_TRUE(simulated.ok()) << simulated.describe();
  const fs::path& directory = simulated.directory;
  const std::string obs = simulated.observation_file.string(), nav = simulated.navigation_file.string();
  const std::string imu = simulated.imu_file.string(), bag_path = (directory / "drive.bag").string();
  DatasetBagOptions options;
  options.wheel_speed_path = (directory / "wheel_speed.csv").string();
  const DatasetBagSummary summary = writeDatasetBag(obs, {nav}, imu, bag_path, options);
  EXPECT_TRUE(summary.report.clean());
  InputReport wheel_report;
  const std::vector<vehicle::WheelSpeedSample> wheel = vehicle::readWheelSpeedCsv(options.wheel_speed_path, &wheel_report);
  EXPECT_EQ(summary.wheel_messages, wheel.size());

  const gnss::RinexObservationFile observations = gnss::readRinexObservationFile(obs);
  InputReport imu_report;
  const std::vector<imu::ImuSample> samples = imu::readImuCsv(imu, &imu_report);
  const gnss::RinexNavigationReadResult navigation = gnss::readRinexNavigation(nav);
  EXPECT_EQ(summary.imu_messages, samples.size());
  EXPECT_EQ(summary.epoch_messages, observations.epochs.size());
  const double duration_s = samples.back().time_s - samples.front().time_s;
  EXPECT_GE(static_cast<double>(summary.navigation_repeats), duration_s / 30.0) << duration_s;
  EXPECT_LE(static_cast<double>(summary.navigation_repeats), duration_s / 30.0 + 2.0) << duration_s;
  EXPECT_EQ(summary.ephemeris_messages,
            summary.navigation_repeats * (navigation.data.kepler.size() + navigation.data.glonass.size()));

  rosbag::Bag bag;
  bag.open(bag_path, rosbag::bagmode::Read);
  rosbag::View view(bag);
  const gnss::LeapSecondTable leap_seconds;
  std::size_t imu_count = 0, epoch_count = 0, kepler_count = 0, kepler_before_first_epoch = 0, wheel_count = 0;
  ros::Time last_kepler;
  ros::Time previous;
  for (const rosbag::MessageInstance& instance : view) {
    EXPECT_GE(instance.getTime(), previous) << "bag out of order at " << instance.getTopic();
    previous = instance.getTime();
    if (const auto odometry = instance.instantiate<nav_msgs::Odometry>()) {
      vehicle::WheelSpeedSample sample;
      InputReport report;
      ASSERT_TRUE(toWheelSpeedSample(*odometry, "/wheel/odometry", leap_seconds, "base_link", &sample, &report));
      EXPECT_EQ(instance.getTopic(), "/wheel/odometry");
      EXPECT_NEAR(sample.time_s, wheel[wheel_count].time_s, 1e-6);
      EXPECT_DOUBLE_EQ(sample.forward_speed_m_per_s, wheel[wheel_count].forward_speed_m_per_s);
      ++wheel_count;
    }
    if (const auto imu_message = instance.instantiate<sensor_msgs::Imu>()) {
      imu::ImuSample sample;
      InputReport report;
      ASSERT_TRUE(toImuSample(*imu_message, "/imu", leap_seconds, &sample, &report));
      EXPECT_NEAR(sample.time_s, samples[imu_count].time_s, 1e-6);
      EXPECT_NEAR((sample.specific_force_m_per_s2 - samples[imu_count].specific_force_m_per_s2).norm(), 0.0, 1e-12);
      ++imu_count;
    } else if (const auto epoch_message = instance.instantiate<rfgo::GnssEpoch>()) {
      gnss::ObservationEpoch epoch;
      InputReport report;
      ASSERT_TRUE(toObservationEpoch(*epoch_message, "/gnss/epoch", &epoch, &report));
      const gnss::ObservationEpoch& original = observations.epochs[epoch_count];
      EXPECT_NEAR(epoch.time - original.time, 0.0, 1e-6);
      ASSERT_EQ(epoch.satellites.size(), original.satellites.size());
      EXPECT_DOUBLE_EQ(epoch.satellites[0].signals[0].pseudorange_m, original.satellites[0].signals[0].pseudorange_m);
      ++epoch_count;
    } else if (const auto kepler = instance.instantiate<rfgo::KeplerEphemeris>()) {
      if (epoch_count == 0) ++kepler_before_first_epoch;
      if (kepler_count > 0 && instance.getTime() != last_kepler) {
        EXPECT_NEAR((instance.getTime() - last_kepler).toSec(), 30.0, 1e-6) << "repeat period";
      }
      const auto header = instance.getConnectionHeader();
      ASSERT_TRUE(header && header->count("latching"));
      EXPECT_EQ(header->at("latching"), "1");
      last_kepler = instance.getTime();
      ++kepler_count;
    }
  }
  bag.close();
  EXPECT_EQ(imu_count, samples.size());
  EXPECT_EQ(wheel_count, wheel.size());
  EXPECT_EQ(epoch_count, observations.epochs.size());
  EXPECT_EQ(kepler_before_first_epoch, navigation.data.kepler.size()) << "ephemerides come before the first epoch";
  EXPECT_EQ(kepler_count, summary.navigation_repeats * navigation.data.kepler.size());
  test::removeSimulatedDataset(simulated);
}

}  // namespace
}  // namespace rfgo::ros_adapter
