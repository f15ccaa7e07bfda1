#include "rfgo/ros/ublox/ublox_node.h"

#include <sensor_msgs/NavSatFix.h>

#include <cstring>
#include <stdexcept>

#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/ubx/ubx_log_reader.h"
#include "rfgo/ros/message_conversion.h"

namespace rfgo::ros_adapter {
namespace {

std::string lowerCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// ~navigation_files as a YAML list, or as one string of paths separated by commas or spaces (the form a
/// command-line `_navigation_files:=a.nav,b.ubx` gives); brackets are ignored.
std::vector<std::string> navigationFilesParameter(const ros::NodeHandle& private_node) {
  std::vector<std::string> paths;
  XmlRpc::XmlRpcValue value;
  if (!private_node.getParam("navigation_files", value)) return paths;
  if (value.getType() == XmlRpc::XmlRpcValue::TypeArray) {
    for (int i = 0; i < value.size(); ++i) {
      if (value[i].getType() != XmlRpc::XmlRpcValue::TypeString) throw std::invalid_argument("~navigation_files: not a list of paths");
      paths.push_back(static_cast<std::string>(value[i]));
    }
    return paths;
  }
  if (value.getType() != XmlRpc::XmlRpcValue::TypeString) throw std::invalid_argument("~navigation_files: not a list of paths");
  std::string current;
  for (char c : static_cast<std::string>(value) + ",") {
    if (c == ',' || c == ' ' || c == '[' || c == ']') {
      if (!current.empty()) paths.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  return paths;
}

}  // namespace

UbloxNode::UbloxNode(ros::NodeHandle& node, ros::NodeHandle& private_node)
    : output_(node, private_node.param("ephemeris_repeat_s", 30.0), private_node.param<std::string>("antenna_frame", "")) {
  std::string error;
  const std::string source = private_node.param<std::string>("source", "");
  if (!parseByteSourceAddress(source, &address_, &error)) throw std::invalid_argument("~source: " + error);
  baud_rate_ = private_node.param("baud_rate", 115200);
  file_rate_ = private_node.param("file_rate", 1.0);
  configure_receiver_ = private_node.param("configure_receiver", false);
  persist_configuration_ = private_node.param("persist_configuration", false);
  const std::string family = private_node.param<std::string>("receiver_family", "f9");
  const std::string port = private_node.param<std::string>("receiver_port", "usb");
  if (!parseUbloxFamily(family, &family_)) throw std::invalid_argument("~receiver_family: 'f9' or 'm8', not '" + family + "'");
  if (!parseUbloxPort(port, &port_)) throw std::invalid_argument("~receiver_port: 'uart1', 'uart2' or 'usb', not '" + port + "'");
  epoch_stale_after_s_ = private_node.param("epoch_stale_after_s", 2.0);
  reconnect_interval_s_ = std::max(0.1, private_node.param("reconnect_interval_s", 1.0));
  receiver_fix_publisher_ = node.advertise<sensor_msgs::NavSatFix>("ublox/receiver_fix", 20);
  loadNavigationFiles(navigationFilesParameter(private_node));

  updater_.setHardwareID(source);
  updater_.add("rfgo u-blox receiver", this, &UbloxNode::report);
  diagnostics_timer_ = node.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_.force_update(); });
  previous_report_wall_ = last_epoch_wall_ = ros::WallTime::now();
  ROS_INFO_STREAM("rfgo_ublox_node: source " << source << (address_.kind == ByteSourceKind::kFile
                                                               ? " at " + std::to_string(file_rate_) + "x recorded speed"
                                                               : ""));
  reader_ = std::thread([this] { readLoop(); });
}

UbloxNode::~UbloxNode() {
  stop_ = true;
  if (reader_.joinable()) reader_.join();
}

void UbloxNode::loadNavigationFiles(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) {
    gnss::NavigationData navigation;
    if (endsWith(lowerCase(path), ".ubx")) {
      navigation = gnss::ubx::readUbxLog(path).navigation;
    } else {
      navigation = gnss::readRinexNavigation(path).data;  // throws InputError when unreadable
    }
    for (const gnss::KeplerEphemeris& ephemeris : navigation.kepler) output_.publishEphemeris(ephemeris);
    for (const gnss::GlonassEphemeris& ephemeris : navigation.glonass) output_.publishEphemeris(ephemeris);
    if (navigation.ionosphere.gps.valid || navigation.ionosphere.beidou.valid || navigation.ionosphere.galileo_valid) {
      output_.publishIonosphere(navigation.ionosphere);
    }
    ROS_INFO_STREAM("rfgo_ublox_node: " << navigation.kepler.size() + navigation.glonass.size()
                                        << " ephemerides preloaded from " << path);
  }
}

