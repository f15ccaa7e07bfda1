#pragma once
/// @file navsatfix_input.h
/// sensor_msgs/NavSatFix as an input of rfgo_node (a receiver without raw measurements): the message's
/// fields into the core's estimator::PositionFixReading, checked and made into a fix by
/// estimator::makePositionFix (position_fix.h). The ROS layer only converts; the checks are the core's.

#include <sensor_msgs/NavSatFix.h>

#include <string>

#include "rfgo/common/input_error.h"
#include "rfgo/estimator/position_fix.h"
#include "rfgo/gnss/gnss_time.h"

namespace rfgo::ros_adapter {

/// The fields of a NavSatFix, unchecked (status, position, covariance and its type, the stamp as GNSS time).
estimator::PositionFixReading toPositionFixReading(const sensor_msgs::NavSatFix& message,
                                                   const gnss::LeapSecondTable& leap_seconds);

/// A NavSatFix as a position fix; false (with every problem in `report`, naming `topic` and the field:
/// header.stamp, status, latitude, longitude, altitude, position_covariance[i]) when it is refused.
bool toPositionFix(const sensor_msgs::NavSatFix& message, const std::string& topic,
                   const gnss::LeapSecondTable& leap_seconds, const estimator::PositionFixOptions& options,
                   estimator::PositionFix* fix, InputReport* report);

}  // namespace rfgo::ros_adapter
