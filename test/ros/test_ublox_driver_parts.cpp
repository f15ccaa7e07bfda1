// rfgo_ublox_node's parts without a master: source URLs, the serial (pseudo-terminal) and TCP sources, the
// receiver configuration frames and the ACK/NAK check.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <pty.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <thread>

#include "rfgo/gnss/ubx/ubx_frame_decoder.h"
#include "rfgo/ros/ublox/ublox_byte_source.h"
#include "rfgo/ros/ublox/ublox_receiver_config.h"

namespace rfgo::ros_adapter {
namespace {

std::vector<gnss::ubx::UbxFrame> decode(const std::vector<std::uint8_t>& bytes) {
  gnss::ubx::UbxFrameDecoder decoder;
  std::vector<gnss::ubx::UbxFrame> frames;
  decoder.push(bytes.data(), bytes.size(), &frames);
  EXPECT_EQ(decoder.counters().checksum_failures, 0u);
  return frames;
}

TEST(UbloxDriverParts, SourceUrlsAreParsedAndBadOnesNamed) {
  ByteSourceAddress address;
  std::string error;
  ASSERT_TRUE(parseByteSourceAddress("serial:///dev/ttyACM0", &address, &error));
  EXPECT_EQ(address.kind, ByteSourceKind::kSerial);
  EXPECT_EQ(address.path, "/dev/ttyACM0");
  ASSERT_TRUE(parseByteSourceAddress("tcp://localhost:5000", &address, &error));
  EXPECT_EQ(address.host, "localhost");
  EXPECT_EQ(address.port, 5000);
  ASSERT_TRUE(parseByteSourceAddress("file:///tmp/log.ubx", &address, &error));
  EXPECT_EQ(address.kind, ByteSourceKind::kFile);
  EXPECT_FALSE(parseByteSourceAddress("tcp://localhost", &address, &error));
  EXPECT_NE(error.find("tcp://host:port"), std::string::npos);
  EXPECT_FALSE(parseByteSourceAddress("/dev/ttyACM0", &address, &error));
  EXPECT_FALSE(parseByteSourceAddress("serial://", &address, &error));
  EXPECT_EQ(openByteSource({ByteSourceKind::kSerial, "/dev/rfgo_no_such_device", "", 0}, 115200, &error), nullptr);
  EXPECT_NE(error.find("rfgo_no_such_device"), std::string::npos);
  EXPECT_EQ(openByteSource({ByteSourceKind::kSerial, "/dev/null", "", 0}, 12345, &error), nullptr);
  EXPECT_NE(error.find("baud"), std::string::npos);
}

TEST(UbloxDriverParts, SerialSourceReadsAndWritesThroughAPseudoTerminal) {
  int master = -1, slave = -1;
  char name[256] = {};
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  std::string error;
  auto source = openByteSource({ByteSourceKind::kSerial, name, "", 0}, 460800, &error);
  ASSERT_TRUE(source) << error;
  const std::vector<std::uint8_t> sent = encodeUbxFrame(0x02, 0x15, std::vector<std::uint8_t>(300, 0xAB));
  ASSERT_EQ(::write(master, sent.data(), sent.size()), static_cast<ssize_t>(sent.size()));
  std::vector<std::uint8_t> received, buffer(128);
  for (int i = 0; i < 50 && received.size() < sent.size(); ++i) {
    const long got = source->read(buffer.data(), buffer.size(), 100);
    ASSERT_GE(got, 0) << source->error();
    received.insert(received.end(), buffer.begin(), buffer.begin() + got);
  }
  EXPECT_EQ(received, sent) << "raw bytes: no line processing, no echo";
  EXPECT_EQ(source->read(buffer.data(), buffer.size(), 50), 0) << "timeout, not end of stream";
  ASSERT_TRUE(source->write(sent.data(), 8));
  std::uint8_t echoed[8] = {};
  ASSERT_EQ(::read(master, echoed, 8), 8);
  EXPECT_EQ(std::memcmp(echoed, sent.data(), 8), 0);
  ::close(slave);
  ::close(master);
}

TEST(UbloxDriverParts, TcpSourceReadsAStream) {
  const int server = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(server, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  socklen_t length = sizeof address;
  ASSERT_EQ(::getsockname(server, reinterpret_cast<sockaddr*>(&address), &length), 0);
  ASSERT_EQ(::listen(server, 1), 0);
  const std::vector<std::uint8_t> sent = encodeUbxFrame(0x01, 0x07, std::vector<std::uint8_t>(92, 1));
  std::thread peer([&] {
    const int client = ::accept(server, nullptr, nullptr);
    ASSERT_EQ(::write(client, sent.data(), sent.size()), static_cast<ssize_t>(sent.size()));
    ::close(client);  // then end of stream
  });
  std::string error;
  auto source = openByteSource({ByteSourceKind::kTcp, "", "127.0.0.1", ntohs(address.sin_port)}, 0, &error);
  ASSERT_TRUE(source) << error;
  std::vector<std::uint8_t> received, buffer(64);
  long got = 0;
  while ((got = source->read(buffer.data(), buffer.size(), 1000)) > 0) received.insert(received.end(), buffer.begin(), buffer.begin() + got);
  EXPECT_EQ(got, -1) << "the peer closed: end of stream";
  EXPECT_EQ(received, sent);
  peer.join();
  ::close(server);
}

TEST(UbloxDriverParts, F9ConfigurationIsOneValsetWithTheMessageOutputKeysOfThePort) {
  const auto frames = receiverConfigurationFrames(UbloxFamily::kF9, UbloxPort::kUsb, false);
  ASSERT_EQ(frames.size(), 1u);
  const auto decoded = decode(frames[0]);
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0].message_class, 0x06);
  EXPECT_EQ(decoded[0].message_id, 0x8A);
  const std::vector<std::uint8_t> expected = {0x00, 0x01, 0x00, 0x00,              // version, RAM layer, reserved
                                              0xa7, 0x02, 0x91, 0x20, 0x01,        // CFG-MSGOUT-UBX_RXM_RAWX_USB = 1
                                              0x34, 0x02, 0x91, 0x20, 0x01,        // CFG-MSGOUT-UBX_RXM_SFRBX_USB = 1
                                              0x09, 0x00, 0x91, 0x20, 0x01};       // CFG-MSGOUT-UBX_NAV_PVT_USB = 1
  EXPECT_EQ(decoded[0].payload, expected);
  const auto uart1 = decode(receiverConfigurationFrames(UbloxFamily::kF9, UbloxPort::kUart1, true)[0]);
  EXPECT_EQ(uart1[0].payload[1], 0x03) << "RAM and battery-backed layers";
  EXPECT_EQ(uart1[0].payload[4], 0xa5) << "CFG-MSGOUT-UBX_RXM_RAWX_UART1 = 0x209102a5";
}

TEST(UbloxDriverParts, M8ConfigurationIsOneCfgMsgPerMessageAndTheAckNakIsChecked) {
  const auto frames = receiverConfigurationFrames(UbloxFamily::kM8, UbloxPort::kUart1, false);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(decode(frames[0])[0].payload, (std::vector<std::uint8_t>{0x02, 0x15, 0x01}));  // RXM-RAWX every epoch
  EXPECT_EQ(decode(frames[1])[0].payload, (std::vector<std::uint8_t>{0x02, 0x13, 0x01}));  // RXM-SFRBX
  UbloxConfigurationCheck check(frames);
  auto answer = [](std::uint8_t id, std::uint8_t acknowledged_class, std::uint8_t acknowledged_id) {
    return decode(encodeUbxFrame(0x05, id, {acknowledged_class, acknowledged_id}))[0];
  };
  check.onFrame(answer(0x01, 0x06, 0x01));  // ACK-ACK of the first CFG-MSG
  check.onFrame(answer(0x00, 0x06, 0x01));  // ACK-NAK of the second
  EXPECT_EQ(check.state(0), AckState::kAcknowledged);
  EXPECT_EQ(check.state(1), AckState::kRejected);
  EXPECT_EQ(check.state(2), AckState::kPending);
  EXPECT_FALSE(check.allSettled());
  check.onFrame(answer(0x01, 0x06, 0x8A));  // an ACK of another message settles nothing
  EXPECT_EQ(check.state(2), AckState::kPending);
  check.onFrame(answer(0x01, 0x06, 0x01));
  EXPECT_TRUE(check.allSettled());
  EXPECT_FALSE(check.allAcknowledged());
  EXPECT_EQ(check.summary(), "CFG-MSG 02 15 acknowledged; CFG-MSG 02 13 rejected (NAK); CFG-MSG 01 07 acknowledged");
}

}  // namespace
}  // namespace rfgo::ros_adapter
