// Live path: the walk's rover.ubx is streamed through a pseudo-terminal at recorded speed (by its
// RXM-RAWX time tags, the IMU samples of imu.csv interleaved on the same clock) into rfgo_ublox_node, whose
// epochs and ephemerides feed rfgo_node. The fixes rfgo_node publishes must equal the offline replay of the
// same file (app::runReplay with ubx_path, i.e. `rfgo_replay --ubx`) within 0.05 m.
// Both nodes are started by this test (it makes the pseudo-terminal, then the nodes with its path) and run with
// the walk's configuration plus a solver time budget large enough never to cut a solve (the offline replay is
// limited by iterations only). rfgo_ublox_node is given the log's ephemerides at start-up (navigation_files),
// as the replay has them from the start. Skips visibly without the shared data.
#include <algorithm>
#include <gtest/gtest.h>
#include <pty.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <cmath>

#include "rfgo/app/offline_replay.h"
#include "rfgo/app/configuration_loader.h"
#include "rfgo/gnss/ubx/ubx_frame_decoder.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/ros/message_conversion.h"
#include "test_support.h"

namespace rfgo::ros_adapter {
namespace {
namespace fs = std::filesystem;

/// A child process started by the test, stopped (SIGINT, then SIGKILL) when this goes out of scope.
class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& arguments) : arguments_(arguments) {
    std::vector<char*> argv;  // built before fork(): the child only calls execv
    for (std::string& argument : arguments_) argv.push_back(argument.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execv(argv[0], argv.data());
      std::perror("execv");
      ::_exit(127);
    }
  }
  ~ChildProcess() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGINT);
    for (int i = 0; i < 50; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
      ::usleep(100000);
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  bool running() const { return pid_ > 0 && ::waitpid(pid_, nullptr, WNOHANG) == 0; }

 private:
  std::vector<std::string> arguments_;
  pid_t pid_ = -1;
};

/// The log cut into pieces, each ending with a complete UBX frame (bytes between frames kept), with the data
/// time at which it is sent: a RAWX frame at its rcvTow, anything else with the latest RAWX time.
struct TimedChunk {
  double gps_seconds = 0.0;
  std::vector<std::uint8_t> bytes;
};

std::vector<TimedChunk> timedChunks(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  gnss::ubx::UbxFrameDecoder splitter;
  std::vector<TimedChunk> chunks;
  TimedChunk current;
  double latest_s = -1.0;
  std::vector<gnss::ubx::UbxFrame> frames;
  for (std::uint8_t byte : bytes) {
    current.bytes.push_back(byte);
    frames.clear();
    splitter.push(&byte, 1, &frames);
    if (frames.empty()) continue;
    const gnss::ubx::UbxFrame& frame = frames.front();
    if (frame.message_class == gnss::ubx::kClassRxm && frame.message_id == gnss::ubx::kIdRxmRawx && frame.payload.size() >= 10) {
      double tow = 0.0;
      std::memcpy(&tow, frame.payload.data(), sizeof tow);
      latest_s = (frame.payload[8] | frame.payload[9] << 8) * 604800.0 + tow;
    }
    current.gps_seconds = latest_s;
    chunks.push_back(std::move(current));
    current = TimedChunk();
  }
  if (!current.bytes.empty()) {
    current.gps_seconds = latest_s;
    chunks.push_back(std::move(current));
  }
  // Frames before the first RAWX go with it.
  double first_s = -1.0;
  for (const TimedChunk& chunk : chunks) {
    if (chunk.gps_seconds > 0.0) {
      first_s = chunk.gps_seconds;
      break;
    }
  }
  for (TimedChunk& chunk : chunks) {
    if (chunk.gps_seconds < 0.0) chunk.gps_seconds = first_s;
  }
  return chunks;
}

