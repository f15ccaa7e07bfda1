// rfgo_ublox_node's configure_receiver against a simulated receiver on a pseudo-terminal: the node sends the
// configuration, the "receiver" answers ACK-ACK (F9) or ACK-NAK to one message (M8), and the node's diagnostics
// report the answer; its byte and frame counters count what the receiver sent, garbage included.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <ros/ros.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <mutex>

#include "rfgo/gnss/ubx/ubx_frame_decoder.h"
#include "rfgo/ros/ublox/ublox_receiver_config.h"

namespace rfgo::ros_adapter {
namespace {

/// rfgo_ublox_node as a child process, stopped when this goes out of scope.
class UbloxNodeProcess {
 public:
  UbloxNodeProcess(const std::string& name, const std::string& device, const std::string& family) {
    arguments_ = {std::string(RFGO_TOOL_DIR) + "/rfgo_ublox_node", "__name:=" + name, "_source:=serial://" + device,
                  "_configure_receiver:=true", "_receiver_family:=" + family, "_receiver_port:=uart1"};
    std::vector<char*> argv;
    for (std::string& argument : arguments_) argv.push_back(argument.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~UbloxNodeProcess() {
    ::kill(pid_, SIGINT);
    for (int i = 0; i < 50 && ::waitpid(pid_, nullptr, WNOHANG) != pid_; ++i) ::usleep(100000);
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, WNOHANG);
  }

 private:
  std::vector<std::string> arguments_;
  pid_t pid_ = -1;
};

/// Reads the configuration frames the node sends to the receiver side of the pseudo-terminal.
std::vector<gnss::ubx::UbxFrame> readConfiguration(int master, std::size_t expected_frames) {
  gnss::ubx::UbxFrameDecoder decoder;
  std::vector<gnss::ubx::UbxFrame> frames;
  std::uint8_t buffer[256];
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (frames.size() < expected_frames && ros::WallTime::now() < deadline) {
    const ssize_t got = ::read(master, buffer, sizeof buffer);
    if (got > 0) decoder.push(buffer, static_cast<std::size_t>(got), &frames);
    else ::usleep(10000);
  }
  return frames;
}

std::vector<std::uint8_t> decodeFirst(const std::vector<std::uint8_t>& frame) {
  gnss::ubx::UbxFrameDecoder decoder;
  std::vector<gnss::ubx::UbxFrame> frames;
  decoder.push(frame.data(), frame.size(), &frames);
  return frames.empty() ? std::vector<std::uint8_t>() : frames.front().payload;
}

std::string diagnosticValue(const diagnostic_msgs::DiagnosticStatus& status, const std::string& key) {
  for (const auto& value : status.values) {
    if (value.key == key) return value.value;
  }
  return "";
}

class UbloxConfiguration : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[256] = {};
    ASSERT_EQ(::openpty(&master_, &slave_, name, nullptr, nullptr), 0);
    ::fcntl(master_, F_SETFL, O_NONBLOCK);
    device_ = name;
    subscriber_ = node_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& message) {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& status : message->status) {
            if (status.name.find("rfgo u-blox receiver") != std::string::npos) last_ = status;
          }
        });
  }
  void TearDown() override {
    ::close(slave_);
    ::close(master_);
  }
  /// Waits until the diagnostics show `key` with a value other than `not_value`.
  diagnostic_msgs::DiagnosticStatus waitFor(const std::string& key, const std::string& not_value) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
    while (ros::WallTime::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const std::string value = diagnosticValue(last_, key);
        if (!value.empty() && value != not_value) return last_;
      }
      ros::WallDuration(0.1).sleep();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    return last_;
  }
  void write(const std::vector<std::uint8_t>& bytes) { ASSERT_EQ(::write(master_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size())); }

  ros::NodeHandle node_;
  ros::Subscriber subscriber_;
  std::mutex mutex_;
  diagnostic_msgs::DiagnosticStatus last_;
  int master_ = -1, slave_ = -1;
  std::string device_;
};

TEST_F(UbloxConfiguration, F9ValsetAcknowledged) {
  UbloxNodeProcess ublox("rfgo_ublox_f9", device_, "f9");
  const auto frames = readConfiguration(master_, 1);
  ASSERT_EQ(frames.size(), 1u) << "no CFG-VALSET received";
  EXPECT_EQ(frames[0].message_id, 0x8A);
  EXPECT_EQ(frames[0].payload, decodeFirst(receiverConfigurationFrames(UbloxFamily::kF9, UbloxPort::kUart1, false)[0]));
  // The receiver: NMEA noise, the ACK, then a frame with a wrong checksum.
  const std::string nmea = "$GNGGA,,,,,,0,00,99.99,,,,,,*56\r\n";
  write(std::vector<std::uint8_t>(nmea.begin(), nmea.end()));
  write(encodeUbxFrame(0x05, 0x01, {0x06, 0x8A}));
  std::vector<std::uint8_t> corrupted = encodeUbxFrame(0x01, 0x07, std::vector<std::uint8_t>(92, 0));
  corrupted.back() ^= 0xFF;
  write(corrupted);
  const auto status = waitFor("receiver configuration", "waiting for ACK/NAK");
  EXPECT_EQ(diagnosticValue(status, "receiver configuration"), "CFG-VALSET acknowledged");
  const auto counted = waitFor("checksum failures", "0");
  EXPECT_EQ(diagnosticValue(counted, "checksum failures"), "1");
  EXPECT_EQ(diagnosticValue(counted, "frames"), "1") << "the ACK";
  EXPECT_EQ(diagnosticValue(counted, "bytes"), std::to_string(nmea.size() + 10 + corrupted.size()));
  EXPECT_EQ(counted.level, diagnostic_msgs::DiagnosticStatus::WARN) << "no RXM-RAWX epoch yet";
}

TEST_F(UbloxConfiguration, M8NakIsReported) {
  UbloxNodeProcess ublox("rfgo_ublox_m8", device_, "m8");
  const auto frames = readConfiguration(master_, 3);
  ASSERT_EQ(frames.size(), 3u) << "expected three CFG-MSG";
  write(encodeUbxFrame(0x05, 0x01, {0x06, 0x01}));
  write(encodeUbxFrame(0x05, 0x00, {0x06, 0x01}));  // the receiver refuses SFRBX (e.g. an M8N without raw data)
  write(encodeUbxFrame(0x05, 0x01, {0x06, 0x01}));
  const auto status = waitFor("receiver configuration", "waiting for ACK/NAK");
  EXPECT_EQ(diagnosticValue(status, "receiver configuration"),
            "CFG-MSG 02 15 acknowledged; CFG-MSG 02 13 rejected (NAK); CFG-MSG 01 07 acknowledged");
}

}  // namespace
}  // namespace rfgo::ros_adapter

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_ublox_configuration");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
