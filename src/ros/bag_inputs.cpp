#include "rfgo/ros/bag_inputs.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <map>
#include <utility>

namespace rfgo::ros_adapter {
namespace {

const std::map<std::string, BagInputRole>& rolesByDatatype() {
  static const std::map<std::string, BagInputRole> roles = {
      {"sensor_msgs/Imu", BagInputRole::kImu},
      {"rfgo/GnssEpoch", BagInputRole::kGnssEpoch},
      {"rfgo/PrecomputedEpoch", BagInputRole::kPrecomputedEpoch},
      {"rfgo/KeplerEphemeris", BagInputRole::kNavigation},
      {"rfgo/GlonassEphemeris", BagInputRole::kNavigation},
      {"rfgo/IonosphereParameters", BagInputRole::kNavigation},
      {"ublox_msgs/RxmRAWX", BagInputRole::kUbloxRawx},
      {"ublox_msgs/RxmSFRBX", BagInputRole::kUbloxSfrbx},
      {"gnss_comm/GnssMeasMsg", BagInputRole::kGnssComm},
      {"gnss_comm/GnssEphemMsg", BagInputRole::kGnssComm},
      {"gnss_comm/GnssGloEphemMsg", BagInputRole::kGnssComm},
      {"gnss_comm/StampedFloat64Array", BagInputRole::kGnssComm},
      {"sensor_msgs/NavSatFix", BagInputRole::kNavSatFix},
      {"nav_msgs/Odometry", BagInputRole::kWheelOdometry},
      {"geometry_msgs/TwistStamped", BagInputRole::kWheelOdometry},
      {"novatel_msgs/INSPVAX", BagInputRole::kReference},
  };
  return roles;
}

/// The topic of `role` with the most messages, or nullptr.
const BagInputTopic* busiest(const std::vector<BagInputTopic>& topics, BagInputRole role) {
  const BagInputTopic* found = nullptr;
  for (const BagInputTopic& topic : topics) {
    if (topic.role == role && (!found || topic.messages > found->messages)) found = &topic;
  }
  return found;
}

std::string busiestTopic(const std::vector<BagInputTopic>& topics, BagInputRole role) {
  const BagInputTopic* found = busiest(topics, role);
  return found ? found->topic : std::string();
}

/// Whether a connection's publisher (its header's callerid) is rfgo_node, by the last part of the name: its outputs
/// (odometry, fix, status) are not inputs.
bool publishedByTheFusionNode(const rosbag::ConnectionInfo& connection) {
  if (!connection.header) return false;
  const auto callerid = connection.header->find("callerid");
  if (callerid == connection.header->end()) return false;
  return callerid->second.substr(callerid->second.find_last_of('/') + 1) == "rfgo_node";
}

}  // namespace

bool bagInputRole(const std::string& datatype, BagInputRole* role) {
  const auto found = rolesByDatatype().find(datatype);
  if (found == rolesByDatatype().end()) return false;
  *role = found->second;
  return true;
}

std::string describeBagInputRole(BagInputRole role) {
  switch (role) {
    case BagInputRole::kImu: return "IMU";
    case BagInputRole::kGnssEpoch: return "raw GNSS epochs (tightly coupled)";
    case BagInputRole::kPrecomputedEpoch: return "precomputed GNSS epochs (tightly coupled)";
    case BagInputRole::kNavigation: return "navigation data (ephemerides, ionosphere)";
    case BagInputRole::kUbloxRawx: return "u-blox raw measurements, via rfgo_ublox_node (tightly coupled)";
    case BagInputRole::kUbloxSfrbx: return "u-blox navigation subframes, via rfgo_ublox_node";
    case BagInputRole::kGnssComm: return "GVINS-format GNSS, via rfgo_gnss_comm_adapter (tightly coupled)";
    case BagInputRole::kNavSatFix: return "GNSS fixes (loosely coupled, when the bag has no raw GNSS)";
    case BagInputRole::kWheelOdometry: return "wheel odometry (its forward speed; check that it is the vehicle's)";
    case BagInputRole::kReference: return "reference solution, for rfgo_bag_to_trajectory";
  }
  return "";
}

std::vector<BagInputTopic> usableBagTopics(const rosbag::Bag& bag) {
  std::map<std::string, BagInputTopic> by_topic;
  rosbag::View view(bag);
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    BagInputRole role;
    if (!bagInputRole(connection->datatype, &role) || publishedByTheFusionNode(*connection)) continue;
    BagInputTopic& topic = by_topic[connection->topic];
    topic.topic = connection->topic;
    topic.datatype = connection->datatype;
    topic.role = role;
  }
  for (auto& [name, topic] : by_topic) topic.messages = rosbag::View(bag, rosbag::TopicQuery(name)).size();
  std::vector<BagInputTopic> topics;
  for (auto& entry : by_topic) topics.push_back(std::move(entry.second));
  return topics;
}

std::string replayLaunchLine(const std::string& bag_path, const std::vector<BagInputTopic>& topics) {
  const std::string imu = busiestTopic(topics, BagInputRole::kImu);
  const std::string epoch = busiestTopic(topics, BagInputRole::kGnssEpoch);
  const std::string rawx = busiestTopic(topics, BagInputRole::kUbloxRawx);
  const std::string sfrbx = busiestTopic(topics, BagInputRole::kUbloxSfrbx);
  const std::string navsatfix = busiestTopic(topics, BagInputRole::kNavSatFix);
  if (imu.empty() || (epoch.empty() && rawx.empty() && navsatfix.empty())) return "";
  std::string line = "roslaunch rfgo replay_bag.launch bag:=" + bag_path + " imu_topic:=" + imu;
  if (!epoch.empty()) {
    line += " gnss_topic:=" + epoch;
  } else if (!rawx.empty()) {
    line += " ublox_rawx_topic:=" + rawx + (sfrbx.empty() ? "" : " ublox_sfrbx_topic:=" + sfrbx);
  } else {
    line += " navsatfix_topic:=" + navsatfix;  // raw measurements win; fixes only without them
  }
  if (const BagInputTopic* wheel = busiest(topics, BagInputRole::kWheelOdometry)) {
    line += " wheel_odometry_topic:=" + wheel->topic;
    if (wheel->datatype == "geometry_msgs/TwistStamped") line += " wheel_odometry_type:=twist_stamped";
  }
  return line;
}

}  // namespace rfgo::ros_adapter
