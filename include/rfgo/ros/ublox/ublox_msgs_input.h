#pragma once
/// @file ublox_msgs_input.h
/// rfgo_ublox_node's topic mode (~source: ublox_msgs): RXM-RAWX and RXM-SFRBX as the ublox driver publishes them
/// (ublox_msgs/RxmRAWX on ~rawx_topic, default /ublox/rxmraw; ublox_msgs/RxmSFRBX on ~sfrbx_topic, default
/// /ublox/rxmsfrb), live or from a bag. Each message becomes its UBX frame again (ublox_msgs_conversion.h) and goes
/// through the same core stream decoder as the serial and file sources, so the epochs and ephemerides published
/// (GnssOutputPublisher) are those of the log the driver read. A message of another type on either topic (class),
/// or whose count field disagrees with its array (length), is refused with a throttled warning naming the topic
/// and the field, and counted in diagnostics.

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <topic_tools/shape_shifter.h>

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "rfgo/common/input_error.h"
#include "rfgo/gnss/ubx/ubx_stream_decoder.h"
#include "rfgo/ros/ublox/ublox_gnss_output.h"

namespace rfgo::ros_adapter {

class UbloxMessagesInput {
 public:
  UbloxMessagesInput(ros::NodeHandle& node, ros::NodeHandle& private_node);

 private:
  void onRawx(const topic_tools::ShapeShifter::ConstPtr& message);
  void onSfrbx(const topic_tools::ShapeShifter::ConstPtr& message);
  /// Checks the type of one message on `topic`, converts it to its UBX frame and decodes it; counts it in `count`.
  template <typename Message>
  void handle(const topic_tools::ShapeShifter& message, const std::string& topic, std::size_t* count);
  /// True when the message on `topic` has the expected datatype and MD5; else warns and counts.
  bool checkType(const topic_tools::ShapeShifter& message, const std::string& topic, const std::string& datatype,
                 const std::string& md5);
  /// Decodes one UBX frame and publishes what it completes.
  void decodeFrame(const std::vector<std::uint8_t>& frame);
  void warn(const InputIssue& issue);
  void report(diagnostic_updater::DiagnosticStatusWrapper& status);

  GnssOutputPublisher output_;
  ros::Subscriber rawx_subscriber_, sfrbx_subscriber_;
  std::string rawx_topic_, sfrbx_topic_;
  diagnostic_updater::Updater updater_;
  ros::Timer diagnostics_timer_;

  std::mutex mutex_;  ///< guards the decoder and the counters (callbacks vs diagnostics)
  gnss::ubx::UbxStreamDecoder decoder_;
  static constexpr double kWarningPeriodS = 5.0;   ///< one warning per topic and field per period
  std::map<std::string, ros::WallTime> last_warning_;   ///< by "topic|field"
  std::size_t rawx_messages_ = 0, sfrbx_messages_ = 0, rejected_messages_ = 0, malformed_payloads_ = 0;
};

}  // namespace rfgo::ros_adapter
