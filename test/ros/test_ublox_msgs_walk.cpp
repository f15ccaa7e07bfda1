// ublox_msgs input: the message types are those of the ublox driver (MD5 sums as published by its 1.5.0 release);
// the walk's rover.ubx written as a bag of ublox_msgs/RxmRAWX and RxmSFRBX (as the driver records it) and played
// into rfgo_ublox_node's topic mode gives the epochs and ephemerides whose fixes (the offline replay of the node's
// output with the walk's IMU) are within 1 mm of `rfgo_replay --ubx` on the log itself. Messages of the wrong type
// or length are refused with a warning naming the topic and the field. Skips visibly without the shared data.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <rosgraph_msgs/Log.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <cstdint>
#include <mutex>

#include "rfgo/GlonassEphemeris.h"
#include "rfgo/GnssEpoch.h"
#include "rfgo/IonosphereParameters.h"
#include "rfgo/KeplerEphemeris.h"
#include "rfgo/app/configuration_loader.h"
#include "rfgo/app/offline_replay.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/ros/message_conversion.h"
#include "rfgo/ros/ublox/ublox_msgs_conversion.h"
#include "test_support.h"

namespace rfgo::ros_adapter {
namespace {
namespace fs = std::filesystem;

// Published by the ublox driver's generated code (ublox_msgs 1.5.0, ROS Noetic).
constexpr const char* kRawxMd5 = "a2df4b27b6a2a1565e42f5669dbb11b5";
constexpr const char* kRawxMeasMd5 = "d6a580262875bf83a377ba14dcdd659f";
constexpr const char* kSfrbxMd5 = "c76473d828cc8e80de3a2d83cd6b9dff";

/// Warnings of rfgo_ublox_node seen on /rosout.
class RosoutWatch {
 public:
  explicit RosoutWatch(ros::NodeHandle& node)
      : subscriber_(node.subscribe<rosgraph_msgs::Log>("/rosout", 1000, [this](const rosgraph_msgs::Log::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (m->level >= rosgraph_msgs::Log::WARN) text_ += m->msg + "\n";
        })) {}
  /// Waits up to 10 s for a warning holding every one of `parts`.
  bool waitFor(const std::vector<std::string>& parts) {
    for (const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(10.0); ros::WallTime::now() < end;) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        for (std::size_t line = 0; line < text_.size();) {
          const std::size_t next = text_.find('\n', line);
          const std::string one = text_.substr(line, next - line);
          bool all = true;
          for (const std::string& part : parts) all = all && one.find(part) != std::string::npos;
          if (all) return true;
          line = next + 1;
        }
      }
      ros::WallDuration(0.1).sleep();
    }
    return false;
  }
  std::string text() {
    std::lock_guard<std::mutex> lock(mutex_);
    return text_;
  }
  /// Waits up to 10 s until `count` nodes (this one included) publish to /rosout here: a warning a node logs before this watch is
  /// connected to it is not seen.
  bool waitForPublishers(std::uint32_t count) {
    for (const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(10.0); ros::WallTime::now() < end;) {
      if (subscriber_.getNumPublishers() >= count) {
        std::printf("/rosout publishers seen: %u\n", subscriber_.getNumPublishers());
        return true;
      }
      ros::WallDuration(0.05).sleep();
    }
    return false;
  }

 private:
  std::mutex mutex_;
  std::string text_;
  ros::Subscriber subscriber_;
};

/// What rfgo_ublox_node published.
struct NodeOutput {
  std::mutex mutex;
  std::vector<gnss::ObservationEpoch> epochs;
  gnss::NavigationData navigation;
  std::size_t epochCount() {
    std::lock_guard<std::mutex> lock(mutex);
    return epochs.size();
  }
};

TEST(UbloxMsgs, TypesHaveTheDriversNamesAndMd5Sums) {
  EXPECT_STREQ(ros::message_traits::DataType<ublox_msgs::RxmRAWX>::value(), "ublox_msgs/RxmRAWX");
  EXPECT_STREQ(ros::message_traits::DataType<ublox_msgs::RxmRAWX_Meas>::value(), "ublox_msgs/RxmRAWX_Meas");
  EXPECT_STREQ(ros::message_traits::DataType<ublox_msgs::RxmSFRBX>::value(), "ublox_msgs/RxmSFRBX");
  EXPECT_STREQ(ros::message_traits::MD5Sum<ublox_msgs::RxmRAWX>::value(), kRawxMd5);
  EXPECT_STREQ(ros::message_traits::MD5Sum<ublox_msgs::RxmRAWX_Meas>::value(), kRawxMeasMd5);
  EXPECT_STREQ(ros::message_traits::MD5Sum<ublox_msgs::RxmSFRBX>::value(), kSfrbxMd5);
  EXPECT_EQ(ublox_msgs::RxmRAWX::CLASS_ID, 2);
  EXPECT_EQ(ublox_msgs::RxmRAWX::MESSAGE_ID, 21);
  EXPECT_EQ(ublox_msgs::RxmSFRBX::MESSAGE_ID, 19);
}

