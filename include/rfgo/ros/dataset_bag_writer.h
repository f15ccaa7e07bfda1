#pragma once
/// @file dataset_bag_writer.h
/// Writes a recorded or simulated dataset as a rosbag that replays to rfgo_node as a live receiver and IMU
/// would: rfgo/GnssEpoch on `epoch_topic` and the navigation data (rfgo/KeplerEphemeris,
/// rfgo/GlonassEphemeris, rfgo/IonosphereParameters) from RINEX, with the IMU either from an rfgo IMU CSV
/// (writeDatasetBag) or copied from a recorded bag (writeMergedBag: UrbanNav's /imu/data and, on request,
/// other topics such as the SPAN reference /novatel_data/inspvax).
///
/// Time: GNSS messages are stamped (header and bag time) in ROS time, GPST - (GPST - UTC) + 315964800 s,
/// plus `gnss_time_offset_s`; an epoch is written `epoch_latency_s` after its time tag, as a receiver
/// delivers it. The offset only moves the GNSS messages in the bag; the estimator aligns the IMU time tags
/// to GPST with its own imu_time_offset_s (config), so a bag whose IMU stamps lag GPST by d wants
/// imu_time_offset_s = d there and gnss_time_offset_s = d here (epochs then arrive after their IMU).
///
/// Navigation data: the ionosphere and every ephemeris are written before the first measurement and then
/// again every `ephemeris_repeat_s` of bag time, as the satellites broadcast them, on latched connections,
/// so that a node started late, or a bag played from the middle, still gets them.

#include <string>
#include <vector>

#include "rfgo/common/input_error.h"

namespace rfgo::ros_adapter {

struct DatasetBagOptions {
  std::string imu_topic = "/imu";
  std::string epoch_topic = "/gnss/epoch";
  std::string kepler_topic = "/gnss/kepler_ephemeris";
  std::string glonass_topic = "/gnss/glonass_ephemeris";
  std::string ionosphere_topic = "/gnss/ionosphere";
  std::string imu_frame = "imu";
  std::string antenna_frame = "gnss_antenna";
  /// GNSS epochs are written this long after their time tag, as a receiver delivers them [s].
  double epoch_latency_s = 0.05;
  /// Navigation data are repeated this often in bag time [s]; <= 0: written once, at the start.
  double ephemeris_repeat_s = 30.0;
  /// Added to the ROS stamps of every GNSS message [s] (see the file comment).
  double gnss_time_offset_s = 0.0;
  /// writeMergedBag: the topics copied from the source bag, unchanged (stamps and types as recorded).
  std::vector<std::string> copy_topics = {"/imu/data"};
  /// writeDatasetBag: an rfgo wheel-speed CSV (vehicle/wheel_speed_csv.h) written as nav_msgs/Odometry on
  /// `wheel_topic` (child_frame_id `base_link_frame`, the speed in twist.twist.linear.x); empty: none.
  std::string wheel_speed_path;
  std::string wheel_topic = "/wheel/odometry";
  std::string odom_frame = "odom";
  std::string base_link_frame = "base_link";
};

struct DatasetBagSummary {
  std::size_t imu_messages = 0;       ///< IMU messages written (CSV) or messages copied (merge)
  std::size_t wheel_messages = 0;     ///< wheel odometry messages written
  std::size_t epoch_messages = 0;
  std::size_t ephemeris_messages = 0; ///< Kepler and GLONASS messages, repeats included
  std::size_t navigation_repeats = 0; ///< times the navigation data were written
  InputReport report;                 ///< problems found in the inputs
};

/// RINEX obs + nav and an rfgo IMU CSV -> bag. Throws rfgo::InputError when an input cannot be read,
/// std::runtime_error (rosbag::BagException) when the bag cannot be written.
DatasetBagSummary writeDatasetBag(const std::string& observation_path, const std::vector<std::string>& navigation_paths,
                                  const std::string& imu_path, const std::string& bag_path,
                                  const DatasetBagOptions& options = {});

/// A recorded bag's `copy_topics` + the GNSS of RINEX obs + nav -> bag. A copy topic absent from the source
/// bag is reported (not an error); throws as writeDatasetBag, and when the source bag cannot be opened.
DatasetBagSummary writeMergedBag(const std::string& source_bag_path, const std::string& observation_path,
                                 const std::vector<std::string>& navigation_paths, const std::string& bag_path,
                                 const DatasetBagOptions& options = {});

}  // namespace rfgo::ros_adapter
