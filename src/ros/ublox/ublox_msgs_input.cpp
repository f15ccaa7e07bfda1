#include "rfgo/ros/ublox/ublox_msgs_input.h"

#include "rfgo/ros/ublox/ublox_msgs_conversion.h"

namespace rfgo::ros_adapter {

UbloxMessagesInput::UbloxMessagesInput(ros::NodeHandle& node, ros::NodeHandle& private_node)
    : output_(node, private_node.param("ephemeris_repeat_s", 30.0), private_node.param<std::string>("antenna_frame", "")) {
  rawx_topic_ = node.resolveName(private_node.param<std::string>("rawx_topic", "/ublox/rxmraw"));
  sfrbx_topic_ = node.resolveName(private_node.param<std::string>("sfrbx_topic", "/ublox/rxmsfrb"));
  rawx_subscriber_ = node.subscribe(rawx_topic_, 200, &UbloxMessagesInput::onRawx, this);
  sfrbx_subscriber_ = node.subscribe(sfrbx_topic_, 2000, &UbloxMessagesInput::onSfrbx, this);
  updater_.setHardwareID("ublox_msgs topics");
  updater_.add("rfgo u-blox messages", this, &UbloxMessagesInput::report);
  diagnostics_timer_ = node.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_.force_update(); });
  ROS_INFO_STREAM("rfgo_ublox_node: reading ublox_msgs/RxmRAWX on " << rawx_topic_ << " and ublox_msgs/RxmSFRBX on "
                                                                    << sfrbx_topic_);
}

void UbloxMessagesInput::warn(const InputIssue& issue) {
  ++rejected_messages_;
  // Throttled per topic and field, so that one kind of fault does not hide another.
  const ros::WallTime now = ros::WallTime::now();
  ros::WallTime& last = last_warning_[issue.source + "|" + issue.field];
  if (!last.isZero() && (now - last).toSec() < kWarningPeriodS) return;
  last = now;
  ROS_WARN_STREAM("rfgo_ublox_node: " << issue.toString() << " (" << rejected_messages_ << " refused so far)");
}

bool UbloxMessagesInput::checkType(const topic_tools::ShapeShifter& message, const std::string& topic,
                                   const std::string& datatype, const std::string& md5) {
  if (message.getDataType() == datatype && message.getMD5Sum() == md5) return true;
  warn({topic, 0, "datatype", "expected " + datatype + " (MD5 " + md5 + "), got " + message.getDataType() + " (MD5 " +
                                  message.getMD5Sum() + "); message skipped"});
  return false;
}

template <typename Message>
void UbloxMessagesInput::handle(const topic_tools::ShapeShifter& message, const std::string& topic, std::size_t* count) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!checkType(message, topic, ros::message_traits::DataType<Message>::value(), ros::message_traits::MD5Sum<Message>::value())) {
    return;
  }
  InputReport report;
  std::vector<std::uint8_t> frame;
  if (toUbxFrameBytes(*message.instantiate<Message>(), topic, &frame, &report)) {
    ++*count;
    decodeFrame(frame);
  }
  for (const InputIssue& issue : report.issues) warn(issue);
}

void UbloxMessagesInput::onRawx(const topic_tools::ShapeShifter::ConstPtr& message) {
  handle<ublox_msgs::RxmRAWX>(*message, rawx_topic_, &rawx_messages_);
}

void UbloxMessagesInput::onSfrbx(const topic_tools::ShapeShifter::ConstPtr& message) {
  handle<ublox_msgs::RxmSFRBX>(*message, sfrbx_topic_, &sfrbx_messages_);
}

void UbloxMessagesInput::decodeFrame(const std::vector<std::uint8_t>& frame) {
  gnss::ubx::UbxDecodedBatch batch;
  decoder_.push(frame.data(), frame.size(), &batch);
  for (const gnss::KeplerEphemeris& ephemeris : batch.navigation.kepler) output_.publishEphemeris(ephemeris);
  for (const gnss::GlonassEphemeris& ephemeris : batch.navigation.glonass) output_.publishEphemeris(ephemeris);
  if (batch.navigation.ionosphere_updated) output_.publishIonosphere(batch.navigation.ionosphere);
  for (const gnss::ObservationEpoch& epoch : batch.epochs) output_.publishEpoch(epoch);
  malformed_payloads_ += batch.issues.size();
  for (InputIssue issue : batch.issues) {
    issue.source = frame.size() > 3 && frame[3] == ublox_msgs::RxmSFRBX::MESSAGE_ID ? sfrbx_topic_ : rawx_topic_;
    ROS_WARN_STREAM_THROTTLE(5.0, "rfgo_ublox_node: " << issue.toString());
  }
}

void UbloxMessagesInput::report(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (output_.epochsPublished() == 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no epoch yet from " + rawx_topic_);
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "reading " + rawx_topic_ + " and " + sfrbx_topic_);
  }
  status.add("RXM-RAWX messages", rawx_messages_);
  status.add("RXM-SFRBX messages", sfrbx_messages_);
  status.add("messages refused (type or length)", rejected_messages_);
  status.add("malformed payloads", malformed_payloads_);
  status.add("epochs published", output_.epochsPublished());
  status.add("ephemerides published", output_.ephemeridesPublished());
}

}  // namespace rfgo::ros_adapter
