#include "rfgo/ros/ublox/ublox_msgs_conversion.h"

#include <cstring>

#include "rfgo/ros/ublox/ublox_receiver_config.h"

namespace rfgo::ros_adapter {
namespace {

constexpr std::size_t kRawxHeaderBytes = 16, kRawxBlockBytes = 32, kSfrbxHeaderBytes = 8;

/// Appends the little-endian bytes of a value (the host is little endian, as ROS serialization assumes).
template <typename Value>
void append(std::vector<std::uint8_t>* bytes, Value value) {
  std::uint8_t raw[sizeof(Value)];
  std::memcpy(raw, &value, sizeof(Value));
  bytes->insert(bytes->end(), raw, raw + sizeof(Value));
}

template <typename Value>
Value readAt(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
  Value value;
  std::memcpy(&value, bytes.data() + offset, sizeof(Value));
  return value;
}

void appendBlock(const ublox_msgs::RxmRAWX_Meas& block, std::vector<std::uint8_t>* payload) {
  append(payload, block.prMes);
  append(payload, block.cpMes);
  append(payload, block.doMes);
  for (std::uint8_t byte : {block.gnssId, block.svId, block.reserved0, block.freqId}) payload->push_back(byte);
  append(payload, block.locktime);
  append(payload, block.cno);
  for (std::uint8_t byte : {block.prStdev, block.cpStdev, block.doStdev, block.trkStat, block.reserved1}) payload->push_back(byte);
}

ublox_msgs::RxmRAWX_Meas readBlock(const std::vector<std::uint8_t>& payload, std::size_t at) {
  ublox_msgs::RxmRAWX_Meas block;
  block.prMes = readAt<double>(payload, at);
  block.cpMes = readAt<double>(payload, at + 8);
  block.doMes = readAt<float>(payload, at + 16);
  block.gnssId = payload[at + 20];
  block.svId = payload[at + 21];
  block.reserved0 = payload[at + 22];
  block.freqId = payload[at + 23];
  block.locktime = readAt<std::uint16_t>(payload, at + 24);
  block.cno = readAt<std::int8_t>(payload, at + 26);
  block.prStdev = payload[at + 27];
  block.cpStdev = payload[at + 28];
  block.doStdev = payload[at + 29];
  block.trkStat = payload[at + 30];
  block.reserved1 = payload[at + 31];
  return block;
}

/// True when the count field agrees with its array; else reports it naming the topic and the field.
bool countAgrees(std::size_t said, std::size_t held, const std::string& topic, const std::string& field,
                 const std::string& what, InputReport* report) {
  if (said == held) return true;
  report->add({topic, 0, field, "says " + std::to_string(said) + " " + what + ", " + (field == "numMeas" ? "meas" : "dwrd") +
                                    " holds " + std::to_string(held) + "; message skipped"});
  ++report->skipped_records;
  return false;
}

}  // namespace

bool toUbxFrameBytes(const ublox_msgs::RxmRAWX& message, const std::string& topic, std::vector<std::uint8_t>* frame,
                     InputReport* report) {
  if (!countAgrees(message.numMeas, message.meas.size(), topic, "numMeas", "measurement blocks", report)) return false;
  std::vector<std::uint8_t> payload;
  payload.reserve(kRawxHeaderBytes + kRawxBlockBytes * message.meas.size());
  append(&payload, message.rcvTOW);
  append(&payload, message.week);
  append(&payload, message.leapS);
  for (std::uint8_t byte : {message.numMeas, message.recStat, message.version, message.reserved1[0], message.reserved1[1]}) {
    payload.push_back(byte);
  }
  for (const ublox_msgs::RxmRAWX_Meas& block : message.meas) appendBlock(block, &payload);
  *frame = encodeUbxFrame(ublox_msgs::RxmRAWX::CLASS_ID, ublox_msgs::RxmRAWX::MESSAGE_ID, payload);
  return true;
}

bool toUbxFrameBytes(const ublox_msgs::RxmSFRBX& message, const std::string& topic, std::vector<std::uint8_t>* frame,
                     InputReport* report) {
  if (!countAgrees(message.numWords, message.dwrd.size(), topic, "numWords", "data words", report)) return false;
  std::vector<std::uint8_t> payload{message.gnssId, message.svId,    message.reserved0, message.freqId,
                                    message.numWords, message.chn, message.version,   message.reserved1};
  for (std::uint32_t word : message.dwrd) append(&payload, word);
  *frame = encodeUbxFrame(ublox_msgs::RxmSFRBX::CLASS_ID, ublox_msgs::RxmSFRBX::MESSAGE_ID, payload);
  return true;
}

bool toRxmRawxMessage(const gnss::ubx::UbxFrame& frame, ublox_msgs::RxmRAWX* message, std::string* error) {
  if (frame.message_class != ublox_msgs::RxmRAWX::CLASS_ID || frame.message_id != ublox_msgs::RxmRAWX::MESSAGE_ID) {
    *error = "class/id: not RXM-RAWX";
    return false;
  }
  const std::vector<std::uint8_t>& payload = frame.payload;
  if (payload.size() < kRawxHeaderBytes || payload.size() != kRawxHeaderBytes + kRawxBlockBytes * payload[11]) {
    *error = "numMeas: payload of " + std::to_string(payload.size()) + " bytes does not fit";
    return false;
  }
  message->rcvTOW = readAt<double>(payload, 0);
  message->week = readAt<std::uint16_t>(payload, 8);
  message->leapS = readAt<std::int8_t>(payload, 10);
  message->numMeas = payload[11];
  message->recStat = payload[12];
  message->version = payload[13];
  message->reserved1 = {payload[14], payload[15]};
  message->meas.clear();
  for (std::size_t n = 0; n < message->numMeas; ++n) message->meas.push_back(readBlock(payload, kRawxHeaderBytes + kRawxBlockBytes * n));
  return true;
}

bool toRxmSfrbxMessage(const gnss::ubx::UbxFrame& frame, ublox_msgs::RxmSFRBX* message, std::string* error) {
  if (frame.message_class != ublox_msgs::RxmSFRBX::CLASS_ID || frame.message_id != ublox_msgs::RxmSFRBX::MESSAGE_ID) {
    *error = "class/id: not RXM-SFRBX";
    return false;
  }
  const std::vector<std::uint8_t>& payload = frame.payload;
  if (payload.size() < kSfrbxHeaderBytes || payload.size() != kSfrbxHeaderBytes + 4u * payload[4]) {
    *error = "numWords: payload of " + std::to_string(payload.size()) + " bytes does not fit";
    return false;
  }
  message->gnssId = payload[0];
  message->svId = payload[1];
  message->reserved0 = payload[2];
  message->freqId = payload[3];
  message->numWords = payload[4];
  message->chn = payload[5];
  message->version = payload[6];
  message->reserved1 = payload[7];
  message->dwrd.clear();
  for (std::size_t n = 0; n < message->numWords; ++n) message->dwrd.push_back(readAt<std::uint32_t>(payload, kSfrbxHeaderBytes + 4 * n));
  return true;
}

}  // namespace rfgo::ros_adapter
