// FusionNode: construction and wiring (parameters, configuration, TF look-ups, publisher, solver thread,
// subscriptions, service, diagnostics). Callbacks: node_inputs.cpp; diagnostics: node_diagnostics.cpp.
#include "rfgo/ros/fusion/fusion_node.h"

#include <Eigen/Geometry>

#include <cstdio>

#include "rfgo/app/configuration_loader.h"
#include "rfgo/ros/precomputed_conversion.h"

namespace rfgo::ros_adapter {

FusionNode::FusionNode(ros::NodeHandle& node, ros::NodeHandle& private_node)
    : parameters_(loadNodeParameters(private_node)),
      configuration_(parameters_.config_file.empty() ? app::RfgoConfiguration()
                                                     : app::loadRfgoConfiguration(parameters_.config_file)),
      imu_monitor_(node.resolveName("imu"), parameters_.imu_stale_after_s, configuration_.node.input_warn_clear_after_s),
      gnss_monitor_(node.resolveName("gnss/epoch"), parameters_.gnss_stale_after_s,
                    configuration_.node.input_warn_clear_after_s),
      ephemeris_monitor_(node.resolveName("gnss/kepler_ephemeris"), 0.0, configuration_.node.input_warn_clear_after_s),
      navsatfix_monitor_(parameters_.navsatfix_topic.empty() ? std::string("(not subscribed)")
                                                             : node.resolveName(parameters_.navsatfix_topic),
                         parameters_.gnss_stale_after_s, configuration_.node.input_warn_clear_after_s),
      wheel_monitor_(parameters_.wheel_odometry_topic.empty() ? std::string("(not subscribed)")
                                                              : node.resolveName(parameters_.wheel_odometry_topic),
                     parameters_.wheel_stale_after_s, configuration_.node.input_warn_clear_after_s),
      tf_listener_(tf_buffer_) {
  if (!parameters_.navsatfix_topic.empty() && node.resolveName(parameters_.navsatfix_topic) == node.resolveName("fix")) {
    throw InputError({private_node.resolveName("navsatfix_topic"), 0, "navsatfix_topic",
                      "'" + parameters_.navsatfix_topic + "' is rfgo_node's own output fix topic: remap one of them"});
  }
  estimator::EstimatorOptions& options = configuration_.estimator;
  options = withNodeSequencing(options, parameters_);
  lookUpSensorFrames(&options);
  ROS_INFO_STREAM("rfgo_node: configuration " << (parameters_.config_file.empty() ? "built-in defaults" : parameters_.config_file)
                  << ", loss " << robust::kernelName(options.pseudorange_loss.type) << ", window "
                  << options.window_size << ", world frame " << parameters_.world_frame);
  publisher_ = std::make_unique<OutputPublisher>(node, parameters_, configuration_.node, tf_buffer_);
  solver_ = std::make_unique<SolverThread>(
      options, configuration_.node,
      [this](const estimator::EpochSolution& solution, double latency_s) { onEpochOutput(solution, latency_s); },
      [this](const estimator::EpochSolution& prediction) { publisher_->publishImuRate(prediction); },
      [this](const std::string& why) { onReset(why); });

  updater_.setHardwareID(parameters_.hardware_id);
  updater_.add("rfgo inputs", this, &FusionNode::reportInputs);
  updater_.add("rfgo estimator", this, &FusionNode::reportEstimator);
  updater_.add("rfgo node", this, &FusionNode::reportNode);
  // Subscriber queues sized for bursts (a 2 kHz flood is bounded by the solver queue, node.imu_queue_size).
  imu_subscriber_ = node.subscribe("imu", 2000, &FusionNode::onImu, this, ros::TransportHints().tcpNoDelay());
  epoch_subscriber_ = node.subscribe("gnss/epoch", 50, &FusionNode::onGnssEpoch, this);
  kepler_subscriber_ = node.subscribe("gnss/kepler_ephemeris", 500, &FusionNode::onKepler, this);
  glonass_subscriber_ = node.subscribe("gnss/glonass_ephemeris", 200, &FusionNode::onGlonass, this);
  ionosphere_subscriber_ = node.subscribe("gnss/ionosphere", 10, &FusionNode::onIonosphere, this);
  reset_service_ = private_node.advertiseService("reset", &FusionNode::onResetService, this);
  precomputed_subscriber_ = node.subscribe("gnss/precomputed_epoch", 50, &FusionNode::onPrecomputedEpoch, this);
  if (!parameters_.navsatfix_topic.empty()) {
    navsatfix_subscriber_ = node.subscribe(parameters_.navsatfix_topic, 50, &FusionNode::onNavSatFix, this);
  }
  if (!parameters_.wheel_odometry_topic.empty()) {
    wheel_subscriber_ = parameters_.wheel_odometry_type == "odometry"
                            ? node.subscribe(parameters_.wheel_odometry_topic, 500, &FusionNode::onWheelOdometry, this)
                            : node.subscribe(parameters_.wheel_odometry_topic, 500, &FusionNode::onWheelTwist, this);
    ROS_INFO_STREAM("rfgo_node: wheel odometry from " << wheel_monitor_.topic() << " (" << parameters_.wheel_odometry_type
                    << ", frame " << parameters_.wheel_odometry_frame << "): vehicle.wheel_speed on");
  }
  diagnostics_timer_ = node.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_.force_update(); });
}

