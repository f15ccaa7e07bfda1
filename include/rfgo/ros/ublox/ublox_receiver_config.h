#pragma once
/// @file ublox_receiver_config.h
/// rfgo_ublox_node's `configure_receiver`: the UBX messages that make a receiver output RXM-RAWX, RXM-SFRBX
/// (and NAV-PVT, for comparison) on the port it is connected to, and the check of each message's ACK/NAK.
///  - F9 (ZED-F9P, protocol >= 27): one UBX-CFG-VALSET (0x06 0x8A): version 0, layers (RAM, optionally BBR),
///    2 reserved bytes, then key (U4) / value (U1) pairs CFG-MSGOUT-UBX_RXM_RAWX_<port>,
///    CFG-MSGOUT-UBX_RXM_SFRBX_<port>, CFG-MSGOUT-UBX_NAV_PVT_<port> = 1 (every navigation epoch).
///  - M8 (NEO-M8T, protocol < 27): one UBX-CFG-MSG (0x06 0x01) per message in its 3-byte form
///    (class, id, rate), which sets the rate on the port the message arrives on.
/// The receiver answers each with UBX-ACK-ACK (0x05 0x01) or UBX-ACK-NAK (0x05 0x00), payload = the class and
/// id of the acknowledged message. No ROS here.

#include <cstdint>
#include <string>
#include <vector>

#include "rfgo/gnss/ubx/ubx_frame_decoder.h"

namespace rfgo::ros_adapter {

enum class UbloxFamily : std::uint8_t { kF9, kM8 };
enum class UbloxPort : std::uint8_t { kUart1, kUart2, kUsb };

/// "f9"/"m8" and "uart1"/"uart2"/"usb"; false for anything else.
bool parseUbloxFamily(const std::string& text, UbloxFamily* family);
bool parseUbloxPort(const std::string& text, UbloxPort* port);

/// A complete UBX frame (sync, class, id, length, payload, checksum).
std::vector<std::uint8_t> encodeUbxFrame(std::uint8_t message_class, std::uint8_t message_id,
                                         const std::vector<std::uint8_t>& payload);

/// The configuration frames for a receiver family on a port (F9: one VALSET; M8: three CFG-MSG).
/// persist: F9 also writes the battery-backed layer (survives a power cycle with a backup battery).
std::vector<std::vector<std::uint8_t>> receiverConfigurationFrames(UbloxFamily family, UbloxPort port, bool persist);

/// The answer to a configuration frame.
enum class AckState : std::uint8_t { kPending, kAcknowledged, kRejected };

/// Follows the ACK/NAK of the configuration frames sent, in order.
class UbloxConfigurationCheck {
 public:
  /// The frames to send (receiverConfigurationFrames()).
  explicit UbloxConfigurationCheck(std::vector<std::vector<std::uint8_t>> frames);
  const std::vector<std::vector<std::uint8_t>>& frames() const { return frames_; }
  /// Feeds a received frame: an ACK-ACK/NAK of the oldest pending frame's class and id settles it.
  void onFrame(const gnss::ubx::UbxFrame& frame);
  AckState state(std::size_t index) const { return states_.at(index); }
  bool allSettled() const;
  bool allAcknowledged() const;
  /// "CFG-VALSET acknowledged", "CFG-MSG 02 15 rejected (NAK)", ... one line per frame.
  std::string summary() const;

 private:
  std::vector<std::vector<std::uint8_t>> frames_;
  std::vector<AckState> states_;
};

}  // namespace rfgo::ros_adapter