void UbloxNode::readLoop() {
  while (!stop_ && ros::ok()) {
    std::string error;
    std::unique_ptr<ByteSource> source = openByteSource(address_, baud_rate_, &error);
    if (!source) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        source_state_ = "cannot open: " + error;
      }
      ROS_WARN_STREAM_THROTTLE(10.0, "rfgo_ublox_node: " << error << "; retrying every " << reconnect_interval_s_ << " s");
      ros::WallDuration(reconnect_interval_s_).sleep();
      continue;
    }
    runSource(source.get());
    if (address_.kind == ByteSourceKind::kFile) return;  // a log is read once
    ros::WallDuration(reconnect_interval_s_).sleep();
  }
}

void UbloxNode::runSource(ByteSource* source) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    source_state_ = "open";
    have_pace_origin_ = false;
    if (configure_receiver_ && source->writable()) {
      configuration_ = std::make_unique<UbloxConfigurationCheck>(
          receiverConfigurationFrames(family_, port_, persist_configuration_));
      configuration_result_ = "waiting for ACK/NAK";
    }
  }
  if (configure_receiver_ && !source->writable()) {
    ROS_WARN("rfgo_ublox_node: configure_receiver ignored: a file source cannot be configured");
  }
  const ros::WallTime configured_at = ros::WallTime::now();
  if (configuration_) {
    for (const auto& frame : configuration_->frames()) {
      if (!source->write(frame.data(), frame.size())) ROS_ERROR_STREAM("rfgo_ublox_node: " << source->error());
    }
  }
  std::vector<std::uint8_t> buffer(4096);
  const bool paced = address_.kind == ByteSourceKind::kFile && file_rate_ > 0.0;
  while (!stop_ && ros::ok()) {
    const long got = source->read(buffer.data(), buffer.size(), 200);
    if (got < 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      pushToDecoder();
      source_state_ = address_.kind == ByteSourceKind::kFile ? "end of file" : "lost: " + source->error();
      ROS_WARN_STREAM("rfgo_ublox_node: source " << source_state_);
      return;
    }
    processBytes(buffer.data(), static_cast<std::size_t>(got), paced);
    std::lock_guard<std::mutex> lock(mutex_);
    if (configuration_ && (configuration_->allSettled() || ros::WallTime::now() - configured_at > ros::WallDuration(3.0))) {
      configuration_result_ = configuration_->summary();
      if (configuration_->allAcknowledged()) ROS_INFO_STREAM("rfgo_ublox_node: receiver configured: " << configuration_result_);
      else ROS_ERROR_STREAM("rfgo_ublox_node: receiver configuration failed: " << configuration_result_);
      configuration_.reset();
    }
  }
}

