// rostest: rfgo_node with NavSatFix input (loosely coupled) on the simulated urban_canyon drive, beside a
// second rfgo_node fed the raw epochs of the same drive (tightly coupled). The fixes are the single-point
// solutions (gnss::solveSpp) of the simulated observations with their covariance, as a receiver without raw
// output would publish them. Then bad fixes: NaN latitude, STATUS_NO_FIX, a negative variance, each refused
// with a warning naming the topic and the field, and counted in diagnostics.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/NavSatFix.h>

#include <cmath>
#include <limits>
#include <map>

#include "rfgo/eval/trajectory_io.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/gnss/spp.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/ros/message_conversion.h"
#include "simulated_drive_inputs.h"
#include "test_support.h"

namespace {

using namespace rfgo;

constexpr char kFixTopic[] = "/lc/gnss/navsatfix";

sensor_msgs::NavSatFix toNavSatFix(const gnss::SppSolution& spp, const gnss::LeapSecondTable& leap_seconds) {
  sensor_msgs::NavSatFix message;
  message.header.stamp = ros_adapter::toRosTime(spp.time, leap_seconds);
  message.header.frame_id = "gnss";
  message.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  message.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
  const geodesy::Geodetic geodetic = geodesy::ecefToGeodetic(spp.position_ecef_m);
  message.latitude = geodesy::radToDeg(geodetic.latitude_rad);
  message.longitude = geodesy::radToDeg(geodetic.longitude_rad);
  message.altitude = geodetic.height_m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) message.position_covariance[3 * i + j] = spp.position_covariance_enu_m2(i, j);
  }
  message.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_KNOWN;
  return message;
}

