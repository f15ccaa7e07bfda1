#include "rfgo/ros/navsatfix_input.h"

#include "rfgo/ros/message_conversion.h"

namespace rfgo::ros_adapter {

estimator::PositionFixReading toPositionFixReading(const sensor_msgs::NavSatFix& message,
                                                   const gnss::LeapSecondTable& leap_seconds) {
  estimator::PositionFixReading reading;
  reading.time = fromRosTime(message.header.stamp, leap_seconds);
  reading.has_fix = message.status.status != sensor_msgs::NavSatStatus::STATUS_NO_FIX;
  reading.latitude_deg = message.latitude;
  reading.longitude_deg = message.longitude;
  reading.altitude_m = message.altitude;
  reading.covariance_known = message.position_covariance_type != sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
  for (std::size_t i = 0; i < reading.covariance_enu_m2.size(); ++i) reading.covariance_enu_m2[i] = message.position_covariance[i];
  return reading;
}

bool toPositionFix(const sensor_msgs::NavSatFix& message, const std::string& topic,
                   const gnss::LeapSecondTable& leap_seconds, const estimator::PositionFixOptions& options,
                   estimator::PositionFix* fix, InputReport* report) {
  if (message.header.stamp.isZero()) {
    report->add({topic, 0, "header.stamp", "zero stamp"});
    ++report->skipped_records;
    return false;
  }
  if (!estimator::makePositionFix(toPositionFixReading(message, leap_seconds), options, topic, fix, report)) {
    ++report->skipped_records;
    return false;
  }
  return true;
}

}  // namespace rfgo::ros_adapter