TEST(UbloxLiveWalk, FixesThroughThePseudoTerminalEqualTheOfflineReplay) {
  RFGO_REQUIRE_SHARED_DATA(ubx_path, "walk_20250828_boulder/rover.ubx");
  RFGO_REQUIRE_SHARED_DATA(imu_path, "walk_20250828_boulder/imu.csv");
  const fs::path directory = fs::temp_directory_path() / ("rfgo_ublox_live_" + std::to_string(::getpid()));
  fs::create_directories(directory);
  // The walk's configuration, with a solve time budget that never binds.
  const fs::path config_path = directory / "walk_live.yaml";
  {
    std::ifstream walk(fs::path(RFGO_SOURCE_DIR) / "config" / "walk_boulder.yaml");
    std::stringstream text;
    text << walk.rdbuf();
    ASSERT_EQ(text.str().find("\nsolver:"), std::string::npos) << "walk_boulder.yaml gained a solver section: merge it here";
    std::ofstream config(config_path);
    config << text.str() << "\nsolver:\n  max_solver_time_s: 30.0\n";
  }
  const app::RfgoConfiguration configuration = app::loadRfgoConfiguration(config_path.string());
  const estimator::EstimatorOptions& options = configuration.estimator;

  // The offline reference, as rfgo_replay --ubx computes it.
  app::ReplayInputs inputs;
  inputs.ubx_path = ubx_path.string();
  inputs.ubx_decoder = configuration.ubx;
  inputs.imu_path = imu_path.string();
  const app::ReplayResult offline = app::runReplay(inputs, options);
  std::map<long long, Eigen::Vector3d> offline_by_ms;
  for (const estimator::EpochSolution& solution : offline.solutions) {
    if (solution.valid) offline_by_ms[std::llround(solution.time.gpsSeconds() * 1e3)] = solution.position_ecef_m;
  }
  ASSERT_GT(offline_by_ms.size(), 500u);

  // The pseudo-terminal and the two nodes.
  int master = -1, slave = -1;
  char slave_name[256] = {};
  ASSERT_EQ(::openpty(&master, &slave, slave_name, nullptr, nullptr), 0) << std::strerror(errno);
  const std::string tools = RFGO_TOOL_DIR;
  // The IMU of GNSS time t carries the stamp t - imu.time_offset_s and arrives then (recorded speed): with a
  // negative offset the node must wait that much longer for the IMU to cover an epoch.
  const double imu_wait_s = 0.5 + std::max(0.0, -options.imu_time_offset_s) + options.sequencer.imu_lead_s;
  ChildProcess fusion({tools + "/rfgo_node", "__name:=rfgo_node", "_config_file:=" + config_path.string(),
                       "_imu_wait_s:=" + std::to_string(imu_wait_s), "_publish_tf:=false"});
  ChildProcess ublox({tools + "/rfgo_ublox_node", "__name:=rfgo_ublox_node", std::string("_source:=serial://") + slave_name,
                      "_baud_rate:=115200", "_navigation_files:=[" + ubx_path.string() + "]"});

  ros::NodeHandle node;
  std::mutex mutex;
  std::vector<sensor_msgs::NavSatFix> fixes;
  std::size_t epochs_seen = 0;
  auto fix_subscriber = node.subscribe<sensor_msgs::NavSatFix>("/fix", 2000, [&](const sensor_msgs::NavSatFix::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    fixes.push_back(*m);
  });
  auto epoch_subscriber = node.subscribe<rfgo::GnssEpoch>("/gnss/epoch", 2000, [&](const rfgo::GnssEpoch::ConstPtr&) {
    std::lock_guard<std::mutex> lock(mutex);
    ++epochs_seen;
  });
  auto imu_publisher = node.advertise<sensor_msgs::Imu>("/imu", 5000);
  const ros::WallTime connect_deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  while ((imu_publisher.getNumSubscribers() == 0 || fix_subscriber.getNumPublishers() == 0 ||
          epoch_subscriber.getNumPublishers() == 0) && ros::WallTime::now() < connect_deadline) {
    ros::WallDuration(0.1).sleep();
  }
  ASSERT_GT(imu_publisher.getNumSubscribers(), 0u) << "rfgo_node did not subscribe to /imu";
  ASSERT_GT(epoch_subscriber.getNumPublishers(), 0u) << "rfgo_ublox_node did not advertise /gnss/epoch";
  ros::WallDuration(2.0).sleep();  // rfgo_node connects to the ublox node and receives the preloaded ephemerides

  // Stream at recorded speed: UBX bytes to the pseudo-terminal, IMU samples to /imu, on one clock.
  const std::vector<TimedChunk> chunks = timedChunks(ubx_path);
  InputReport imu_report;
  const std::vector<imu::ImuSample> samples = imu::readImuCsv(imu_path.string(), &imu_report);
  ASSERT_FALSE(chunks.empty());
  const gnss::LeapSecondTable leap_seconds;
  const double start_s = std::min(chunks.front().gps_seconds, samples.front().time_s);
  const ros::WallTime start_wall = ros::WallTime::now();
  std::size_t next_chunk = 0, next_sample = 0, bytes_written = 0;
  while (next_chunk < chunks.size() || next_sample < samples.size()) {
    const bool chunk_first = next_sample >= samples.size() ||
                             (next_chunk < chunks.size() && chunks[next_chunk].gps_seconds <= samples[next_sample].time_s);
    const double due_s = chunk_first ? chunks[next_chunk].gps_seconds : samples[next_sample].time_s;
    const ros::WallTime due = start_wall + ros::WallDuration(due_s - start_s);
    if (ros::WallTime::now() < due) (due - ros::WallTime::now()).sleep();
    if (chunk_first) {
      const std::vector<std::uint8_t>& bytes = chunks[next_chunk++].bytes;
      std::size_t done = 0;
      while (done < bytes.size()) {
        const ssize_t wrote = ::write(master, bytes.data() + done, bytes.size() - done);
        ASSERT_GT(wrote, 0) << std::strerror(errno);
        done += static_cast<std::size_t>(wrote);
      }
      bytes_written += bytes.size();
    } else {
      const imu::ImuSample& sample = samples[next_sample++];
      imu_publisher.publish(toImuMessage(sample, leap_seconds, "imu"));
    }
  }
  // Let the last epochs through (the node releases an epoch without IMU after imu_wait_s).
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::WallTime::now() < end) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (fixes.size() >= offline_by_ms.size()) break;
    }
    ros::WallDuration(0.2).sleep();
  }
  EXPECT_TRUE(fusion.running()) << "rfgo_node died";
  EXPECT_TRUE(ublox.running()) << "rfgo_ublox_node died";
  ::close(master);
  ::close(slave);

  std::lock_guard<std::mutex> lock(mutex);
  std::size_t matched = 0;
  double max_difference_m = 0.0;
  std::set<long long> live_times;
  for (const sensor_msgs::NavSatFix& fix : fixes) {
    const gnss::GnssTime time = fromRosTime(fix.header.stamp, leap_seconds);
    const long long key = std::llround(time.gpsSeconds() * 1e3);
    live_times.insert(key);
    const auto found = offline_by_ms.find(key);
    if (found == offline_by_ms.end()) {
      std::printf("live fix at GPST %.3f s of week has no offline solution\n", time.gpsTimeOfWeek());
      continue;
    }
    const Eigen::Vector3d live = geodesy::geodeticToEcef(
        {geodesy::degToRad(fix.latitude), geodesy::degToRad(fix.longitude), fix.altitude});
    const double difference_m = (live - found->second).norm();
    if (difference_m > max_difference_m || matched % 50 == 0) {
      std::printf("  GPST %.3f s of week: live - offline %.4f m\n", time.gpsTimeOfWeek(), difference_m);
    }
    max_difference_m = std::max(max_difference_m, difference_m);
    ++matched;
  }
  std::size_t missing_printed = 0;
  for (const auto& [key, position] : offline_by_ms) {
    if (!live_times.count(key) && missing_printed++ < 10) {
      std::printf("offline solution at GPST %.3f s of week has no live fix\n", std::fmod(key * 1e-3, 604800.0));
    }
  }
  std::printf("live path: %zu bytes through %s, %zu epochs published, %zu fixes, %zu matched to the %zu offline "
              "solutions, max difference %.2e m\n",
              bytes_written, slave_name, epochs_seen, fixes.size(), matched, offline_by_ms.size(), max_difference_m);
  EXPECT_EQ(epochs_seen, offline.epochs_in_file) << "every RXM-RAWX epoch went through the node";
  EXPECT_GE(matched, offline_by_ms.size() * 98 / 100);
  EXPECT_LT(max_difference_m, 0.05);
  fs::remove_all(directory);
}

}  // namespace
}  // namespace rfgo::ros_adapter

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_ublox_live_walk");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
