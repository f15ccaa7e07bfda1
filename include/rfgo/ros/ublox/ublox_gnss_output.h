#pragma once
/// @file ublox_gnss_output.h
/// The GNSS outputs of rfgo's receiver-side nodes (rfgo_ublox_node, rfgo_gnss_comm_adapter), in the message
/// types rfgo_node subscribes to: gnss/epoch (rfgo/GnssEpoch), and, latched, gnss/kepler_ephemeris,
/// gnss/glonass_ephemeris and gnss/ionosphere. A latched topic keeps only its last message, so the newest
/// ephemeris of every satellite is also re-published every `repeat_period_s` (as the satellites broadcast
/// them), and sent whole to every new subscriber when it connects (a rfgo_node started late gets them all at
/// once). Thread-safe: the receiver thread publishes while the spinner runs the timer and connect callbacks.

#include <ros/ros.h>

#include <map>
#include <mutex>

#include "rfgo/gnss/ephemeris.h"
#include "rfgo/gnss/gnss_time.h"
#include "rfgo/gnss/observation.h"

namespace rfgo::ros_adapter {

class GnssOutputPublisher {
 public:
  /// Advertises the four topics relative to `node`; repeat_period_s <= 0 disables the re-publication.
  GnssOutputPublisher(ros::NodeHandle& node, double repeat_period_s, std::string antenna_frame);

  void publishEpoch(const gnss::ObservationEpoch& epoch);
  void publishEphemeris(const gnss::KeplerEphemeris& ephemeris);
  void publishEphemeris(const gnss::GlonassEphemeris& ephemeris);
  void publishIonosphere(const gnss::IonosphereCoefficients& coefficients);

  std::size_t epochsPublished() const;
  std::size_t ephemeridesPublished() const;  ///< new ones, repeats not counted
  std::size_t satellitesWithEphemeris() const;

 private:
  void republish();
  /// Sends every stored ephemeris (or the ionosphere) to one newly connected subscriber.
  void sendKeplerTo(const ros::SingleSubscriberPublisher& subscriber);
  void sendGlonassTo(const ros::SingleSubscriberPublisher& subscriber);
  void sendIonosphereTo(const ros::SingleSubscriberPublisher& subscriber);

  mutable std::mutex mutex_;  ///< guards the stored navigation data and the counters
  gnss::LeapSecondTable leap_seconds_;
  std::string antenna_frame_;
  ros::Publisher epoch_publisher_, kepler_publisher_, glonass_publisher_, ionosphere_publisher_;
  ros::Timer repeat_timer_;
  std::map<gnss::SatelliteId, gnss::KeplerEphemeris> kepler_;
  std::map<gnss::SatelliteId, gnss::GlonassEphemeris> glonass_;
  gnss::IonosphereCoefficients ionosphere_;
  bool have_ionosphere_ = false;
  std::size_t epochs_ = 0, ephemerides_ = 0;
};

}  // namespace rfgo::ros_adapter
