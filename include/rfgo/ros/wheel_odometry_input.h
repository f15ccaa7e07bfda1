#pragma once
/// @file wheel_odometry_input.h
/// Wheel odometry as an input of rfgo_node: nav_msgs/Odometry (twist in child_frame_id) or
/// geometry_msgs/TwistStamped (twist in header.frame_id), chosen by ~wheel_odometry_type. Only the forward speed,
/// twist.linear.x, is used (vehicle/wheel_speed.h); the reading's checks are the core's
/// (vehicle::wheelSpeedProblem), the message's (stamp, frame) are here.

#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>

#include <string>

#include "rfgo/common/input_error.h"
#include "rfgo/gnss/gnss_time.h"
#include "rfgo/vehicle/wheel_speed.h"

namespace rfgo::ros_adapter {

/// The forward speed of an odometry message; false (the problem in `report`, naming `topic` and the field:
/// header.stamp, child_frame_id, twist.twist.linear.x) when it is refused. `expected_frame`: the frame the twist
/// must be in (empty: any); a message with an empty frame is taken as in it.
bool toWheelSpeedSample(const nav_msgs::Odometry& message, const std::string& topic,
                        const gnss::LeapSecondTable& leap_seconds, const std::string& expected_frame,
                        vehicle::WheelSpeedSample* sample, InputReport* report);
/// The same for a TwistStamped (fields header.stamp, header.frame_id, twist.linear.x).
bool toWheelSpeedSample(const geometry_msgs::TwistStamped& message, const std::string& topic,
                        const gnss::LeapSecondTable& leap_seconds, const std::string& expected_frame,
                        vehicle::WheelSpeedSample* sample, InputReport* report);

/// A wheel-speed sample as nav_msgs/Odometry (header.frame_id `odom_frame`, child_frame_id `body_frame`, the speed in
/// twist.twist.linear.x with `speed_std_m_per_s` as its variance's square root; pose and the other twist rows
/// unknown: covariance -1), for rfgo_make_bag and the tests.
nav_msgs::Odometry toWheelOdometryMessage(const vehicle::WheelSpeedSample& sample, const gnss::LeapSecondTable& leap_seconds,
                                          const std::string& odom_frame, const std::string& body_frame,
                                          double speed_std_m_per_s);

}  // namespace rfgo::ros_adapter
