// rostest: rfgo_node fed the simulated open-sky drive with faults injected one after the other. For
// every fault it records what the node logged (/rosout WARN/ERROR from rfgo_node), the worst
// /diagnostics level and message in the fault's window, and the time from the fault's end to the first good
// fix again (STATUS_FIX within 5 m of the truth); it checks that the node keeps running, warns naming the
// topic, reports WARN/ERROR and recovers, and prints the fault table (docs/node.md).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/NavSatFix.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>

#include "fault_schedule.h"
#include "rfgo/FusionStatus.h"
#include "rfgo/eval/trajectory_io.h"
#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/ros/message_conversion.h"
#include "simulated_drive_inputs.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using namespace rfgo;
using test_faults::Fault;
using test_faults::FaultKind;

/// What was observed during one fault's window: from its start to 3 s (wall time) after its end, the time
/// the node's warnings (/rosout_agg) and the 1 Hz diagnostics need to arrive.
struct Observation {
  double start_wall_s = -1.0, end_wall_s = -1.0;
  std::string first_warning;            ///< first WARN/ERROR logged by rfgo_node in the window
  std::vector<std::string> all_warnings;  ///< every WARN/ERROR logged by rfgo_node in the window
  std::size_t warnings = 0;
  std::uint8_t worst_level = 0;         ///< worst /diagnostics level of rfgo's statuses
  std::string worst_message;            ///< preferring a message that was not shown when the window opened
  bool worst_is_new = false;
  std::set<std::string> baseline;       ///< status messages shown when the window opened
  double recovered_after_s = std::numeric_limits<double>::quiet_NaN();  ///< fault end -> good fix [s]
};

