// rfgo_bag_info on bags written here: it lists the topics rfgo can use with their counts (and not the others),
// prints the roslaunch line that plays them into rfgo_node, and says so when a bag has nothing to replay or
// cannot be read.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <std_msgs/String.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rfgo/GnssEpoch.h"
#include "test_support.h"
#include "ublox_msgs/RxmRAWX.h"
#include "ublox_msgs/RxmSFRBX.h"

namespace rfgo::ros_adapter {
namespace {
namespace fs = std::filesystem;

struct ToolRun {
  int exit_code = -1;
  std::string output;
};

ToolRun bagInfo(const fs::path& bag) {
  const fs::path log = bag.string() + ".log";
  const std::string command = test::toolPath("rfgo_bag_info").string() + " " + bag.string() + " > " + log.string() + " 2>&1";
  ToolRun run;
  run.exit_code = WEXITSTATUS(std::system(command.c_str()));
  std::ifstream file(log);
  std::ostringstream text;
  text << file.rdbuf();
  run.output = text.str();
  return run;
}

template <typename Message>
void writeSome(rosbag::Bag* bag, const std::string& topic, int count) {
  for (int i = 0; i < count; ++i) bag->write(topic, ros::Time(1000.0 + i), Message());
}

TEST(BagInfo, ListsTheUsableTopicsAndPrintsTheLaunchLine) {
  const fs::path path = test::scratchDirectory("bag_info") / "driver.bag";
  {
    rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
    writeSome<sensor_msgs::Imu>(&bag, "/imu/data", 20);
    writeSome<ublox_msgs::RxmRAWX>(&bag, "/ublox/rxmraw", 5);
    writeSome<ublox_msgs::RxmSFRBX>(&bag, "/ublox/rxmsfrb", 7);
    writeSome<sensor_msgs::NavSatFix>(&bag, "/ublox/fix", 5);
    writeSome<std_msgs::String>(&bag, "/chatter", 3);
  }
  const ToolRun run = bagInfo(path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("4 topics rfgo can use"), std::string::npos) << run.output;
  for (const char* line : {"/imu/data", "/ublox/rxmraw", "/ublox/rxmsfrb", "/ublox/fix"}) {
    EXPECT_NE(run.output.find(line), std::string::npos) << line << "\n" << run.output;
  }
  EXPECT_NE(run.output.find("ublox_msgs/RxmSFRBX                 7 msgs"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("/chatter"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("roslaunch rfgo replay_bag.launch bag:=" + path.string() +
                            " imu_topic:=/imu/data ublox_rawx_topic:=/ublox/rxmraw ublox_sfrbx_topic:=/ublox/rxmsfrb\n"),
            std::string::npos)
      << run.output;
}

TEST(BagInfo, PrefersRfgoEpochsAndSaysWhenNothingCanBeReplayed) {
  const fs::path directory = test::scratchDirectory("bag_info");
  {
    rosbag::Bag bag((directory / "dataset.bag").string(), rosbag::bagmode::Write);
    writeSome<sensor_msgs::Imu>(&bag, "/imu", 10);
    writeSome<rfgo::GnssEpoch>(&bag, "/gnss/epoch", 2);
    writeSome<ublox_msgs::RxmRAWX>(&bag, "/ublox/rxmraw", 2);
  }
  const ToolRun dataset = bagInfo(directory / "dataset.bag");
  ASSERT_EQ(dataset.exit_code, 0) << dataset.output;
  EXPECT_NE(dataset.output.find("imu_topic:=/imu gnss_topic:=/gnss/epoch\n"), std::string::npos) << dataset.output;
  {
    rosbag::Bag bag((directory / "fix_only.bag").string(), rosbag::bagmode::Write);
    writeSome<sensor_msgs::Imu>(&bag, "/imu", 10);
    writeSome<sensor_msgs::NavSatFix>(&bag, "/fix", 2);
  }
  const ToolRun fix_only = bagInfo(directory / "fix_only.bag");
  ASSERT_EQ(fix_only.exit_code, 0) << fix_only.output;
  EXPECT_NE(fix_only.output.find("imu_topic:=/imu navsatfix_topic:=/fix\n"), std::string::npos) << fix_only.output;
  {
    rosbag::Bag bag((directory / "imu_only.bag").string(), rosbag::bagmode::Write);
    writeSome<sensor_msgs::Imu>(&bag, "/imu", 10);
  }
  const ToolRun imu_only = bagInfo(directory / "imu_only.bag");
  EXPECT_EQ(imu_only.exit_code, 3) << imu_only.output;
  EXPECT_NE(imu_only.output.find("nothing to replay"), std::string::npos) << imu_only.output;
  std::ofstream(directory / "not_a.bag") << "hello";
  const ToolRun broken = bagInfo(directory / "not_a.bag");
  EXPECT_EQ(broken.exit_code, 1) << broken.output;
  EXPECT_NE(broken.output.find((directory / "not_a.bag").string() + ": cannot read the bag"), std::string::npos) << broken.output;
}

// A wheel odometry topic (nav_msgs/Odometry, or geometry_msgs/TwistStamped with its type) joins the launch line;
// the odometry and fix that rfgo_node itself published into the bag are not offered as inputs.
TEST(BagInfo, OffersTheWheelOdometryButNotTheFusionNodesOwnOutputs) {
  const fs::path directory = test::scratchDirectory("bag_info");
  {
    rosbag::Bag bag((directory / "vehicle.bag").string(), rosbag::bagmode::Write);
    writeSome<sensor_msgs::Imu>(&bag, "/imu", 10);
    writeSome<rfgo::GnssEpoch>(&bag, "/gnss/epoch", 2);
    writeSome<nav_msgs::Odometry>(&bag, "/wheel/odometry", 4);
    auto header = boost::make_shared<ros::M_string>();
    (*header)["callerid"] = "/rfgo_node";
    for (int i = 0; i < 6; ++i) bag.write("/rfgo_node/odometry", ros::Time(1000.0 + i), nav_msgs::Odometry(), header);
    for (int i = 0; i < 6; ++i) bag.write("/rfgo_node/fix", ros::Time(1000.0 + i), sensor_msgs::NavSatFix(), header);
  }
  const ToolRun vehicle = bagInfo(directory / "vehicle.bag");
  ASSERT_EQ(vehicle.exit_code, 0) << vehicle.output;
  EXPECT_NE(vehicle.output.find("3 topics rfgo can use"), std::string::npos) << vehicle.output;
  EXPECT_EQ(vehicle.output.find("/rfgo_node/"), std::string::npos) << vehicle.output;
  EXPECT_NE(vehicle.output.find("imu_topic:=/imu gnss_topic:=/gnss/epoch wheel_odometry_topic:=/wheel/odometry\n"),
            std::string::npos)
      << vehicle.output;
  {
    rosbag::Bag bag((directory / "twist.bag").string(), rosbag::bagmode::Write);
    writeSome<sensor_msgs::Imu>(&bag, "/imu", 10);
    writeSome<rfgo::GnssEpoch>(&bag, "/gnss/epoch", 2);
    writeSome<geometry_msgs::TwistStamped>(&bag, "/vehicle/twist", 4);
  }
  const ToolRun twist = bagInfo(directory / "twist.bag");
  ASSERT_EQ(twist.exit_code, 0) << twist.output;
  EXPECT_NE(twist.output.find("wheel_odometry_topic:=/vehicle/twist wheel_odometry_type:=twist_stamped\n"), std::string::npos)
      << twist.output;
}

}  // namespace
}  // namespace rfgo::ros_adapter
