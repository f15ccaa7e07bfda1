#include "rfgo/ros/fusion/output_publisher.h"

#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/NavSatFix.h>

#include <cmath>

#include "rfgo/FusionStatus.h"
#include "rfgo/estimator/imu_prediction.h"
#include "rfgo/ros/message_conversion.h"

namespace rfgo::ros_adapter {

namespace {

Eigen::Isometry3d toIsometry(const geometry_msgs::Vector3& translation, const geometry_msgs::Quaternion& rotation) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = Eigen::Quaterniond(rotation.w, rotation.x, rotation.y, rotation.z).normalized().toRotationMatrix();
  transform.translation() = Eigen::Vector3d(translation.x, translation.y, translation.z);
  return transform;
}

geometry_msgs::Transform toTransformMessage(const Eigen::Isometry3d& transform) {
  geometry_msgs::Transform message;
  message.translation.x = transform.translation().x();
  message.translation.y = transform.translation().y();
  message.translation.z = transform.translation().z();
  const Eigen::Quaterniond rotation(transform.linear());
  message.rotation.x = rotation.x();
  message.rotation.y = rotation.y();
  message.rotation.z = rotation.z();
  message.rotation.w = rotation.w();
  return message;
}

}  // namespace

OutputPublisher::OutputPublisher(ros::NodeHandle& node, const NodeParameters& parameters,
                                 const app::NodeOptions& options, const tf2_ros::Buffer& tf_buffer)
    : parameters_(parameters), options_(options), tf_buffer_(tf_buffer) {
  if (options_.use_datum) {
    datum_.setDatum({geodesy::degToRad(options_.datum(0)), geodesy::degToRad(options_.datum(1)), options_.datum(2)});
  }
  odometry_publisher_ = node.advertise<nav_msgs::Odometry>("odometry", 50);
  imu_odometry_publisher_ = node.advertise<nav_msgs::Odometry>("odometry/imu", 1000);
  path_publisher_ = node.advertise<nav_msgs::Path>("path", 2, true);
  fix_publisher_ = node.advertise<sensor_msgs::NavSatFix>("fix", 50);
  status_publisher_ = node.advertise<rfgo::FusionStatus>("fusion_status", 50);
  path_.header.frame_id = parameters_.world_frame;
}

std::optional<geodesy::Geodetic> OutputPublisher::datum() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return datum_.datum();
}

std::string OutputPublisher::tfMode() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tf_mode_;
}

void OutputPublisher::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  datum_.reset();
  path_.poses.clear();
  path_publisher_.publish(path_);
  last_tf_stamp_ = ros::Time();
}

nav_msgs::Odometry OutputPublisher::toOdometry(const estimator::EpochSolution& solution, const std::string& child_frame) {
  const app::MapState state = datum_.toMap(solution);
  nav_msgs::Odometry odometry;
  odometry.header.stamp = toRosTime(solution.time, leap_seconds_);
  odometry.header.frame_id = parameters_.world_frame;
  odometry.child_frame_id = child_frame;
  odometry.pose.pose.position.x = state.position_m.x();
  odometry.pose.pose.position.y = state.position_m.y();
  odometry.pose.pose.position.z = state.position_m.z();
  odometry.pose.pose.orientation.x = state.orientation_body_to_map.x();
  odometry.pose.pose.orientation.y = state.orientation_body_to_map.y();
  odometry.pose.pose.orientation.z = state.orientation_body_to_map.z();
  odometry.pose.pose.orientation.w = state.orientation_body_to_map.w();
  const Eigen::Vector3d velocity_body = state.orientation_body_to_map.inverse() * state.velocity_map_m_per_s;
  odometry.twist.twist.linear.x = velocity_body.x();
  odometry.twist.twist.linear.y = velocity_body.y();
  odometry.twist.twist.linear.z = velocity_body.z();
  const std::array<double, 36> pose_covariance = app::poseCovariance(state);
  const std::array<double, 36> twist_covariance = app::twistCovariance(state);
  std::copy(pose_covariance.begin(), pose_covariance.end(), odometry.pose.covariance.begin());
  std::copy(twist_covariance.begin(), twist_covariance.end(), odometry.twist.covariance.begin());
  return odometry;
}