/// CPU time of the process whose command line names rfgo_node [s]; NaN if not found.
double rfgoNodeCpuSeconds() {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    std::ifstream cmdline(entry.path() / "cmdline");
    std::string command;
    std::getline(cmdline, command, '\0');
    if (command.find("rfgo/rfgo_node") == std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string field;
    for (int i = 0; i < 13 && stat >> field; ++i) {}
    double user = 0.0, system = 0.0;
    stat >> user >> system;
    return (user + system) / static_cast<double>(::sysconf(_SC_CLK_TCK));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

constexpr double kObserveAfterWallS = 3.0;

TEST(NodeFaults, SurvivesEachFaultWarnsAndRecovers) {
  const test::SimulatedDriveInputs drive = test::loadSimulatedDrive("open_sky");
  const auto& [failure, observations, navigation, samples, truth, wheel_speed] = drive;
  ASSERT_TRUE(failure.empty()) << failure;
  ASSERT_FALSE(samples.empty());
  const double start_s = samples.front().time_s;
  const std::vector<Fault> faults = test_faults::schedule();
  std::vector<Observation> seen(faults.size());
  const gnss::LeapSecondTable leap_seconds;
  double data_s = 0.0;  // the data time being published, after start [s]

  const auto in_window = [&](std::size_t f) {
    const double now_s = ros::WallTime::now().toSec();
    return seen[f].start_wall_s >= 0.0 && now_s >= seen[f].start_wall_s &&
           (seen[f].end_wall_s < 0.0 || now_s <= seen[f].end_wall_s + kObserveAfterWallS);
  };
  std::set<std::string> latest_messages;  // of the newest /diagnostics array
  ros::NodeHandle node;
  auto rosout = node.subscribe<rosgraph_msgs::Log>("/rosout", 10000, [&](const rosgraph_msgs::Log::ConstPtr& log) {
    if (log->name != "/rfgo_node" || log->level < rosgraph_msgs::Log::WARN) return;
    for (std::size_t f = 0; f < faults.size(); ++f) {
      if (!in_window(f)) continue;
      if (seen[f].warnings++ == 0) seen[f].first_warning = log->msg;
      seen[f].all_warnings.push_back(log->msg);
    }
  });
  auto diagnostics = node.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& array) {
        for (const auto& status : array->status) {
          if (status.name.find("rfgo") == std::string::npos) continue;
          const std::string text = status.name + ": " + status.message;
          for (std::size_t f = 0; f < faults.size(); ++f) {
            if (!in_window(f) || status.level > 2) continue;
            const bool is_new = seen[f].baseline.count(text) == 0;
            if (status.level > seen[f].worst_level || (is_new && !seen[f].worst_is_new && status.level >= seen[f].worst_level)) {
              seen[f].worst_level = std::max<std::uint8_t>(seen[f].worst_level, status.level);
              seen[f].worst_message = text;
              seen[f].worst_is_new = is_new;
            }
          }
        }
        latest_messages.clear();
        for (const auto& status : array->status) latest_messages.insert(status.name + ": " + status.message);
      });
  // The wheel odometry is fused: FusionStatus says so at the keyframes, through the GNSS outage too.
  std::size_t wheel_speed_fused = 0, outage_keyframes_with_wheels = 0;
  auto fusion_status = node.subscribe<rfgo::FusionStatus>("/fusion_status", 1000, [&](const rfgo::FusionStatus::ConstPtr& status) {
    wheel_speed_fused += status->wheel_speed_used ? 1 : 0;
    outage_keyframes_with_wheels +=
        status->wheel_speed_used && status->state_reason.find("vehicle constraints") != std::string::npos ? 1 : 0;
  });
  std::size_t truth_index = 0, good_fixes_at_end = 0;
  auto fixes = node.subscribe<sensor_msgs::NavSatFix>("/fix", 1000, [&](const sensor_msgs::NavSatFix::ConstPtr& fix) {
    if (fix->status.status != sensor_msgs::NavSatStatus::STATUS_FIX) return;
    const gnss::GnssTime time = ros_adapter::fromRosTime(fix->header.stamp, leap_seconds);
    while (truth_index + 1 < truth.points.size() && truth.points[truth_index].time < time - 0.05) ++truth_index;
    if (std::abs(truth.points[truth_index].time - time) > 0.05) return;
    const Eigen::Vector3d estimate = geodesy::geodeticToEcef(
        {geodesy::degToRad(fix->latitude), geodesy::degToRad(fix->longitude), fix->altitude});
    const geodesy::LocalEnuFrame local(truth.points[truth_index].position_ecef_m);
    if (local.ecefToEnu(estimate).head<2>().norm() > 5.0) return;
    const double fix_s = time.gpsSeconds() - start_s;
    for (std::size_t f = 0; f < faults.size(); ++f) {
      if (fix_s >= faults[f].end_s && std::isnan(seen[f].recovered_after_s)) seen[f].recovered_after_s = fix_s - faults[f].end_s;
    }
    if (fix_s > faults.back().end_s + 30.0) ++good_fixes_at_end;
  });
  auto imu_publisher = node.advertise<sensor_msgs::Imu>("/imu", 20000);
  auto epoch_publisher = node.advertise<rfgo::GnssEpoch>("/gnss/epoch", 100);
  auto kepler_publisher = node.advertise<rfgo::KeplerEphemeris>("/gnss/kepler_ephemeris", 500, true);
  auto ionosphere_publisher = node.advertise<rfgo::IonosphereParameters>("/gnss/ionosphere", 1, true);
  auto wheel_publisher = node.advertise<nav_msgs::Odometry>("/wheel/odometry", 1000);
  const ros::WallTime connect_deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while ((imu_publisher.getNumSubscribers() == 0 || epoch_publisher.getNumSubscribers() == 0 ||
          wheel_publisher.getNumSubscribers() == 0 ||
          kepler_publisher.getNumSubscribers() == 0 || fixes.getNumPublishers() == 0) &&
         ros::WallTime::now() < connect_deadline) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GT(epoch_publisher.getNumSubscribers(), 0u) << "rfgo_node did not subscribe";
  ionosphere_publisher.publish(ros_adapter::toIonosphereMessage(navigation.data.ionosphere));

  test_faults::Injector injector(faults, navigation.data.kepler, leap_seconds);
  std::size_t next_epoch = 0, next_wheel = 0;
  double next_pause_s = 0.0, flood_cpu_start = std::numeric_limits<double>::quiet_NaN(), flood_cpu_s = 0.0;
  ros::WallTime flood_wall_start;
  double flood_wall_s = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const imu::ImuSample& sample = samples[i];
    data_s = sample.time_s - start_s;
    const double wall_s = ros::WallTime::now().toSec();
    for (std::size_t f = 0; f < faults.size(); ++f) {
      if (seen[f].start_wall_s < 0.0 && data_s >= faults[f].start_s) {
        seen[f].start_wall_s = wall_s;
        seen[f].baseline = latest_messages;
      }
      if (seen[f].end_wall_s < 0.0 && data_s >= faults[f].end_s) seen[f].end_wall_s = wall_s;
    }
    for (const rfgo::KeplerEphemeris& message : injector.ephemerisMessages(data_s)) kepler_publisher.publish(message);
    while (next_epoch < observations.epochs.size() &&
           observations.epochs[next_epoch].time.gpsSeconds() + 0.05 <= sample.time_s) {
      const gnss::ObservationEpoch& epoch = observations.epochs[next_epoch++];
      for (const rfgo::GnssEpoch& message : injector.epochMessages(epoch, epoch.time.gpsSeconds() - start_s)) {
        epoch_publisher.publish(message);
      }
    }
    while (next_wheel < wheel_speed.size() && wheel_speed[next_wheel].time_s <= sample.time_s) {
      for (const nav_msgs::Odometry& message : injector.wheelMessages(wheel_speed[next_wheel], data_s)) {
        wheel_publisher.publish(message);
      }
      ++next_wheel;
    }
    const imu::ImuSample next = i + 1 < samples.size() ? samples[i + 1] : sample;
    for (const sensor_msgs::Imu& message : injector.imuMessages(sample, next, data_s)) imu_publisher.publish(message);
    const bool flooding = injector.active(FaultKind::kImuFlood, data_s);
    if (flooding && std::isnan(flood_cpu_start)) {
      flood_cpu_start = rfgoNodeCpuSeconds();
      flood_wall_start = ros::WallTime::now();
    }
    if (!flooding && !std::isnan(flood_cpu_start) && flood_wall_s == 0.0) {
      flood_cpu_s = rfgoNodeCpuSeconds() - flood_cpu_start;
      flood_wall_s = (ros::WallTime::now() - flood_wall_start).toSec();
    }
    if (data_s >= next_pause_s) {
      // 0.1 s of data per pause: about 3x real time, 1x during the flood (a real 2 kHz stream).
      next_pause_s += 0.1;
      ros::spinOnce();
      ros::WallDuration(flooding ? 0.1 : 0.033).sleep();
    }
  }
  const ros::WallTime drain_deadline = ros::WallTime::now() + ros::WallDuration(5.0);
  while (ros::WallTime::now() < drain_deadline) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }

  std::string table = "| fault | data time [s] | rfgo_node logged (first of n in the window) | worst /diagnostics | recovered after [s] |\n"
                      "|---|---|---|---|---|\n";
  char line[2048];
  for (std::size_t f = 0; f < faults.size(); ++f) {
    const char* levels[] = {"OK", "WARN", "ERROR"};
    std::snprintf(line, sizeof(line), "| %s | %.0f-%.0f | %s (%zu) | %s: %s | %.1f |\n", faults[f].name.c_str(),
                  faults[f].start_s, faults[f].end_s, seen[f].first_warning.c_str(), seen[f].warnings,
                  levels[seen[f].worst_level], seen[f].worst_message.c_str(), seen[f].recovered_after_s);
    table += line;
  }
  std::snprintf(line, sizeof(line), "\nIMU flood: rfgo_node used %.2f s CPU in %.2f s wall (%.0f %% of one core)\n",
                flood_cpu_s, flood_wall_s, 100.0 * flood_cpu_s / std::max(flood_wall_s, 1e-9));
  table += line;
  std::printf("%s", table.c_str());
  std::fflush(stdout);
  std::ofstream(fs::temp_directory_path() / "rfgo_node_fault_table.md") << table;

  for (std::size_t f = 0; f < faults.size(); ++f) {
    SCOPED_TRACE(faults[f].name);
    EXPECT_GE(seen[f].worst_level, diagnostic_msgs::DiagnosticStatus::WARN) << "diagnostics must report the fault";
    if (!faults[f].expected_in_log.empty()) {
      // A warning in the window names the topic and the field (others may come first: a GNSS outage bridged by the
      // vehicle constraints is reported by the estimator before the epoch topic counts as silent).
      EXPECT_GT(seen[f].warnings, 0u);
      const bool named = std::any_of(seen[f].all_warnings.begin(), seen[f].all_warnings.end(), [&](const std::string& w) {
        return w.find(faults[f].expected_in_log) != std::string::npos;
      });
      EXPECT_TRUE(named) << "no warning contains '" << faults[f].expected_in_log << "'; first: " << seen[f].first_warning;
    }
    EXPECT_LT(seen[f].recovered_after_s, 40.0) << "no good fix within 40 s after the fault";
  }
  EXPECT_GT(good_fixes_at_end, 10u) << "the node must keep producing good fixes";
  std::printf("wheel speed fused at %zu outputs, %zu of them keyframes in GNSS outages\n", wheel_speed_fused,
              outage_keyframes_with_wheels);
  EXPECT_GT(wheel_speed_fused, 200u);
  EXPECT_GT(outage_keyframes_with_wheels, 40u) << "the 60 s outage is bridged by keyframes with the wheel speed";
  EXPECT_LT(flood_cpu_s, 1.5 * flood_wall_s) << "CPU must stay bounded during the IMU flood";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_node_faults");
  ros::NodeHandle node;
  return RUN_ALL_TESTS();
}
