#pragma once
// The faults test_node_faults injects into the simulated open-sky drive, one after the other (data time
// after the start [s]), and the injector that turns the clean drive into the faulty message streams.
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rfgo/GnssEpoch.h"
#include "rfgo/KeplerEphemeris.h"
#include "rfgo/ros/message_conversion.h"
#include "rfgo/ros/wheel_odometry_input.h"
#include "rfgo/vehicle/wheel_speed.h"

namespace test_faults {

enum class FaultKind {
  kNoEphemerides, kImuNotFinite, kImuDuplicated, kImuOutOfOrder, kImuJumpBack, kImuGap, kZeroPseudoranges,
  kThreeSatellites, kNanPseudoranges, kDuplicatedEpochs, kFutureEpoch, kGarbageEphemeris, kImuFlood,
  kWheelNotFinite, kWheelWrongFrame, kWheelSilent, kGnssOutage,
};

struct Fault {
  FaultKind kind;
  std::string name;
  double start_s, end_s;
  std::string expected_in_log;   ///< a rfgo_node warning in the window must contain this ("" = none expected)
};

inline std::vector<Fault> schedule() {
  return {
      {FaultKind::kNoEphemerides, "no ephemerides (first 20 s)", 0.0, 20.0, ""},
      {FaultKind::kImuNotFinite, "IMU NaN/inf fields", 50.0, 52.0, "/imu: angular_velocity: not finite"},
      {FaultKind::kImuDuplicated, "IMU stamps duplicated", 65.0, 67.0, "/imu: header.stamp: equal to the previous"},
      {FaultKind::kImuOutOfOrder, "IMU stamps out of order", 80.0, 82.0, "/imu: header.stamp: before the previous"},
      {FaultKind::kImuJumpBack, "IMU stamps jumping back 10 s (3 samples)", 95.0, 95.03, "/imu: header.stamp"},
      {FaultKind::kImuGap, "5 s IMU gap", 110.0, 115.0, "/imu: (stream): silent"},
      {FaultKind::kZeroPseudoranges, "epochs with zero pseudoranges (3)", 130.0, 133.0, "/gnss/epoch: observations"},
      {FaultKind::kThreeSatellites, "epochs with three satellites (5)", 145.0, 150.0, ""},
      {FaultKind::kNanPseudoranges, "epochs with NaN pseudoranges (3)", 160.0, 163.0, "/gnss/epoch: observations"},
      {FaultKind::kDuplicatedEpochs, "duplicated epochs (5)", 175.0, 180.0, "/gnss/epoch: time"},
      {FaultKind::kFutureEpoch, "an epoch 1 h in the future", 190.0, 191.0, "/gnss/epoch: time"},
      {FaultKind::kGarbageEphemeris, "garbage ephemeris (sqrtA 0, sqrtA 1e5)", 200.0, 201.0,
       "/gnss/kepler_ephemeris: sqrt_semi_major_axis_sqrt_m"},
      {FaultKind::kImuFlood, "IMU flood at 2 kHz (5 s)", 210.0, 215.0, ""},
      {FaultKind::kWheelSilent, "wheel odometry stale (10 s)", 216.0, 226.0, "/wheel/odometry: (stream): silent"},
      {FaultKind::kWheelNotFinite, "wheel odometry NaN twist", 229.0, 231.0, "/wheel/odometry: twist.twist.linear.x: not finite"},
      {FaultKind::kWheelWrongFrame, "wheel odometry in the wrong frame", 234.0, 236.0, "/wheel/odometry: child_frame_id"},
      {FaultKind::kGnssOutage, "60 s GNSS outage", 240.0, 300.0, "/gnss/epoch: (stream): silent"},
  };
}

class Injector {
 public:
  Injector(std::vector<Fault> faults, std::vector<rfgo::gnss::KeplerEphemeris> ephemerides,
           const rfgo::gnss::LeapSecondTable& leap_seconds)
      : faults_(std::move(faults)), ephemerides_(std::move(ephemerides)), leap_seconds_(leap_seconds) {}

  bool active(FaultKind kind, double data_s) const {
    for (const Fault& fault : faults_) {
      if (fault.kind == kind && data_s >= fault.start_s && data_s < fault.end_s) return true;
    }
    return false;
  }

  /// The ephemerides once the no-ephemeris window is over, and the garbage ones at its fault.
  std::vector<rfgo::KeplerEphemeris> ephemerisMessages(double data_s) {
    std::vector<rfgo::KeplerEphemeris> messages;
    if (!sent_ephemerides_ && !active(FaultKind::kNoEphemerides, data_s)) {
      sent_ephemerides_ = true;
      for (const auto& ephemeris : ephemerides_) messages.push_back(rfgo::ros_adapter::toKeplerEphemerisMessage(ephemeris));
    }
    if (!sent_garbage_ && active(FaultKind::kGarbageEphemeris, data_s)) {
      sent_garbage_ = true;
      rfgo::KeplerEphemeris zero = rfgo::ros_adapter::toKeplerEphemerisMessage(ephemerides_.front());
      zero.sqrt_semi_major_axis_sqrt_m = 0.0;
      rfgo::KeplerEphemeris huge = rfgo::ros_adapter::toKeplerEphemerisMessage(ephemerides_.back());
      huge.sqrt_semi_major_axis_sqrt_m = 1e5;
      messages.push_back(zero);
      messages.push_back(huge);
    }
    return messages;
  }