TEST(UbloxMsgs, RefusesWrongClassAndWrongLengthNamingTopicAndField) {
  ros::NodeHandle node;
  RosoutWatch rosout(node);
  ASSERT_TRUE(rosout.waitForPublishers(3)) << "this test and the two rfgo_ublox_node instances do not all log to /rosout yet";
  {  // An SFRBX on the RAWX topic: the wrong class.
    ros::Publisher wrong = node.advertise<ublox_msgs::RxmSFRBX>("/bad/rxmraw", 1, true);
    ublox_msgs::RxmSFRBX message;
    wrong.publish(message);
    EXPECT_TRUE(rosout.waitFor({"/bad/rxmraw", "datatype", "expected ublox_msgs/RxmRAWX", "got ublox_msgs/RxmSFRBX"}))
        << rosout.text();
    wrong.shutdown();
  }
  ros::Publisher sfrbx = node.advertise<ublox_msgs::RxmSFRBX>("/bad/rxmsfrb", 1, true);
  ublox_msgs::RxmSFRBX short_subframe;
  short_subframe.numWords = 10;
  short_subframe.dwrd = {1, 2, 3};
  sfrbx.publish(short_subframe);
  EXPECT_TRUE(rosout.waitFor({"/bad/rxmsfrb", "numWords", "says 10 data words, dwrd holds 3"})) << rosout.text();
}