FusionNode::~FusionNode() { solver_.reset(); }  // the thread stops before the publisher goes

void FusionNode::lookUpSensorFrames(estimator::EstimatorOptions* options) {
  const auto lookUp = [&](const std::string& frame, geometry_msgs::TransformStamped* transform) {
    if (frame.empty()) return false;
    try {
      *transform = tf_buffer_.lookupTransform(parameters_.base_link_frame, frame, ros::Time(0),
                                              ros::Duration(parameters_.tf_lookup_timeout_s));
      return true;
    } catch (const tf2::TransformException& error) {
      ROS_WARN_STREAM("rfgo_node: no TF " << parameters_.base_link_frame << " -> " << frame << " (" << error.what()
                      << "): using the configuration's value");
      return false;
    }
  };
  geometry_msgs::TransformStamped transform;
  if (lookUp(parameters_.imu_frame, &transform)) {
    const auto& q = transform.transform.rotation;
    options->imu_to_body_rotation = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    imu_frame_source_ = "TF " + parameters_.base_link_frame + " -> " + parameters_.imu_frame;
  }
  if (lookUp(parameters_.gnss_frame, &transform)) {
    const auto& t = transform.transform.translation;
    options->antenna_lever_arm_body_m = Eigen::Vector3d(t.x, t.y, t.z);
    antenna_frame_source_ = "TF " + parameters_.base_link_frame + " -> " + parameters_.gnss_frame;
  }
  ROS_INFO_STREAM("rfgo_node: IMU rotation from " << imu_frame_source_ << ", antenna lever arm ["
                  << options->antenna_lever_arm_body_m.transpose() << "] m from " << antenna_frame_source_);
}

bool FusionNode::onResetService(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  ROS_WARN("rfgo_node: reset requested (service): estimator restarts, ephemerides kept");
  solver_->requestReset("reset service called");
  return true;
}

void FusionNode::onReset(const std::string& why) {
  ROS_WARN_STREAM("rfgo_node: RESET: " << why);
  publisher_->reset();
  imu_monitor_.restart();
  gnss_monitor_.restart();
  navsatfix_monitor_.restart();
}

void FusionNode::onEpochOutput(const estimator::EpochSolution& solution, double latency_s) {
  const SolverStatistics statistics = solver_ ? solver_->statistics() : SolverStatistics();
  NodeStatusFigures figures;
  figures.latency_s = latency_s;
  figures.imu_samples_dropped = statistics.imuDropsTotal();
  figures.epochs_dropped = statistics.epochDropsTotal();
  publisher_->publishEpoch(solution, figures);
  // Logged once per decision: a new state, offset or mounting verdict (not the refining figures in between).
  const std::string state = estimator::timeOffsetAcquisitionStateName(solution.time_offset_acquisition_state);
  const std::string mounting_verdict = solution.imu_mounting.substr(0, solution.imu_mounting.find(':'));
  char offset[32];
  std::snprintf(offset, sizeof(offset), "%.3f", solution.imu_time_offset_s);
  const std::string decision = state + " " + offset + " " + mounting_verdict;
  const bool decided = solution.time_offset_acquisition_state != estimator::TimeOffsetAcquisitionState::kSearching ||
                       mounting_verdict != "checking";
  if (decided && decision != last_calibration_report_) {
    ROS_INFO_STREAM("rfgo_node: start-up calibration: IMU-GNSS time offset " << state << ": "
                                                                             << solution.time_offset_acquisition
                                                                             << "; IMU mounting " << solution.imu_mounting);
    last_calibration_report_ = decision;
  }
}

}  // namespace rfgo::ros_adapter