  std::vector<rfgo::GnssEpoch> epochMessages(const rfgo::gnss::ObservationEpoch& epoch, double epoch_s) {
    rfgo::GnssEpoch message = rfgo::ros_adapter::toGnssEpochMessage(epoch, leap_seconds_);
    if (active(FaultKind::kGnssOutage, epoch_s)) return {};
    if (active(FaultKind::kZeroPseudoranges, epoch_s)) {
      for (auto& observation : message.observations) observation.pseudorange_m = 0.0;
    }
    if (active(FaultKind::kNanPseudoranges, epoch_s)) {
      for (auto& observation : message.observations) observation.pseudorange_m = std::numeric_limits<double>::quiet_NaN();
    }
    if (active(FaultKind::kThreeSatellites, epoch_s)) {
      std::vector<rfgo::RawObservation> kept;
      for (const auto& observation : message.observations) {
        bool known = false;
        for (const auto& k : kept) known |= k.constellation == observation.constellation && k.prn == observation.prn;
        if (known || kept.size() < 3) kept.push_back(observation);
      }
      message.observations = kept;
    }
    if (active(FaultKind::kDuplicatedEpochs, epoch_s)) return {message, message};
    if (!sent_future_ && active(FaultKind::kFutureEpoch, epoch_s)) {
      sent_future_ = true;
      rfgo::GnssEpoch future = message;
      future.time_of_week_s += 3600.0;
      return {message, future};
    }
    return {message};
  }

  /// The wheel odometry message of `sample` (nav_msgs/Odometry in base_link), or none while silent.
  std::vector<nav_msgs::Odometry> wheelMessages(const rfgo::vehicle::WheelSpeedSample& sample, double data_s) const {
    if (active(FaultKind::kWheelSilent, data_s)) return {};
    nav_msgs::Odometry message = rfgo::ros_adapter::toWheelOdometryMessage(sample, leap_seconds_, "odom", "base_link", 0.05);
    if (active(FaultKind::kWheelWrongFrame, data_s)) message.child_frame_id = "wheel_left";
    if (active(FaultKind::kWheelNotFinite, data_s)) message.twist.twist.linear.x = std::numeric_limits<double>::quiet_NaN();
    return {message};
  }

  /// The IMU messages for `sample` (`next` is the following clean sample, for the flood's interpolation).
  std::vector<sensor_msgs::Imu> imuMessages(const rfgo::imu::ImuSample& sample, const rfgo::imu::ImuSample& next,
                                            double data_s) {
    std::vector<sensor_msgs::Imu> messages;
    if (active(FaultKind::kImuGap, data_s)) return messages;
    sensor_msgs::Imu message = toMessage(sample);
    if (active(FaultKind::kImuNotFinite, data_s) && ++count_ % 5 == 0) {
      if (count_ % 10 == 0) message.linear_acceleration.y = std::numeric_limits<double>::quiet_NaN();
      else message.angular_velocity.z = std::numeric_limits<double>::infinity();
    }
    if (active(FaultKind::kImuDuplicated, data_s)) messages.push_back(message);
    if (active(FaultKind::kImuJumpBack, data_s)) message.header.stamp -= ros::Duration(10.0);
    if (active(FaultKind::kImuOutOfOrder, data_s)) {
      if (!held_) {
        held_ = message;
        return messages;
      }
      messages.push_back(message);  // the newer first, then the held older one
      messages.push_back(*held_);
      held_.reset();
      return messages;
    }
    messages.push_back(message);
    if (active(FaultKind::kImuFlood, data_s)) {
      for (int k = 1; k < 20; ++k) {  // 19 more between this sample and the next: 2 kHz
        rfgo::imu::ImuSample between = sample;
        between.time_s = sample.time_s + (next.time_s - sample.time_s) * k / 20.0;
        messages.push_back(toMessage(between));
      }
    }
    return messages;
  }

 private:
  sensor_msgs::Imu toMessage(const rfgo::imu::ImuSample& sample) const {
    return rfgo::ros_adapter::toImuMessage(sample, leap_seconds_);
  }

  std::vector<Fault> faults_;
  std::vector<rfgo::gnss::KeplerEphemeris> ephemerides_;
  rfgo::gnss::LeapSecondTable leap_seconds_;
  bool sent_ephemerides_ = false, sent_garbage_ = false, sent_future_ = false;
  std::optional<sensor_msgs::Imu> held_;
  std::size_t count_ = 0;
};

}  // namespace test_faults
