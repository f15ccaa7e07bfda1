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

nav_msgs::Odometry toWheelOdometryMessage(const vehicle::WheelSpeedSample& sample, const gnss::LeapSecondTable& leap_seconds,
                                          const std::string& odom_frame, const std::string& body_frame,
                                          double speed_std_m_per_s) {
  nav_msgs::Odometry message;
  message.header.stamp = toRosTime(gnss::GnssTime::fromGpsSeconds(sample.time_s), leap_seconds);
  message.header.frame_id = odom_frame;
  message.child_frame_id = body_frame;
  message.pose.pose.orientation.w = 1.0;
  message.pose.covariance[0] = -1.0;  // no pose
  message.twist.twist.linear.x = sample.forward_speed_m_per_s;
  for (int i = 0; i < 6; ++i) message.twist.covariance[i * 7] = -1.0;  // only the forward speed is measured
  message.twist.covariance[0] = speed_std_m_per_s * speed_std_m_per_s;
  return message;
}

}  // namespace rfgo::ros_adapter
