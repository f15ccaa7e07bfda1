#pragma once
/// @file bag_inputs.h
/// What in a bag rfgo can use, by message type: IMU, rfgo's own GNSS topics, u-blox raw data recorded by the
/// ublox driver (ublox_msgs RXM-RAWX / RXM-SFRBX), GVINS-format gnss_comm topics and references; and the roslaunch
/// line that plays them into rfgo_node (launch/replay_bag.launch). A sensor_msgs/NavSatFix topic is part of the
/// line only when the bag has no raw GNSS (rfgo_node fuses its fixes loosely coupled; raw measurements win). A
/// nav_msgs/Odometry or geometry_msgs/TwistStamped topic is offered as the wheel odometry. What rfgo_node itself
/// published (a connection whose caller is a node named rfgo_node: its odometry, fix) is not an input.

#include <cstddef>
#include <string>
#include <vector>

namespace rosbag {
class Bag;
}

namespace rfgo::ros_adapter {

enum class BagInputRole {
  kImu,               ///< sensor_msgs/Imu
  kGnssEpoch,         ///< rfgo/GnssEpoch (tightly coupled)
  kPrecomputedEpoch,  ///< rfgo/PrecomputedEpoch
  kNavigation,        ///< rfgo Kepler/GLONASS ephemerides, ionosphere
  kUbloxRawx,         ///< ublox_msgs/RxmRAWX (through rfgo_ublox_node's topic mode)
  kUbloxSfrbx,        ///< ublox_msgs/RxmSFRBX (through rfgo_ublox_node's topic mode)
  kGnssComm,          ///< gnss_comm/* (through rfgo_gnss_comm_adapter)
  kNavSatFix,         ///< sensor_msgs/NavSatFix (loosely coupled, without raw GNSS)
  kWheelOdometry,     ///< nav_msgs/Odometry or geometry_msgs/TwistStamped (the vehicle's forward speed)
  kReference,         ///< a reference solution (novatel_msgs/INSPVAX) for rfgo_bag_to_trajectory
};

struct BagInputTopic {
  std::string topic, datatype;
  std::size_t messages = 0;
  BagInputRole role = BagInputRole::kImu;
};

/// The role of a message type, false when rfgo has no use for it.
bool bagInputRole(const std::string& datatype, BagInputRole* role);

/// What the role is used for, one short phrase ("IMU", "raw GNSS epochs (tightly coupled)", ...).
std::string describeBagInputRole(BagInputRole role);

/// Every topic of `bag` that rfgo can use, in topic order.
std::vector<BagInputTopic> usableBagTopics(const rosbag::Bag& bag);

/// `roslaunch rfgo replay_bag.launch bag:=... imu_topic:=...` for the usable topics; empty without an IMU topic or
/// without GNSS input (rfgo GnssEpoch, else ublox_msgs RXM-RAWX, else NavSatFix fixes). A wheel odometry topic adds
/// wheel_odometry_topic (and wheel_odometry_type:=twist_stamped for a TwistStamped one). Of several topics of one
/// role the one with the most messages is taken.
std::string replayLaunchLine(const std::string& bag_path, const std::vector<BagInputTopic>& topics);

}  // namespace rfgo::ros_adapter
