#include "rfgo/ros/wheel_odometry_input.h"

#include "rfgo/ros/message_conversion.h"

namespace rfgo::ros_adapter {
namespace {

bool refuse(InputReport* report, const std::string& topic, const std::string& field, const std::string& what) {
  report->add({topic, 0, field, what});
  ++report->skipped_records;
  return false;
}

// The checks shared by both message types: the stamp, the frame, the reading.
bool toSample(const std_msgs::Header& header, const std::string& frame, const std::string& frame_field, double speed,
              const std::string& speed_field, const std::string& topic, const gnss::LeapSecondTable& leap_seconds,
              const std::string& expected_frame, vehicle::WheelSpeedSample* sample, InputReport* report) {
  if (header.stamp.isZero()) return refuse(report, topic, "header.stamp", "zero stamp");
  if (!expected_frame.empty() && !frame.empty() && frame != expected_frame) {
    return refuse(report, topic, frame_field,
                  "twist in frame '" + frame + "', not in ~wheel_odometry_frame '" + expected_frame + "'");
  }
  const std::string problem = vehicle::wheelSpeedProblem(speed);
  if (!problem.empty()) return refuse(report, topic, speed_field, problem);
  sample->time_s = fromRosTime(header.stamp, leap_seconds).gpsSeconds();
  sample->forward_speed_m_per_s = speed;
  return true;
}

}  // namespace

bool toWheelSpeedSample(const nav_msgs::Odometry& message, const std::string& topic,
                        const gnss::LeapSecondTable& leap_seconds, const std::string& expected_frame,
                        vehicle::WheelSpeedSample* sample, InputReport* report) {
  return toSample(message.header, message.child_frame_id, "child_frame_id", message.twist.twist.linear.x,
                  "twist.twist.linear.x", topic, leap_seconds, expected_frame, sample, report);
}

bool toWheelSpeedSample(const geometry_msgs::TwistStamped& message, const std::string& topic,
                        const gnss::LeapSecondTable& leap_seconds, const std::string& expected_frame,
                        vehicle::WheelSpeedSample* sample, InputReport* report) {
  return toSample(message.header, message.header.frame_id, "header.frame_id", message.twist.linear.x, "twist.linear.x",
                  topic, leap_seconds, expected_frame, sample, report);
}

}  // namespace rfgo::ros_adapter