void UbloxNode::processBytes(const std::uint8_t* data, std::size_t size, bool paced) {
  std::vector<gnss::ubx::UbxFrame> frames;
  for (std::size_t i = 0; i < size && !stop_; ++i) {
    std::unique_lock<std::mutex> lock(mutex_);
    pending_bytes_.push_back(data[i]);
    frames.clear();
    splitter_.push(data + i, 1, &frames);
    if (frames.empty()) continue;
    const gnss::ubx::UbxFrame& frame = frames.front();
    if (configuration_) configuration_->onFrame(frame);
    const bool rawx = frame.message_class == gnss::ubx::kClassRxm && frame.message_id == gnss::ubx::kIdRxmRawx;
    if (paced && rawx) {
      lock.unlock();
      paceRawx(frame);
      lock.lock();
    }
    pushToDecoder();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  pushToDecoder();  // the start of an unfinished frame: the decoder completes it with the next bytes
}

void UbloxNode::paceRawx(const gnss::ubx::UbxFrame& frame) {
  if (frame.payload.size() < 10) return;
  double time_of_week_s = 0.0;
  std::memcpy(&time_of_week_s, frame.payload.data(), sizeof time_of_week_s);  // rcvTow R8, little endian
  const int week = frame.payload[8] | frame.payload[9] << 8;
  const double data_s = week * 604800.0 + time_of_week_s;
  if (!have_pace_origin_) {
    have_pace_origin_ = true;
    pace_origin_data_s_ = data_s;
    pace_origin_wall_ = ros::WallTime::now();
    return;
  }
  const ros::WallTime due = pace_origin_wall_ + ros::WallDuration(std::max(0.0, (data_s - pace_origin_data_s_) / file_rate_));
  while (!stop_ && ros::ok() && ros::WallTime::now() < due) {
    const ros::WallDuration left = due - ros::WallTime::now();
    std::min(left, ros::WallDuration(0.1)).sleep();
  }
}

void UbloxNode::pushToDecoder() {
  if (pending_bytes_.empty()) return;
  gnss::ubx::UbxDecodedBatch batch;
  decoder_.push(pending_bytes_.data(), pending_bytes_.size(), &batch);
  pending_bytes_.clear();
  publish(batch);
}

void UbloxNode::publish(const gnss::ubx::UbxDecodedBatch& batch) {
  for (const gnss::KeplerEphemeris& ephemeris : batch.navigation.kepler) output_.publishEphemeris(ephemeris);
  for (const gnss::GlonassEphemeris& ephemeris : batch.navigation.glonass) output_.publishEphemeris(ephemeris);
  if (batch.navigation.ionosphere_updated) output_.publishIonosphere(batch.navigation.ionosphere);
  for (const gnss::ObservationEpoch& epoch : batch.epochs) {
    output_.publishEpoch(epoch);
    last_epoch_wall_ = ros::WallTime::now();
    ++epochs_;
  }
  for (const gnss::ubx::UbxReceiverFix& fix : batch.receiver_fixes) {
    if (!decoder_.hasEpochTime()) continue;
    sensor_msgs::NavSatFix message;
    const gnss::GnssTime time =
        gnss::GnssTime::fromGpsWeekSeconds(decoder_.latestEpochTime().gpsWeek(), fix.gps_time_of_week_s);
    message.header.stamp = toRosTime(time, gnss::LeapSecondTable());
    message.header.frame_id = "ublox_receiver";
    message.status.status = fix.fix_ok ? (fix.carrier_solution > 0 ? sensor_msgs::NavSatStatus::STATUS_GBAS_FIX
                                                                    : sensor_msgs::NavSatStatus::STATUS_FIX)
                                       : sensor_msgs::NavSatStatus::STATUS_NO_FIX;
    message.latitude = fix.latitude_deg;
    message.longitude = fix.longitude_deg;
    message.altitude = fix.height_m;
    const double horizontal = fix.horizontal_accuracy_m * fix.horizontal_accuracy_m / 2.0;  // hAcc: 2D 1-sigma
    message.position_covariance = {horizontal, 0, 0, 0, horizontal, 0, 0, 0,
                                   fix.vertical_accuracy_m * fix.vertical_accuracy_m};
    message.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
    receiver_fix_publisher_.publish(message);
  }
  malformed_payloads_ += batch.issues.size();
  for (const InputIssue& issue : batch.issues) ROS_WARN_STREAM_THROTTLE(5.0, "rfgo_ublox_node: " << issue.toString());
}

void UbloxNode::report(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::WallTime now = ros::WallTime::now();
  const double since_epoch_s = (now - last_epoch_wall_).toSec();
  const gnss::ubx::UbxFrameCounters& frames = decoder_.frameCounters();
  if (source_state_ != "open" && source_state_ != "end of file") {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "source " + source_state_);
  } else if (epochs_ == 0 || since_epoch_s > epoch_stale_after_s_) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                   epochs_ == 0 ? "no RXM-RAWX epoch yet" : "no RXM-RAWX epoch for " + std::to_string(since_epoch_s) + " s");
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "receiving");
  }
  status.add("source state", source_state_);
  status.add("bytes", frames.bytes);
  status.add("frames", frames.frames_ok);
  status.add("checksum failures", frames.checksum_failures);
  status.add("bad lengths", frames.bad_lengths);
  status.add("garbage bytes", frames.garbage_bytes);
  status.add("malformed payloads", malformed_payloads_);
  const double interval_s = std::max(1e-3, (now - previous_report_wall_).toSec());
  const std::pair<const char*, std::uint16_t> rates[] = {
      {"RXM-RAWX rate [Hz]", gnss::ubx::kClassRxm << 8 | gnss::ubx::kIdRxmRawx},
      {"RXM-SFRBX rate [Hz]", gnss::ubx::kClassRxm << 8 | gnss::ubx::kIdRxmSfrbx},
      {"NAV-PVT rate [Hz]", gnss::ubx::kClassNav << 8 | gnss::ubx::kIdNavPvt}};
  for (const auto& [name, key] : rates) {
    const auto found = frames.frames_per_message.find(key);
    const std::size_t count = found == frames.frames_per_message.end() ? 0 : found->second;
    status.add(name, (count - previous_frame_counts_[key]) / interval_s);
    previous_frame_counts_[key] = count;
  }
  previous_report_wall_ = now;
  status.add("epochs published", epochs_);
  status.add("ephemerides published", output_.ephemeridesPublished());
  status.add("satellites with an ephemeris", output_.satellitesWithEphemeris());
  std::size_t check_failures = 0;
  for (std::size_t failures : decoder_.navigationCounters().check_failures) check_failures += failures;
  status.add("subframe parity/CRC failures", check_failures);
  status.add("time since last epoch [s]", epochs_ == 0 ? -1.0 : since_epoch_s);
  status.add("receiver configuration", configuration_result_);
}

}  // namespace rfgo::ros_adapter
