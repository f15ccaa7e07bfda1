#pragma once
/// @file fusion_node.h
/// rfgo_node's ROS wiring (docs/node.md: topics, frames, parameters, faults).
///
/// Subscribes (relative names, remap them):
///   imu (sensor_msgs/Imu), gnss/epoch (rfgo/GnssEpoch), gnss/kepler_ephemeris (rfgo/KeplerEphemeris),
///   gnss/glonass_ephemeris (rfgo/GlonassEphemeris), gnss/ionosphere (rfgo/IonosphereParameters),
///   gnss/precomputed_epoch (rfgo/PrecomputedEpoch, satellites with a given state instead of ephemerides),
///   gnss/navsatfix (sensor_msgs/NavSatFix, ~navsatfix_topic: position fixes fused loosely coupled when no
///   raw epochs come), ~wheel_odometry_topic (nav_msgs/Odometry or geometry_msgs/TwistStamped,
///   ~wheel_odometry_type: the forward speed for the wheel-speed factor; not subscribed by default).
/// Publishes (output_publisher.h): odometry, odometry/imu, path, fix, fusion_status, TF, and diagnostics.
/// Service: reset (std_srvs/Empty): the sequencer and estimator start over (ephemerides kept).
///
/// Threads: the ROS callbacks (node_inputs.cpp) only convert, validate and queue; the solver thread
/// (solver_thread.h) runs the core's estimator::EpochSequencer, the same scheduler as the offline replay,
/// and publishes. Bad messages are left out, counted per topic and kind, warned about (throttled per kind,
/// naming topic and field) and reported in diagnostics (node_diagnostics.cpp).

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <string>

#include "rfgo/GlonassEphemeris.h"
#include "rfgo/GnssEpoch.h"
#include "rfgo/IonosphereParameters.h"
#include "rfgo/KeplerEphemeris.h"
#include "rfgo/PrecomputedEpoch.h"
#include "rfgo/app/rfgo_configuration.h"
#include "rfgo/common/input_error.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/gnss/gnss_time.h"
#include "rfgo/ros/fusion/input_monitor.h"
#include "rfgo/ros/fusion/node_parameters.h"
#include "rfgo/ros/fusion/output_publisher.h"
#include "rfgo/ros/fusion/solver_thread.h"

namespace rfgo::ros_adapter {

class FusionNode {
 public:
  /// Throws rfgo::InputError when the configuration file cannot be read.
  FusionNode(ros::NodeHandle& node, ros::NodeHandle& private_node);
  ~FusionNode();

 private:
  // node_inputs.cpp
  void onImu(const sensor_msgs::Imu::ConstPtr& message);
  void onGnssEpoch(const rfgo::GnssEpoch::ConstPtr& message);
  /// gnss/precomputed_epoch: satellites with a given state (PrecomputedEpoch.msg), no ephemeris needed.
  void onPrecomputedEpoch(const rfgo::PrecomputedEpoch::ConstPtr& message);
  void onKepler(const rfgo::KeplerEphemeris::ConstPtr& message);
  void onGlonass(const rfgo::GlonassEphemeris::ConstPtr& message);
  void onIonosphere(const rfgo::IonosphereParameters::ConstPtr& message);
  /// ~navsatfix_topic: a position fix (navsatfix_input.h), refused by field when it is not usable.
  void onNavSatFix(const sensor_msgs::NavSatFix::ConstPtr& message);
  /// ~wheel_odometry_topic: the forward speed (wheel_odometry_input.h), refused by field when it is not usable.
  void onWheelOdometry(const nav_msgs::Odometry::ConstPtr& message);
  void onWheelTwist(const geometry_msgs::TwistStamped::ConstPtr& message);
  void pushWheelSpeed(bool usable, const vehicle::WheelSpeedSample& sample, const InputReport& report);
  /// Reports every issue of `report` to `monitor` and warns (throttled per kind) naming topic and field.
  void reportIssues(InputMonitor& monitor, const InputReport& report, double now_s);
  void reportIssue(InputMonitor& monitor, const std::string& field, const std::string& what, double now_s);
  /// Solver-thread callbacks.
  void onEpochOutput(const estimator::EpochSolution& solution, double latency_s);
  void onReset(const std::string& why);
  bool onResetService(std_srvs::Empty::Request& request, std_srvs::Empty::Response& response);

  // fusion_node.cpp
  /// The IMU rotation and antenna lever arm from TF when ~imu_frame / ~gnss_frame are set.
  void lookUpSensorFrames(estimator::EstimatorOptions* options);

  // node_diagnostics.cpp
  void reportInputs(diagnostic_updater::DiagnosticStatusWrapper& status);
  void reportEstimator(diagnostic_updater::DiagnosticStatusWrapper& status);
  void reportNode(diagnostic_updater::DiagnosticStatusWrapper& status);

  NodeParameters parameters_;
  /// The configuration file (~config_file); its estimator part with the ROS parameters' sequencer overrides
  /// and the sensor frames from TF applied. The node reads `node` and the estimator part.
  app::RfgoConfiguration configuration_;
  gnss::LeapSecondTable leap_seconds_;
  std::string imu_frame_source_ = "configuration", antenna_frame_source_ = "configuration";

  InputMonitor imu_monitor_, gnss_monitor_, ephemeris_monitor_, navsatfix_monitor_, wheel_monitor_;
  std::size_t last_wheel_out_of_order_drops_ = 0;  ///< reported to the wheel monitor
  /// The start-up calibration's last logged decision: state, offset, mounting verdict (solver thread only).
  std::string last_calibration_report_;
  std::size_t last_ignored_position_fixes_ = 0;  ///< reported to the NavSatFix monitor
  std::size_t last_imu_duplicate_drops_ = 0, last_imu_out_of_order_drops_ = 0;  ///< reported to the monitors
  std::size_t last_sequencer_epoch_drops_ = 0;
  std::size_t last_imu_jump_rejections_ = 0, last_misstamped_epochs_ = 0;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  diagnostic_updater::Updater updater_;
  std::unique_ptr<OutputPublisher> publisher_;
  std::unique_ptr<SolverThread> solver_;  ///< after the publisher: stopped first
  ros::Subscriber imu_subscriber_, epoch_subscriber_, kepler_subscriber_, glonass_subscriber_, ionosphere_subscriber_;
  ros::ServiceServer reset_service_;
  ros::Subscriber precomputed_subscriber_, navsatfix_subscriber_, wheel_subscriber_;
  ros::Timer diagnostics_timer_;
};

}  // namespace rfgo::ros_adapter
