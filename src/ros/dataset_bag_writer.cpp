#include "rfgo/ros/dataset_bag_writer.h"

#include "rfgo/ros/wheel_odometry_input.h"
#include "rfgo/vehicle/wheel_speed_csv.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <set>

#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/ros/message_conversion.h"

namespace rfgo::ros_adapter {
namespace {

/// The connection header of a latched topic (rosbag play re-publishes it latched).
template <typename Message>
boost::shared_ptr<ros::M_string> latchedConnection() {
  auto header = boost::make_shared<ros::M_string>();
  (*header)["type"] = ros::message_traits::DataType<Message>::value();
  (*header)["md5sum"] = ros::message_traits::MD5Sum<Message>::value();
  (*header)["message_definition"] = ros::message_traits::Definition<Message>::value();
  (*header)["callerid"] = "/rfgo_make_bag";
  (*header)["latching"] = "1";
  return header;
}

/// The GNSS inputs of a bag, read from RINEX.
struct GnssInputs {
  gnss::NavigationData navigation;
  gnss::RinexObservationFile observations;
};

GnssInputs readGnss(const std::string& observation_path, const std::vector<std::string>& navigation_paths,
                    DatasetBagSummary* summary) {
  GnssInputs inputs;
  for (const std::string& path : navigation_paths) {
    const gnss::RinexNavigationReadResult read = gnss::readRinexNavigation(path);
    inputs.navigation.merge(read.data);
    for (const InputIssue& issue : read.report.issues) summary->report.add(issue);
  }
  inputs.observations = gnss::readRinexObservationFile(observation_path);
  for (const InputIssue& issue : inputs.observations.report.issues) summary->report.add(issue);
  return inputs;
}

/// GPST seconds -> ROS time with the GNSS offset.
ros::Time gnssStamp(double gps_seconds, const gnss::LeapSecondTable& leap_seconds, const DatasetBagOptions& options) {
  return toRosTime(gnss::GnssTime::fromGpsSeconds(gps_seconds + options.gnss_time_offset_s), leap_seconds);
}

/// The ionosphere and every ephemeris at `stamp`, latched.
void writeNavigation(rosbag::Bag* bag, const ros::Time& stamp, const gnss::NavigationData& navigation,
                     const DatasetBagOptions& options, DatasetBagSummary* summary) {
  static const auto ionosphere_connection = latchedConnection<rfgo::IonosphereParameters>();
  static const auto kepler_connection = latchedConnection<rfgo::KeplerEphemeris>();
  static const auto glonass_connection = latchedConnection<rfgo::GlonassEphemeris>();
  rfgo::IonosphereParameters ionosphere = toIonosphereMessage(navigation.ionosphere);
  ionosphere.header.stamp = stamp;
  bag->write(options.ionosphere_topic, stamp, ionosphere, ionosphere_connection);
  for (const gnss::KeplerEphemeris& ephemeris : navigation.kepler) {
    rfgo::KeplerEphemeris message = toKeplerEphemerisMessage(ephemeris);
    message.header.stamp = stamp;
    bag->write(options.kepler_topic, stamp, message, kepler_connection);
    ++summary->ephemeris_messages;
  }
  for (const gnss::GlonassEphemeris& ephemeris : navigation.glonass) {
    rfgo::GlonassEphemeris message = toGlonassEphemerisMessage(ephemeris);
    message.header.stamp = stamp;
    bag->write(options.glonass_topic, stamp, message, glonass_connection);
    ++summary->ephemeris_messages;
  }
  ++summary->navigation_repeats;
}

/// Navigation data from `start` (ROS time) and then every ephemeris_repeat_s up to `end`; the epochs.
void writeGnss(rosbag::Bag* bag, const GnssInputs& gnss_inputs, const ros::Time& start, const ros::Time& end,
               const gnss::LeapSecondTable& leap_seconds, const DatasetBagOptions& options, DatasetBagSummary* summary) {
  writeNavigation(bag, start, gnss_inputs.navigation, options, summary);
  if (options.ephemeris_repeat_s > 0.0) {
    for (ros::Time t = start + ros::Duration(options.ephemeris_repeat_s); t <= end;
         t += ros::Duration(options.ephemeris_repeat_s)) {
      writeNavigation(bag, t, gnss_inputs.navigation, options, summary);
    }
  }
  for (const gnss::ObservationEpoch& epoch : gnss_inputs.observations.epochs) {
    rfgo::GnssEpoch message = toGnssEpochMessage(epoch, leap_seconds);
    message.header.stamp = gnssStamp(epoch.time.gpsSeconds(), leap_seconds, options);
    message.header.frame_id = options.antenna_frame;
    bag->write(options.epoch_topic, gnssStamp(epoch.time.gpsSeconds() + options.epoch_latency_s, leap_seconds, options),
               message);
    ++summary->epoch_messages;
  }
}

}  // namespace

DatasetBagSummary writeDatasetBag(const std::string& observation_path, const std::vector<std::string>& navigation_paths,
                                  const std::string& imu_path, const std::string& bag_path,
                                  const DatasetBagOptions& options) {
  DatasetBagSummary summary;
  const gnss::LeapSecondTable leap_seconds;
  const GnssInputs gnss_inputs = readGnss(observation_path, navigation_paths, &summary);
  const std::vector<imu::ImuSample> samples = imu::readImuCsv(imu_path, &summary.report);

  rosbag::Bag bag;
  bag.open(bag_path, rosbag::bagmode::Write);
  for (const imu::ImuSample& sample : samples) {
    const sensor_msgs::Imu message = toImuMessage(sample, leap_seconds, options.imu_frame);
    bag.write(options.imu_topic, message.header.stamp, message);
    ++summary.imu_messages;
  }
  if (!options.wheel_speed_path.empty()) {
    for (const vehicle::WheelSpeedSample& sample : vehicle::readWheelSpeedCsv(options.wheel_speed_path, &summary.report)) {
      const nav_msgs::Odometry message =
          toWheelOdometryMessage(sample, leap_seconds, options.odom_frame, options.base_link_frame, 0.05);
      bag.write(options.wheel_topic, message.header.stamp, message);
      ++summary.wheel_messages;
    }
  }
  // Navigation data just before the first measurement of any kind, repeated up to the last one.
  const auto& epochs = gnss_inputs.observations.epochs;
  double first_s = samples.empty() ? 1e300 : samples.front().time_s;
  double last_s = samples.empty() ? -1e300 : samples.back().time_s;
  if (!epochs.empty()) {
    first_s = std::min(first_s, epochs.front().time.gpsSeconds() + options.gnss_time_offset_s);
    last_s = std::max(last_s, epochs.back().time.gpsSeconds() + options.gnss_time_offset_s);
  }
  if (first_s < 1e300) {
    const ros::Time start = toRosTime(gnss::GnssTime::fromGpsSeconds(first_s - 0.01), leap_seconds);
    const ros::Time end = toRosTime(gnss::GnssTime::fromGpsSeconds(last_s), leap_seconds);
    writeGnss(&bag, gnss_inputs, start, end, leap_seconds, options, &summary);
  }
  bag.close();
  return summary;
}

DatasetBagSummary writeMergedBag(const std::string& source_bag_path, const std::string& observation_path,
                                 const std::vector<std::string>& navigation_paths, const std::string& bag_path,
                                 const DatasetBagOptions& options) {
  DatasetBagSummary summary;
  const gnss::LeapSecondTable leap_seconds;
  const GnssInputs gnss_inputs = readGnss(observation_path, navigation_paths, &summary);
  rosbag::Bag source;
  source.open(source_bag_path, rosbag::bagmode::Read);
  rosbag::Bag bag;
  bag.open(bag_path, rosbag::bagmode::Write);
  ros::Time first = ros::TIME_MAX, last = ros::TIME_MIN;
  std::set<std::string> copied_topics;
  rosbag::View view(source, rosbag::TopicQuery(options.copy_topics));
  for (const rosbag::MessageInstance& instance : view) {
    bag.write(instance.getTopic(), instance.getTime(), instance, instance.getConnectionHeader());
    copied_topics.insert(instance.getTopic());
    first = std::min(first, instance.getTime());
    last = std::max(last, instance.getTime());
    ++summary.imu_messages;
  }
  source.close();
  for (const std::string& topic : options.copy_topics) {
    if (!copied_topics.count(topic)) summary.report.add({source_bag_path, 0, topic, "topic not in the source bag"});
  }
  const auto& epochs = gnss_inputs.observations.epochs;
  if (!epochs.empty()) {
    first = std::min(first, gnssStamp(epochs.front().time.gpsSeconds(), leap_seconds, options));
    last = std::max(last, gnssStamp(epochs.back().time.gpsSeconds(), leap_seconds, options));
  }
  if (first <= last) writeGnss(&bag, gnss_inputs, first - ros::Duration(0.01), last, leap_seconds, options, &summary);
  bag.close();
  return summary;
}

}  // namespace rfgo::ros_adapter
