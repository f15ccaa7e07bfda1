#pragma once
/// @file ublox_node.h
/// rfgo_ublox_node: a u-blox receiver (or its recorded log) to the topics rfgo_node reads. A thin adapter on
/// the core's UBX stream decoder (gnss/ubx/ubx_stream_decoder.h): bytes from the source
/// (ublox_byte_source.h) go to the decoder, its epochs, ephemerides and ionosphere are published through
/// GnssOutputPublisher (gnss/epoch; latched, periodically repeated ephemerides and ionosphere).
///
/// Parameters (private):
///   source                serial:///dev/ttyACM0 | tcp://host:port | file:///path.ubx (required); the value
///                         ublox_msgs selects the topic mode instead (ublox_msgs_input.h)
///   baud_rate             serial baud rate (115200)
///   file_rate             file: 1 = recorded speed by the RAWX time tags, k = k times, 0 = as fast as possible (1)
///   configure_receiver    send the RAWX/SFRBX/NAV-PVT configuration and check its ACK/NAK (false)
///   receiver_family       f9 (CFG-VALSET) or m8 (CFG-MSG) ("f9"); receiver_port uart1|uart2|usb ("usb", F9 only)
///   persist_configuration F9: also write the battery-backed layer (false)
///   navigation_files      RINEX nav or UBX logs whose ephemerides are published at start-up ([]), e.g. from a
///                         previous session, so that the fusion need not wait for the broadcast subframes
///   ephemeris_repeat_s    re-publication period of the navigation data (30)
///   antenna_frame         frame_id of the epochs ("": rfgo_node's antenna_frame)
///   epoch_stale_after_s   diagnostics WARN when no epoch came for this long (2)
///   reconnect_interval_s  retry period of a source that cannot be opened or was lost (1)
/// Publishes also ublox/receiver_fix (sensor_msgs/NavSatFix from NAV-PVT, for comparison only) and
/// diagnostics: bytes, frames, checksum failures, bad lengths, garbage, per-message rates, epochs,
/// ephemerides, subframe check failures, time since the last epoch, the source state and the
/// configuration answer.

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rfgo/gnss/ubx/ubx_frame_decoder.h"
#include "rfgo/gnss/ubx/ubx_stream_decoder.h"
#include "rfgo/ros/ublox/ublox_byte_source.h"
#include "rfgo/ros/ublox/ublox_gnss_output.h"
#include "rfgo/ros/ublox/ublox_receiver_config.h"

namespace rfgo::ros_adapter {

class UbloxNode {
 public:
  /// Throws std::invalid_argument for a bad source URL, family, port or an unreadable navigation file.
  UbloxNode(ros::NodeHandle& node, ros::NodeHandle& private_node);
  ~UbloxNode();

 private:
  void readLoop();
  /// Runs one opened source until it ends or fails.
  void runSource(ByteSource* source);
  void processBytes(const std::uint8_t* data, std::size_t size, bool paced);
  void pushToDecoder();
  void publish(const gnss::ubx::UbxDecodedBatch& batch);
  void paceRawx(const gnss::ubx::UbxFrame& frame);
  void loadNavigationFiles(const std::vector<std::string>& paths);
  void report(diagnostic_updater::DiagnosticStatusWrapper& status);

  ByteSourceAddress address_;
  int baud_rate_ = 115200;
  double file_rate_ = 1.0;
  bool configure_receiver_ = false, persist_configuration_ = false;
  UbloxFamily family_ = UbloxFamily::kF9;
  UbloxPort port_ = UbloxPort::kUsb;
  double epoch_stale_after_s_ = 2.0, reconnect_interval_s_ = 1.0;

  GnssOutputPublisher output_;
  ros::Publisher receiver_fix_publisher_;
  diagnostic_updater::Updater updater_;
  ros::Timer diagnostics_timer_;

  std::mutex mutex_;  ///< guards everything below (reader thread vs diagnostics)
  gnss::ubx::UbxStreamDecoder decoder_;
  gnss::ubx::UbxFrameDecoder splitter_;  ///< frame boundaries for pacing and ACK/NAK
  std::vector<std::uint8_t> pending_bytes_;
  std::unique_ptr<UbloxConfigurationCheck> configuration_;
  std::string configuration_result_ = "not requested";
  std::string source_state_ = "opening";
  bool have_pace_origin_ = false;
  double pace_origin_data_s_ = 0.0;
  ros::WallTime pace_origin_wall_;
  ros::WallTime last_epoch_wall_;
  std::size_t epochs_ = 0, malformed_payloads_ = 0;
  std::map<std::uint16_t, std::size_t> previous_frame_counts_;
  ros::WallTime previous_report_wall_;

  std::atomic<bool> stop_{false};
  std::thread reader_;
};

}  // namespace rfgo::ros_adapter
