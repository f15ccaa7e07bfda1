#pragma once
/// @file message_conversion.h
/// Conversions between rfgo's public messages (msg/) and the ROS-free core types. ROS layer only: no
/// estimation here. Every conversion from a message validates it; a bad field is reported as an
/// rfgo::InputIssue that names the topic and the field (line 0), and the bad element is left out.

#include <sensor_msgs/Imu.h>

#include <string>

#include "rfgo/FusionStatus.h"
#include "rfgo/GlonassEphemeris.h"
#include "rfgo/GnssEpoch.h"
#include "rfgo/IonosphereParameters.h"
#include "rfgo/KeplerEphemeris.h"
#include "rfgo/common/input_error.h"
#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/gnss/ephemeris.h"
#include "rfgo/gnss/gnss_time.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/imu/imu_sample.h"

namespace rfgo::ros_adapter {

/// GnssEpoch -> ObservationEpoch (time converted to GPST). Observations with an unknown constellation, a
/// PRN of 0, an empty or malformed signal code or non-finite values marked valid are left out and reported.
/// Returns false (and reports) when the epoch itself is unusable (bad time system, week or time of week).
bool toObservationEpoch(const rfgo::GnssEpoch& message, const std::string& topic, gnss::ObservationEpoch* epoch,
                        InputReport* report);
/// The inverse (for the simulator's bags and for tests). `leap_seconds` is GPST - UTC.
rfgo::GnssEpoch toGnssEpochMessage(const gnss::ObservationEpoch& epoch, const gnss::LeapSecondTable& leap_seconds);

/// KeplerEphemeris -> KeplerEphemeris; false (and reported) for an unknown constellation or bad orbit terms.
bool toKeplerEphemeris(const rfgo::KeplerEphemeris& message, const std::string& topic, gnss::KeplerEphemeris* ephemeris,
                       InputReport* report);
rfgo::KeplerEphemeris toKeplerEphemerisMessage(const gnss::KeplerEphemeris& ephemeris);

bool toGlonassEphemeris(const rfgo::GlonassEphemeris& message, const std::string& topic,
                        gnss::GlonassEphemeris* ephemeris, InputReport* report);
rfgo::GlonassEphemeris toGlonassEphemerisMessage(const gnss::GlonassEphemeris& ephemeris);

gnss::IonosphereCoefficients toIonosphereCoefficients(const rfgo::IonosphereParameters& message);
rfgo::IonosphereParameters toIonosphereMessage(const gnss::IonosphereCoefficients& coefficients);

/// ImuSample (GPST time) -> sensor_msgs/Imu stamped in ROS time, without orientation (orientation_covariance[0] = -1).
sensor_msgs::Imu toImuMessage(const imu::ImuSample& sample, const gnss::LeapSecondTable& leap_seconds,
                              const std::string& frame_id = "");

/// sensor_msgs/Imu -> ImuSample with GPST time (ROS stamp converted with the leap seconds); false (and
/// reported) for a zero stamp or non-finite values.
bool toImuSample(const sensor_msgs::Imu& message, const std::string& topic, const gnss::LeapSecondTable& leap_seconds,
                 imu::ImuSample* sample, InputReport* report);

/// The estimator's epoch solution as FusionStatus (header stamp in ROS time).
rfgo::FusionStatus toFusionStatusMessage(const estimator::EpochSolution& solution,
                                         const gnss::LeapSecondTable& leap_seconds, const std::string& frame_id);

/// GPST <-> ros::Time.
ros::Time toRosTime(const gnss::GnssTime& time, const gnss::LeapSecondTable& leap_seconds);
gnss::GnssTime fromRosTime(const ros::Time& time, const gnss::LeapSecondTable& leap_seconds);

}  // namespace rfgo::ros_adapter
