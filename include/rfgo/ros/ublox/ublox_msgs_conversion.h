#pragma once
/// @file ublox_msgs_conversion.h
/// ublox_msgs RXM-RAWX / RXM-SFRBX messages (as the ublox driver publishes and records them) to the UBX frames they
/// were decoded from, so that the core's UBX stream decoder (gnss/ubx/ubx_stream_decoder.h) decodes them exactly as
/// it decodes a serial stream or a log; and back (for tests and bag writers). The fields map one to one onto the
/// UBX payload (ubx_rawx.h): reserved0 is the sigId of UBX protocol 27 and later. A message whose count field
/// (numMeas, numWords) disagrees with its array is refused with an issue naming the topic and the field.

#include <cstdint>
#include <string>
#include <vector>

#include "rfgo/common/input_error.h"
#include "rfgo/gnss/ubx/ubx_frame_decoder.h"
#include "ublox_msgs/RxmRAWX.h"
#include "ublox_msgs/RxmSFRBX.h"

namespace rfgo::ros_adapter {

/// The complete UBX frame (sync, class, id, length, payload, checksum) of the message; false (and reported) when
/// numMeas differs from the number of measurement blocks.
bool toUbxFrameBytes(const ublox_msgs::RxmRAWX& message, const std::string& topic, std::vector<std::uint8_t>* frame,
                     InputReport* report);
/// The same for RXM-SFRBX; false (and reported) when numWords differs from the number of data words.
bool toUbxFrameBytes(const ublox_msgs::RxmSFRBX& message, const std::string& topic, std::vector<std::uint8_t>* frame,
                     InputReport* report);

/// A decoded UBX frame as the message, as the ublox driver publishes it; false (with `error` naming the field) for
/// another class/id or a payload length that does not fit.
bool toRxmRawxMessage(const gnss::ubx::UbxFrame& frame, ublox_msgs::RxmRAWX* message, std::string* error);
bool toRxmSfrbxMessage(const gnss::ubx::UbxFrame& frame, ublox_msgs::RxmSFRBX* message, std::string* error);

}  // namespace rfgo::ros_adapter