/// The horizontal error of a geodetic fix against the truth at its stamp; NaN without truth within 50 ms.
double horizontalError(const eval::Trajectory& truth, const gnss::GnssTime& time, const Eigen::Vector3d& ecef_m) {
  for (const auto& point : truth.points) {
    if (std::abs(point.time - time) > 0.05) continue;
    return geodesy::LocalEnuFrame(point.position_ecef_m).ecefToEnu(ecef_m).head<2>().norm();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

struct FixErrors {
  std::map<double, double> error_by_time_s;  ///< fused fixes only (STATUS_FIX), GPS seconds -> 2D error [m]
  double rmse(const std::map<double, double>& over) const {
    double sum = 0.0;
    std::size_t count = 0;
    for (const auto& [time_s, unused] : over) {
      const auto found = error_by_time_s.find(time_s);
      if (found == error_by_time_s.end()) continue;
      sum += found->second * found->second;
      ++count;
    }
    return count ? std::sqrt(sum / static_cast<double>(count)) : std::numeric_limits<double>::quiet_NaN();
  }
};

TEST(NavSatFixDrive, LooselyCoupledBeatsItsFixesBesideTheTightlyCoupledRun) {
  const test::SimulatedDriveInputs drive = test::loadSimulatedDrive("urban_canyon");
  const auto& [failure, observations, navigation, samples, truth, wheel_speed] = drive;
  (void)wheel_speed;
  ASSERT_TRUE(failure.empty()) << failure;
  ASSERT_FALSE(samples.empty());
  const gnss::LeapSecondTable leap_seconds;

  // The receiver's fixes: a single-point solution per epoch (epochs without one publish nothing).
  gnss::EphemerisStore store;
  store.add(navigation.data);
  std::vector<sensor_msgs::NavSatFix> spp_messages;
  FixErrors spp_errors;
  for (const gnss::ObservationEpoch& epoch : observations.epochs) {
    const gnss::SppSolution spp = gnss::solveSpp(epoch, store, gnss::SppOptions());
    if (!spp.valid) continue;
    spp_messages.push_back(toNavSatFix(spp, leap_seconds));
    spp_errors.error_by_time_s[epoch.time.gpsSeconds()] = horizontalError(truth, epoch.time, spp.position_ecef_m);
  }
  ASSERT_GT(spp_messages.size(), observations.epochs.size() * 9 / 10);

  ros::NodeHandle node;
  std::map<std::string, FixErrors> fused;  // "tc", "lc"
  std::size_t lc_statuses = 0;
  auto subscribe_fix = [&](const std::string& name) {
    return node.subscribe<sensor_msgs::NavSatFix>("/" + name + "/fix", 1000, [&, name](const sensor_msgs::NavSatFix::ConstPtr& m) {
      if (m->status.status != sensor_msgs::NavSatStatus::STATUS_FIX) return;
      const gnss::GnssTime time = ros_adapter::fromRosTime(m->header.stamp, leap_seconds);
      const Eigen::Vector3d ecef = geodesy::geodeticToEcef(
          {geodesy::degToRad(m->latitude), geodesy::degToRad(m->longitude), m->altitude});
      fused[name].error_by_time_s[time.gpsSeconds()] = horizontalError(truth, time, ecef);
    });
  };
  auto tc_fixes = subscribe_fix("tc");
  auto lc_fixes = subscribe_fix("lc");
  auto lc_status = node.subscribe<rfgo::FusionStatus>("/lc/fusion_status", 1000,
                                                      [&](const rfgo::FusionStatus::ConstPtr&) { ++lc_statuses; });
  std::vector<std::string> lc_warnings;
  auto rosout = node.subscribe<rosgraph_msgs::Log>("/rosout", 10000, [&](const rosgraph_msgs::Log::ConstPtr& log) {
    if (log->name == "/lc/rfgo_node" && log->level >= rosgraph_msgs::Log::WARN) lc_warnings.push_back(log->msg);
  });
  double lc_issues_in_diagnostics = 0.0;
  auto diagnostics = node.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& array) {
        for (const auto& status : array->status) {
          for (const auto& value : status.values) {
            if (value.key == std::string(kFixTopic) + " issues") lc_issues_in_diagnostics = std::stod(value.value);
          }
        }
      });
  auto imu_publisher = node.advertise<sensor_msgs::Imu>("/imu", 5000);
  auto epoch_publisher = node.advertise<rfgo::GnssEpoch>("/tc/gnss/epoch", 100);
  auto kepler_publisher = node.advertise<rfgo::KeplerEphemeris>("/tc/gnss/kepler_ephemeris", 500, true);
  auto ionosphere_publisher = node.advertise<rfgo::IonosphereParameters>("/tc/gnss/ionosphere", 1, true);
  auto navsatfix_publisher = node.advertise<sensor_msgs::NavSatFix>(kFixTopic, 100);
  const ros::WallTime connect_deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while ((imu_publisher.getNumSubscribers() < 2 || epoch_publisher.getNumSubscribers() == 0 ||
          navsatfix_publisher.getNumSubscribers() == 0 || kepler_publisher.getNumSubscribers() == 0 ||
          lc_fixes.getNumPublishers() == 0 || tc_fixes.getNumPublishers() == 0) &&
         ros::WallTime::now() < connect_deadline) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_EQ(imu_publisher.getNumSubscribers(), 2u) << "both rfgo_node instances subscribe to /imu";
  ASSERT_GT(navsatfix_publisher.getNumSubscribers(), 0u) << "rfgo_node did not subscribe to " << kFixTopic;

  ionosphere_publisher.publish(ros_adapter::toIonosphereMessage(navigation.data.ionosphere));
  for (const gnss::KeplerEphemeris& ephemeris : navigation.data.kepler) {
    kepler_publisher.publish(ros_adapter::toKeplerEphemerisMessage(ephemeris));
  }
  ros::WallDuration(0.5).sleep();
  // IMU, epochs and fixes in arrival order (50 ms after their time), 1 s of data every 1/10 s.
  std::size_t next_epoch = 0, next_fix = 0;
  double next_pause_s = samples.front().time_s + 1.0;
  for (const imu::ImuSample& sample : samples) {
    while (next_epoch < observations.epochs.size() && observations.epochs[next_epoch].time.gpsSeconds() + 0.05 <= sample.time_s) {
      epoch_publisher.publish(ros_adapter::toGnssEpochMessage(observations.epochs[next_epoch++], leap_seconds));
    }
    while (next_fix < spp_messages.size() &&
           ros_adapter::fromRosTime(spp_messages[next_fix].header.stamp, leap_seconds).gpsSeconds() + 0.05 <= sample.time_s) {
      navsatfix_publisher.publish(spp_messages[next_fix++]);
    }
    imu_publisher.publish(ros_adapter::toImuMessage(sample, leap_seconds));
    if (sample.time_s >= next_pause_s) {
      next_pause_s += 1.0;
      ros::spinOnce();
      ros::WallDuration(0.1).sleep();
    }
  }
  const ros::WallTime drain_deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (lc_statuses < next_fix && ros::WallTime::now() < drain_deadline) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  ros::WallDuration(1.0).sleep();
  ros::spinOnce();

  // Accuracy: each fused run over its own fused epochs, and the SPP fixes over the epochs the NavSatFix run fused.
  const FixErrors& lc = fused["lc"];
  const FixErrors& tc = fused["tc"];
  const double lc_rmse = lc.rmse(lc.error_by_time_s);
  const double tc_rmse = tc.rmse(tc.error_by_time_s);
  const double spp_rmse_same_epochs = spp_errors.rmse(lc.error_by_time_s);
  const double availability = static_cast<double>(lc.error_by_time_s.size()) / static_cast<double>(observations.epochs.size());
  std::printf("urban_canyon, %zu epochs: NavSatFix (loosely coupled) 2D RMSE %.3f m on %zu fused epochs (%.1f %%); "
              "its SPP fixes there %.3f m; raw epochs (tightly coupled) 2D RMSE %.3f m on %zu fused epochs\n",
              observations.epochs.size(), lc_rmse, lc.error_by_time_s.size(), 100.0 * availability,
              spp_rmse_same_epochs, tc_rmse, tc.error_by_time_s.size());
  ASSERT_TRUE(std::isfinite(lc_rmse));
  EXPECT_GT(availability, 0.95);
  EXPECT_LT(lc_rmse, spp_rmse_same_epochs) << "fused with the IMU, the fixes must get better";
  EXPECT_TRUE(std::isfinite(tc_rmse));

  // Bad fixes after the drive: each refused with a warning that names the topic and the field.
  const gnss::GnssTime after = observations.epochs.back().time + 1.0;
  sensor_msgs::NavSatFix nan_fix = spp_messages.back(), no_fix = spp_messages.back(), negative = spp_messages.back();
  nan_fix.latitude = std::numeric_limits<double>::quiet_NaN();
  no_fix.status.status = sensor_msgs::NavSatStatus::STATUS_NO_FIX;
  negative.position_covariance[0] = -1.0;
  const std::size_t warnings_before = lc_warnings.size();
  const double issues_before = lc_issues_in_diagnostics;
  double offset_s = 0.0;
  for (sensor_msgs::NavSatFix* bad : {&nan_fix, &no_fix, &negative}) {
    bad->header.stamp = ros_adapter::toRosTime(after + (offset_s += 1.0), leap_seconds);
    navsatfix_publisher.publish(*bad);
  }
  const ros::WallTime warn_deadline = ros::WallTime::now() + ros::WallDuration(5.0);
  while ((lc_warnings.size() < warnings_before + 3 || lc_issues_in_diagnostics < issues_before + 3.0) && ros::WallTime::now() < warn_deadline) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  const std::vector<std::string> new_warnings(lc_warnings.begin() + static_cast<long>(warnings_before), lc_warnings.end());
  for (const char* field : {"latitude", "status", "position_covariance[0]"}) {
    bool named = false;
    for (const std::string& warning : new_warnings) {
      named = named || (warning.find(kFixTopic) != std::string::npos && warning.find(std::string(": ") + field + ":") != std::string::npos);
    }
    EXPECT_TRUE(named) << "no warning names " << kFixTopic << " and " << field;
  }
  EXPECT_GE(lc_issues_in_diagnostics, issues_before + 3.0) << "the refused fixes are counted in diagnostics";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_navsatfix_drive");
  ros::NodeHandle node;
  return RUN_ALL_TESTS();
}
