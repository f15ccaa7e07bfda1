#include "rfgo/ros/ublox/ublox_receiver_config.h"

#include <cstdio>

namespace rfgo::ros_adapter {
namespace {

constexpr std::uint8_t kClassCfg = 0x06, kIdCfgMsg = 0x01, kIdCfgValset = 0x8A;
constexpr std::uint8_t kClassAck = 0x05, kIdAckAck = 0x01, kIdAckNak = 0x00;

/// CFG-MSGOUT keys (u-blox F9 interface description, "CFG-MSGOUT"), per port: UART1, UART2, USB.
struct MessageOutputKeys {
  std::uint32_t uart1, uart2, usb;
};
constexpr MessageOutputKeys kRawxKeys{0x209102a5, 0x209102a6, 0x209102a7};
constexpr MessageOutputKeys kSfrbxKeys{0x20910232, 0x20910233, 0x20910234};
constexpr MessageOutputKeys kNavPvtKeys{0x20910007, 0x20910008, 0x20910009};

std::uint32_t keyFor(const MessageOutputKeys& keys, UbloxPort port) {
  switch (port) {
    case UbloxPort::kUart1: return keys.uart1;
    case UbloxPort::kUart2: return keys.uart2;
    case UbloxPort::kUsb: return keys.usb;
  }
  return keys.usb;
}

void appendU32(std::vector<std::uint8_t>* bytes, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes->push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

}  // namespace

bool parseUbloxFamily(const std::string& text, UbloxFamily* family) {
  if (text == "f9") *family = UbloxFamily::kF9;
  else if (text == "m8") *family = UbloxFamily::kM8;
  else return false;
  return true;
}

bool parseUbloxPort(const std::string& text, UbloxPort* port) {
  if (text == "uart1") *port = UbloxPort::kUart1;
  else if (text == "uart2") *port = UbloxPort::kUart2;
  else if (text == "usb") *port = UbloxPort::kUsb;
  else return false;
  return true;
}

std::vector<std::uint8_t> encodeUbxFrame(std::uint8_t message_class, std::uint8_t message_id,
                                         const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> frame;
  frame.reserve(payload.size() + 8);
  for (std::uint8_t byte : {gnss::ubx::kSync1, gnss::ubx::kSync2, message_class, message_id,
                            static_cast<std::uint8_t>(payload.size() & 0xFF), static_cast<std::uint8_t>(payload.size() >> 8)}) {
    frame.push_back(byte);
  }
  for (std::uint8_t byte : payload) frame.push_back(byte);
  const auto checksum = gnss::ubx::ubxChecksum(frame.data() + 2, frame.size() - 2);
  frame.push_back(checksum[0]);
  frame.push_back(checksum[1]);
  return frame;
}

std::vector<std::vector<std::uint8_t>> receiverConfigurationFrames(UbloxFamily family, UbloxPort port, bool persist) {
  if (family == UbloxFamily::kF9) {
    std::vector<std::uint8_t> payload = {0x00, static_cast<std::uint8_t>(persist ? 0x03 : 0x01), 0x00, 0x00};
    for (const MessageOutputKeys& keys : {kRawxKeys, kSfrbxKeys, kNavPvtKeys}) {
      appendU32(&payload, keyFor(keys, port));
      payload.push_back(1);  // output rate: once per navigation epoch
    }
    return {encodeUbxFrame(kClassCfg, kIdCfgValset, payload)};
  }
  return {encodeUbxFrame(kClassCfg, kIdCfgMsg, {gnss::ubx::kClassRxm, gnss::ubx::kIdRxmRawx, 1}),
          encodeUbxFrame(kClassCfg, kIdCfgMsg, {gnss::ubx::kClassRxm, gnss::ubx::kIdRxmSfrbx, 1}),
          encodeUbxFrame(kClassCfg, kIdCfgMsg, {gnss::ubx::kClassNav, gnss::ubx::kIdNavPvt, 1})};
}

UbloxConfigurationCheck::UbloxConfigurationCheck(std::vector<std::vector<std::uint8_t>> frames)
    : frames_(std::move(frames)), states_(frames_.size(), AckState::kPending) {}

void UbloxConfigurationCheck::onFrame(const gnss::ubx::UbxFrame& frame) {
  if (frame.message_class != kClassAck || (frame.message_id != kIdAckAck && frame.message_id != kIdAckNak) ||
      frame.payload.size() < 2) {
    return;
  }
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (states_[i] != AckState::kPending) continue;
    if (frames_[i][2] == frame.payload[0] && frames_[i][3] == frame.payload[1]) {
      states_[i] = frame.message_id == kIdAckAck ? AckState::kAcknowledged : AckState::kRejected;
      return;
    }
  }
}

bool UbloxConfigurationCheck::allSettled() const {
  for (AckState state : states_) {
    if (state == AckState::kPending) return false;
  }
  return true;
}

bool UbloxConfigurationCheck::allAcknowledged() const {
  for (AckState state : states_) {
    if (state != AckState::kAcknowledged) return false;
  }
  return true;
}

std::string UbloxConfigurationCheck::summary() const {
  std::string text;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    char line[96];
    const bool valset = frames_[i][3] == kIdCfgValset;
    if (valset) std::snprintf(line, sizeof line, "CFG-VALSET");
    else std::snprintf(line, sizeof line, "CFG-MSG %02x %02x", frames_[i][6], frames_[i][7]);
    text += std::string(text.empty() ? "" : "; ") + line +
            (states_[i] == AckState::kAcknowledged ? " acknowledged"
             : states_[i] == AckState::kRejected   ? " rejected (NAK)"
                                                   : " not answered");
  }
  return text;
}

}  // namespace rfgo::ros_adapter