TEST(UbloxMsgs, WalkBagThroughTheNodeEqualsTheOfflineReplay) {
  RFGO_REQUIRE_SHARED_DATA(ubx_path, "walk_20250828_boulder/rover.ubx");
  RFGO_REQUIRE_SHARED_DATA(imu_path, "walk_20250828_boulder/imu.csv");
  const fs::path bag_path = test::scratchDirectory("ublox_msgs_walk") / "walk_ublox_msgs.bag";
  // rover.ubx as the ublox driver records it: every RAWX and SFRBX frame as its message, stamped with the RAWX time.
  std::ifstream stream(ubx_path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  std::vector<gnss::ubx::UbxFrame> frames;
  gnss::ubx::UbxFrameDecoder().push(bytes.data(), bytes.size(), &frames);
  std::size_t rawx_written = 0, sfrbx_written = 0;
  {
    rosbag::Bag bag(bag_path.string(), rosbag::bagmode::Write);
    ros::Time stamp(1e9);
    for (const gnss::ubx::UbxFrame& frame : frames) {
      std::string error;
      ublox_msgs::RxmRAWX rawx;
      ublox_msgs::RxmSFRBX sfrbx;
      if (toRxmRawxMessage(frame, &rawx, &error)) {
        stamp = toRosTime(gnss::GnssTime::fromGpsWeekSeconds(rawx.week, rawx.rcvTOW), gnss::LeapSecondTable());
        bag.write("/ublox/rxmraw", stamp, rawx);
        ++rawx_written;
      } else if (toRxmSfrbxMessage(frame, &sfrbx, &error)) {
        bag.write("/ublox/rxmsfrb", stamp, sfrbx);
        ++sfrbx_written;
      }
    }
  }
  ASSERT_GT(rawx_written, 500u);
  ASSERT_GT(sfrbx_written, 100u);

  ros::NodeHandle node;
  NodeOutput output;
  const auto epoch_callback = [&](const rfgo::GnssEpoch::ConstPtr& m) {
    gnss::ObservationEpoch epoch;
    InputReport report;
    std::lock_guard<std::mutex> lock(output.mutex);
    if (toObservationEpoch(*m, "/gnss/epoch", &epoch, &report)) output.epochs.push_back(epoch);
  };
  const auto kepler_callback = [&](const rfgo::KeplerEphemeris::ConstPtr& m) {
    gnss::KeplerEphemeris ephemeris;
    InputReport report;
    std::lock_guard<std::mutex> lock(output.mutex);
    if (toKeplerEphemeris(*m, "/gnss/kepler_ephemeris", &ephemeris, &report)) output.navigation.kepler.push_back(ephemeris);
  };
  const auto glonass_callback = [&](const rfgo::GlonassEphemeris::ConstPtr& m) {
    gnss::GlonassEphemeris ephemeris;
    InputReport report;
    std::lock_guard<std::mutex> lock(output.mutex);
    if (toGlonassEphemeris(*m, "/gnss/glonass_ephemeris", &ephemeris, &report)) output.navigation.glonass.push_back(ephemeris);
  };
  const auto ionosphere_callback = [&](const rfgo::IonosphereParameters::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(output.mutex);
    output.navigation.ionosphere = toIonosphereCoefficients(*m);
  };
  auto ionosphere = node.subscribe<rfgo::IonosphereParameters>("/gnss/ionosphere", 100, ionosphere_callback);
  auto epochs = node.subscribe<rfgo::GnssEpoch>("/gnss/epoch", 5000, epoch_callback);
  auto kepler = node.subscribe<rfgo::KeplerEphemeris>("/gnss/kepler_ephemeris", 5000, kepler_callback);
  auto glonass = node.subscribe<rfgo::GlonassEphemeris>("/gnss/glonass_ephemeris", 5000, glonass_callback);
  ros::Publisher rawx_publisher = node.advertise<ublox_msgs::RxmRAWX>("/ublox/rxmraw", 100);
  ros::Publisher sfrbx_publisher = node.advertise<ublox_msgs::RxmSFRBX>("/ublox/rxmsfrb", 2000);
  for (const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(30.0);
       (rawx_publisher.getNumSubscribers() == 0 || sfrbx_publisher.getNumSubscribers() == 0 || epochs.getNumPublishers() == 0) &&
       ros::WallTime::now() < end;) {
    ros::WallDuration(0.1).sleep();
  }
  ASSERT_GT(rawx_publisher.getNumSubscribers(), 0u) << "rfgo_ublox_node did not subscribe to /ublox/rxmraw";
  ros::WallDuration(1.0).sleep();

  // The bag read back: its connections carry the driver's MD5 sums. Played in order, each RAWX once the node has
  // published the previous epoch (no queue overflows, the subframes of each second before its epoch).
  rosbag::Bag bag(bag_path.string(), rosbag::bagmode::Read);
  rosbag::View view(bag);
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    EXPECT_EQ(connection->md5sum, connection->topic == "/ublox/rxmraw" ? kRawxMd5 : kSfrbxMd5) << connection->topic;
  }
  std::size_t rawx_sent = 0;
  for (const rosbag::MessageInstance& message : view) {
    if (const auto rawx = message.instantiate<ublox_msgs::RxmRAWX>()) {
      for (const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(5.0);
           output.epochCount() < rawx_sent && ros::WallTime::now() < end;) {
        ros::WallDuration(0.001).sleep();
      }
      rawx_publisher.publish(rawx);
      ++rawx_sent;
    } else if (const auto sfrbx = message.instantiate<ublox_msgs::RxmSFRBX>()) {
      sfrbx_publisher.publish(sfrbx);
    }
  }
  ros::WallDuration(3.0).sleep();

  // The offline replay of the log, as rfgo_replay --ubx computes it, against the replay of the node's output.
  const app::RfgoConfiguration configuration =
      app::loadRfgoConfiguration((fs::path(RFGO_SOURCE_DIR) / "config" / "walk_boulder.yaml").string());
  app::ReplayInputs inputs;
  inputs.ubx_path = ubx_path.string();
  inputs.ubx_decoder = configuration.ubx;
  inputs.imu_path = imu_path.string();
  const app::ReplayResult offline = app::runReplay(inputs, configuration.estimator);
  InputReport imu_report;
  const std::vector<imu::ImuSample> samples = imu::readImuCsv(imu_path.string(), &imu_report);
  std::lock_guard<std::mutex> lock(output.mutex);
  EXPECT_EQ(output.epochs.size(), offline.epochs_in_file) << "every RXM-RAWX epoch went through the node";
  const app::ReplayResult through_node = app::runReplay(output.epochs, output.navigation, samples, configuration.estimator);
  std::map<long long, Eigen::Vector3d> offline_by_ms;
  for (const estimator::EpochSolution& solution : offline.solutions) {
    if (solution.valid) offline_by_ms[std::llround(solution.time.gpsSeconds() * 1e3)] = solution.position_ecef_m;
  }
  std::size_t matched = 0;
  double max_difference_m = 0.0;
  for (const estimator::EpochSolution& solution : through_node.solutions) {
    const auto found = offline_by_ms.find(std::llround(solution.time.gpsSeconds() * 1e3));
    if (!solution.valid || found == offline_by_ms.end()) continue;
    max_difference_m = std::max(max_difference_m, (solution.position_ecef_m - found->second).norm());
    ++matched;
  }
  std::printf("ublox_msgs bag: %zu RAWX + %zu SFRBX messages, %zu epochs and %zu ephemerides from the node; %zu of %zu "
              "fixes matched, max difference to rfgo_replay --ubx %.3e m\n",
              rawx_written, sfrbx_written, output.epochs.size(), output.navigation.kepler.size() + output.navigation.glonass.size(),
              matched, offline_by_ms.size(), max_difference_m);
  EXPECT_EQ(matched, offline_by_ms.size());
  EXPECT_LT(max_difference_m, 1e-3);
}

}  // namespace
}  // namespace rfgo::ros_adapter

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_ublox_msgs_walk");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
