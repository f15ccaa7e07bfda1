#include "rfgo/ros/ublox/ublox_gnss_output.h"

#include "rfgo/ros/message_conversion.h"

namespace rfgo::ros_adapter {

GnssOutputPublisher::GnssOutputPublisher(ros::NodeHandle& node, double repeat_period_s, std::string antenna_frame)
    : antenna_frame_(std::move(antenna_frame)) {
  epoch_publisher_ = node.advertise<rfgo::GnssEpoch>("gnss/epoch", 50);
  const auto none = ros::SubscriberStatusCallback();
  kepler_publisher_ = node.advertise<rfgo::KeplerEphemeris>(
      "gnss/kepler_ephemeris", 500, [this](const ros::SingleSubscriberPublisher& s) { sendKeplerTo(s); }, none,
      ros::VoidConstPtr(), true);
  glonass_publisher_ = node.advertise<rfgo::GlonassEphemeris>(
      "gnss/glonass_ephemeris", 200, [this](const ros::SingleSubscriberPublisher& s) { sendGlonassTo(s); }, none,
      ros::VoidConstPtr(), true);
  ionosphere_publisher_ = node.advertise<rfgo::IonosphereParameters>(
      "gnss/ionosphere", 10, [this](const ros::SingleSubscriberPublisher& s) { sendIonosphereTo(s); }, none,
      ros::VoidConstPtr(), true);
  if (repeat_period_s > 0.0) {
    repeat_timer_ = node.createTimer(ros::Duration(repeat_period_s), [this](const ros::TimerEvent&) { republish(); });
  }
}

void GnssOutputPublisher::publishEpoch(const gnss::ObservationEpoch& epoch) {
  std::lock_guard<std::mutex> lock(mutex_);
  rfgo::GnssEpoch message = toGnssEpochMessage(epoch, leap_seconds_);
  message.header.frame_id = antenna_frame_;
  epoch_publisher_.publish(message);
  ++epochs_;
}

void GnssOutputPublisher::publishEphemeris(const gnss::KeplerEphemeris& ephemeris) {
  std::lock_guard<std::mutex> lock(mutex_);
  kepler_[ephemeris.satellite] = ephemeris;
  rfgo::KeplerEphemeris message = toKeplerEphemerisMessage(ephemeris);
  message.header.stamp = ros::Time::now();
  kepler_publisher_.publish(message);
  ++ephemerides_;
}

void GnssOutputPublisher::publishEphemeris(const gnss::GlonassEphemeris& ephemeris) {
  std::lock_guard<std::mutex> lock(mutex_);
  glonass_[ephemeris.satellite] = ephemeris;
  rfgo::GlonassEphemeris message = toGlonassEphemerisMessage(ephemeris);
  message.header.stamp = ros::Time::now();
  glonass_publisher_.publish(message);
  ++ephemerides_;
}

void GnssOutputPublisher::publishIonosphere(const gnss::IonosphereCoefficients& coefficients) {
  std::lock_guard<std::mutex> lock(mutex_);
  ionosphere_ = coefficients;
  have_ionosphere_ = true;
  rfgo::IonosphereParameters message = toIonosphereMessage(coefficients);
  message.header.stamp = ros::Time::now();
  ionosphere_publisher_.publish(message);
}

void GnssOutputPublisher::republish() {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  if (have_ionosphere_) {
    rfgo::IonosphereParameters message = toIonosphereMessage(ionosphere_);
    message.header.stamp = now;
    ionosphere_publisher_.publish(message);
  }
  for (const auto& [satellite, ephemeris] : kepler_) {
    rfgo::KeplerEphemeris message = toKeplerEphemerisMessage(ephemeris);
    message.header.stamp = now;
    kepler_publisher_.publish(message);
  }
  for (const auto& [satellite, ephemeris] : glonass_) {
    rfgo::GlonassEphemeris message = toGlonassEphemerisMessage(ephemeris);
    message.header.stamp = now;
    glonass_publisher_.publish(message);
  }
}

void GnssOutputPublisher::sendKeplerTo(const ros::SingleSubscriberPublisher& subscriber) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [satellite, ephemeris] : kepler_) {
    rfgo::KeplerEphemeris message = toKeplerEphemerisMessage(ephemeris);
    message.header.stamp = ros::Time::now();
    subscriber.publish(message);
  }
}

void GnssOutputPublisher::sendGlonassTo(const ros::SingleSubscriberPublisher& subscriber) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [satellite, ephemeris] : glonass_) {
    rfgo::GlonassEphemeris message = toGlonassEphemerisMessage(ephemeris);
    message.header.stamp = ros::Time::now();
    subscriber.publish(message);
  }
}

void GnssOutputPublisher::sendIonosphereTo(const ros::SingleSubscriberPublisher& subscriber) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_ionosphere_) return;
  rfgo::IonosphereParameters message = toIonosphereMessage(ionosphere_);
  message.header.stamp = ros::Time::now();
  subscriber.publish(message);
}

std::size_t GnssOutputPublisher::epochsPublished() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return epochs_;
}

std::size_t GnssOutputPublisher::ephemeridesPublished() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ephemerides_;
}

std::size_t GnssOutputPublisher::satellitesWithEphemeris() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return kepler_.size() + glonass_.size();
}

}  // namespace rfgo::ros_adapter