void OutputPublisher::publishEpoch(const estimator::EpochSolution& solution, const NodeStatusFigures& figures) {
  std::lock_guard<std::mutex> lock(mutex_);
  rfgo::FusionStatus status = toFusionStatusMessage(solution, leap_seconds_, parameters_.world_frame);
  status.latency_s = figures.latency_s;
  status.imu_samples_dropped = figures.imu_samples_dropped;
  status.epochs_dropped = figures.epochs_dropped;
  status_publisher_.publish(status);
  if (!solution.valid) return;

  sensor_msgs::NavSatFix fix;
  fix.header.stamp = toRosTime(solution.time, leap_seconds_);
  fix.header.frame_id = parameters_.base_link_frame;
  const bool fused_fix = solution.state == estimator::EstimatorState::kRunning && !solution.gnss_only && !estimator::isPrediction(solution);
  fix.status.status = fused_fix ? sensor_msgs::NavSatStatus::STATUS_FIX : sensor_msgs::NavSatStatus::STATUS_NO_FIX;
  fix.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
  fix.latitude = geodesy::radToDeg(solution.position_geodetic.latitude_rad);
  fix.longitude = geodesy::radToDeg(solution.position_geodetic.longitude_rad);
  fix.altitude = solution.position_geodetic.height_m;
  const app::FixCovariance covariance = app::fixCovariance(solution);
  std::copy(covariance.covariance.begin(), covariance.covariance.end(), fix.position_covariance.begin());
  fix.position_covariance_type = covariance.type;
  fix_publisher_.publish(fix);
  if (solution.gnss_only) return;  // no attitude yet: no odometry or TF

  const nav_msgs::Odometry odometry = toOdometry(solution, parameters_.base_link_frame);
  odometry_publisher_.publish(odometry);
  appendToPath(odometry);
  if (!options_.tf_at_imu_rate) publishTf(odometry);
}

void OutputPublisher::publishImuRate(const estimator::EpochSolution& prediction) {
  if (!prediction.valid || prediction.gnss_only) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const nav_msgs::Odometry odometry = toOdometry(prediction, parameters_.base_link_frame);
  imu_odometry_publisher_.publish(odometry);
  if (options_.tf_at_imu_rate) publishTf(odometry);
}

void OutputPublisher::appendToPath(const nav_msgs::Odometry& odometry) {
  geometry_msgs::PoseStamped pose;
  pose.header = odometry.header;
  pose.pose = odometry.pose.pose;
  const bool moved = path_.poses.empty() ||
                     std::hypot(pose.pose.position.x - path_.poses.back().pose.position.x,
                                pose.pose.position.y - path_.poses.back().pose.position.y) >= options_.path_min_spacing_m;
  if (moved) {
    path_.poses.push_back(pose);
    if (path_.poses.size() > static_cast<std::size_t>(options_.path_max_poses)) path_.poses.erase(path_.poses.begin());
  }
  // At most 2 Hz: a long path is a large message.
  const ros::WallTime now = ros::WallTime::now();
  if (moved && (now - last_path_publish_).toSec() >= 0.5) {
    path_.header.stamp = odometry.header.stamp;
    path_publisher_.publish(path_);
    last_path_publish_ = now;
  }
}

void OutputPublisher::publishTf(const nav_msgs::Odometry& odometry) {
  if (!parameters_.publish_tf) return;
  if (odometry.header.stamp <= last_tf_stamp_) return;  // TF wants increasing stamps per frame pair
  last_tf_stamp_ = odometry.header.stamp;
  geometry_msgs::TransformStamped transform;
  transform.header = odometry.header;
  geometry_msgs::Vector3 position;
  position.x = odometry.pose.pose.position.x;
  position.y = odometry.pose.pose.position.y;
  position.z = odometry.pose.pose.position.z;
  const Eigen::Isometry3d world_to_base = toIsometry(position, odometry.pose.pose.orientation);
  Eigen::Isometry3d published = world_to_base;
  transform.child_frame_id = parameters_.base_link_frame;
  if (parameters_.world_frame == parameters_.map_frame && parameters_.odom_frame != parameters_.map_frame) {
    // Another node's odom -> base_link: publish map -> odom = (map -> base) * (odom -> base)^-1.
    std::string error;
    if (tf_buffer_.canTransform(parameters_.odom_frame, parameters_.base_link_frame, odometry.header.stamp,
                                &error)) {
      const geometry_msgs::TransformStamped odom_to_base =
          tf_buffer_.lookupTransform(parameters_.odom_frame, parameters_.base_link_frame, odometry.header.stamp);
      published = world_to_base * toIsometry(odom_to_base.transform.translation, odom_to_base.transform.rotation).inverse();
      transform.child_frame_id = parameters_.odom_frame;
    }
  }
  transform.transform = toTransformMessage(published);
  tf_mode_ = transform.header.frame_id + " -> " + transform.child_frame_id;
  tf_broadcaster_.sendTransform(transform);
}

}  // namespace rfgo::ros_adapter
