// FusionNode's diagnostics (1 Hz): inputs (per topic, issues by kind), estimator (state and why, with
// levels that do not claim more than was done) and node (threads, queues, drops, latency, frames, datum).
#include <diagnostic_msgs/DiagnosticStatus.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "rfgo/common/geodesy.h"
#include "rfgo/ros/fusion/fusion_node.h"

namespace rfgo::ros_adapter {

namespace {

using diagnostic_msgs::DiagnosticStatus;

std::string milliseconds(double seconds) {
  std::ostringstream text;
  text.precision(1);
  text << std::fixed << seconds * 1e3 << " ms";
  return text.str();
}

}  // namespace

void FusionNode::reportInputs(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const double now_s = ros::WallTime::now().toSec();
  // The drops decided by the sequencer (solver thread) become input issues of their topic here.
  const SolverStatistics statistics = solver_->statistics();
  // Each counter's growth since the last report becomes one issue of its kind ("...: N dropped"); duplicates
  // and samples older than the previous one are separate kinds, each warned about on its own.
  const auto report_growth = [&](InputMonitor& monitor, const char* field, const std::string& what,
                                 std::size_t count, std::size_t* reported, const char* verb) {
    if (count > *reported) reportIssue(monitor, field, what + ": " + std::to_string(count - *reported) + " " + verb, now_s);
    *reported = count;
  };
  report_growth(imu_monitor_, "header.stamp", "equal to the previous sample's (duplicate stamp)",
                statistics.imu_duplicates, &last_imu_duplicate_drops_, "dropped");
  report_growth(imu_monitor_, "header.stamp", "before the previous sample's (out of order)", statistics.imu_out_of_order,
                &last_imu_out_of_order_drops_, "dropped");
  report_growth(imu_monitor_, "header.stamp",
                "isolated time jump (more than sequencer.imu_jump_threshold_s from the stream)",
                statistics.imu_jump_samples_rejected, &last_imu_jump_rejections_, "rejected");
  report_growth(wheel_monitor_, "header.stamp", "not after the previous sample's (out of order or duplicate)",
                statistics.wheel_out_of_order, &last_wheel_out_of_order_drops_, "dropped");
  report_growth(gnss_monitor_, "time", "not after the last processed epoch (late or duplicate)",
                statistics.epochs_late_or_duplicate - statistics.epochs_misstamped, &last_sequencer_epoch_drops_,
                "dropped");
  report_growth(gnss_monitor_, "time", "more than sequencer.maximum_epoch_imu_mismatch_s from the IMU time",
                statistics.epochs_misstamped, &last_misstamped_epochs_, "rejected");
  // A silent input is an issue of its own kind (counted, warned about, shown).
  for (InputMonitor* monitor : {&imu_monitor_, &gnss_monitor_, &navsatfix_monitor_, &wheel_monitor_}) {
    if (monitor->stale(now_s)) {
      char silent[32];
      std::snprintf(silent, sizeof(silent), "silent for %.1f s", monitor->silentFor(now_s));
      reportIssue(*monitor, "(stream)", silent, now_s);
    }
  }

  // Fixes left out because raw epochs came are not faults: counted and shown, logged (throttled) as information.
  if (statistics.position_fixes_ignored > last_ignored_position_fixes_) {
    ROS_INFO_STREAM_THROTTLE(30.0, "rfgo_node: " << navsatfix_monitor_.topic() << ": "
                                   << statistics.position_fixes_ignored - last_ignored_position_fixes_
                                   << " fixes ignored: raw epochs win (position_fix.raw_epoch_precedence_s)");
    last_ignored_position_fixes_ = statistics.position_fixes_ignored;
  }
  status.summary(DiagnosticStatus::OK, "inputs nominal");
  imu_monitor_.report(now_s, status);
  // A receiver gives raw epochs or NavSatFix fixes: the input it does not use is not missing.
  const bool navsatfix_used = navsatfix_monitor_.acceptedCount() + navsatfix_monitor_.issueCount() > 0;
  if (!navsatfix_used || gnss_monitor_.acceptedCount() + gnss_monitor_.issueCount() > 0) {
    gnss_monitor_.report(now_s, status);
    ephemeris_monitor_.report(now_s, status);
  }
  if (!parameters_.wheel_odometry_topic.empty()) wheel_monitor_.report(now_s, status);
  if (navsatfix_used) {
    navsatfix_monitor_.report(now_s, status);
    status.add(navsatfix_monitor_.topic() + " fixes fused", statistics.position_fixes_processed);
    status.add(navsatfix_monitor_.topic() + " fixes ignored (raw epochs win)", statistics.position_fixes_ignored);
  }
}

void FusionNode::reportEstimator(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const SolverStatistics statistics = solver_->statistics();
  const estimator::EpochSolution& last = statistics.last_solution;
  const std::string name = estimator::estimatorStateName(statistics.state);
  const std::string reason = statistics.have_solution ? last.state_reason : "no epoch processed yet";
  const double now_s = ros::WallTime::now().toSec();
  using estimator::EstimatorState;
  switch (statistics.state) {
    case EstimatorState::kRunning:
      if (statistics.have_solution && !last.converged) {
        status.summary(DiagnosticStatus::WARN, name + ": the last solve did not converge: " + reason);
      } else {
        status.summary(DiagnosticStatus::OK, name + ": " + reason);
      }
      break;
    case EstimatorState::kWaitingForEphemeris: {
      const double waiting_s = statistics.first_epoch_wall_s < 0.0 ? 0.0 : now_s - statistics.first_epoch_wall_s;
      const auto level = statistics.first_epoch_wall_s < 0.0 ? DiagnosticStatus::OK
                         : waiting_s > configuration_.node.ephemeris_wait_error_after_s ? DiagnosticStatus::ERROR
                                                                                         : DiagnosticStatus::WARN;
      status.summary(level, name + " for " + std::to_string(static_cast<int>(waiting_s)) + " s since the first epoch (" +
                                std::to_string(ephemeris_monitor_.acceptedCount()) + " ephemerides accepted): " + reason);
      break;
    }
    case EstimatorState::kAligning:
      status.summary(DiagnosticStatus::OK, name + ": " + reason);
      break;
    case EstimatorState::kDegraded:
    case EstimatorState::kReinitializing:
      status.summary(DiagnosticStatus::WARN, name + ": " + reason);
      break;
  }
  if (statistics.have_solution && last.valid && !last.gnss_only && !last.from_position_fix && last.satellites_used < 4) {
    status.mergeSummary(DiagnosticStatus::WARN, "only " + std::to_string(last.satellites_used) +
                                                    " satellites used at the last epoch (fused with the IMU, weakly observed)");
  }
  if (statistics.have_solution && last.valid && last.protection_level_alert) {
    status.mergeSummary(DiagnosticStatus::WARN, "protection level above its alert limit (HPL " +
                                                    std::to_string(last.horizontal_protection_level_m) + " m, VPL " +
                                                    std::to_string(last.vertical_protection_level_m) + " m)");
  }
  if (status.level >= DiagnosticStatus::WARN) ROS_WARN_STREAM_THROTTLE(5.0, "rfgo_node: estimator: " << status.message);
  status.add("epochs processed", statistics.processed_epochs);
  status.add("IMU-only outputs across GNSS gaps", statistics.gap_predictions);
  status.add("epochs waiting for IMU", statistics.pending_epochs);
  status.add("last solve converged", statistics.have_solution && last.converged);
  status.add("satellites used", last.satellites_used);
  status.add("satellites down-weighted", last.satellites_downweighted);
  status.add("carrier phases used (TDCP)", last.carrier_phases_used);
  status.add("cycle slips detected", last.cycle_slips_detected);
  status.add("solve time [s]", last.solve_time_s);
  status.add("covariance time [s]", last.covariance_time_s);
  status.add("robust loss", last.loss_name);
  status.add("robust alpha", last.robust_alpha);
  status.add("robust scale (inlier sigma for scale_mixture)", last.robust_scale);
  status.add("robust inlier share (scale_mixture)", last.robust_inlier_share);
  status.add("robust outlier scale (scale_mixture)", last.robust_outlier_scale);
  status.add("covariance valid", last.covariance_valid);
  status.add("pseudorange variance factor (covariance scale)", last.pseudorange_variance_factor);
  status.add("horizontal protection level [m]", last.horizontal_protection_level_m);
  status.add("vertical protection level [m]", last.vertical_protection_level_m);
  status.add("protection level alert", last.protection_level_alert);
  status.add("horizontal protection level, fault-free part [m]", last.horizontal_protection_level_fault_free_m);
  status.add("horizontal protection level set by satellites",
             last.protection_level_satellites.empty() ? std::string("none")
                                                      : estimator::satelliteSetName(last.protection_level_satellites));
  status.add("their undetected bias [m]", last.protection_level_satellite_bias_m);
  if (configuration_.estimator.vehicle.any()) {
    status.add("wheel speed used", last.wheel_speed_used);
    status.add("non-holonomic constraint used", last.non_holonomic_used);
    status.add("odometer scale", last.odometer_scale);
    status.add("wheel speed residual [m/s]", last.wheel_speed_residual_m_per_s);
    status.add("lateral velocity at the odometer [m/s]", last.lateral_velocity_m_per_s);
  }
  status.add("IMU-GNSS time offset [s]", last.imu_time_offset_s);
  status.add("IMU-GNSS time offset estimated online", last.imu_time_offset_estimated);
  status.add("IMU-GNSS time offset sigma, start-up acquisition [s]", last.imu_time_offset_std_s);
  status.add("IMU-GNSS time offset acquisition",
             estimator::timeOffsetAcquisitionStateName(last.time_offset_acquisition_state) + ": " + last.time_offset_acquisition);
  status.add("IMU mounting", last.imu_mounting);
  status.add("resets (service, time jumped back)", statistics.resets);
}

void FusionNode::reportNode(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const SolverStatistics s = solver_->statistics();
  status.summary(DiagnosticStatus::OK, "solver thread running");
  const std::size_t queue_drops = s.imu_queue_drops + s.epoch_queue_drops + s.navigation_queue_drops + s.wheel_queue_drops;
  if (queue_drops > 0) {
    status.mergeSummary(DiagnosticStatus::WARN, "solver queues overflowed: " + std::to_string(queue_drops) + " inputs dropped");
  }
  status.add("IMU rate [Hz]", s.imu_rate_hz);
  status.add("IMU usual rate [Hz]", s.imu_usual_rate_hz);
  if (s.imu_usual_rate_hz > 0.0 && (s.imu_rate_hz > 2.0 * s.imu_usual_rate_hz || s.imu_rate_hz < 0.5 * s.imu_usual_rate_hz)) {
    status.mergeSummary(DiagnosticStatus::WARN, "IMU rate " + std::to_string(static_cast<int>(s.imu_rate_hz)) +
                                                    " Hz, usually " + std::to_string(static_cast<int>(s.imu_usual_rate_hz)) +
                                                    " Hz (" + imu_monitor_.topic() + " header.stamp)");
  }
  status.add("IMU dropped: queue full", s.imu_queue_drops);
  status.add("IMU dropped: out of order", s.imu_out_of_order);
  status.add("IMU dropped: duplicate stamp", s.imu_duplicates);
  status.add("IMU dropped: isolated time jump", s.imu_jump_samples_rejected);
  status.add("IMU time jumps re-synchronized forward", s.imu_jumps_forward);
  status.add("IMU time jumps back (resets)", s.imu_jumps_backward);
  status.add("IMU rejected by the estimator", s.imu_rejected_by_estimator);
  status.add("IMU queue high water", s.imu_queue_high_water);
  status.add("epochs dropped: queue full", s.epoch_queue_drops);
  status.add("epochs dropped: late or duplicate", s.epochs_late_or_duplicate - s.epochs_misstamped);
  status.add("epochs dropped: mis-stamped", s.epochs_misstamped);
  status.add("navigation messages dropped: queue full", s.navigation_queue_drops);
  status.add("wheel speed dropped: queue full", s.wheel_queue_drops);
  status.add("wheel speed dropped: out of order or duplicate", s.wheel_out_of_order);
  status.add("epoch-to-odometry latency median", milliseconds(s.epoch_latency.median_s));
  status.add("epoch-to-odometry latency p99", milliseconds(s.epoch_latency.p99_s));
  status.add("epoch-to-odometry latency max", milliseconds(s.epoch_latency.maximum_s));
  status.add("epoch-to-odometry latency samples", s.epoch_latency.count);
  status.add("odometry/imu outputs", s.imu_outputs);
  status.add("odometry/imu thinned (CPU budget)", s.imu_outputs_thinned);
  status.add("odometry/imu latency median", milliseconds(s.imu_output_latency.median_s));
  status.add("odometry/imu latency p99", milliseconds(s.imu_output_latency.p99_s));
  status.add("world frame", parameters_.world_frame);
  status.add("TF", parameters_.publish_tf ? publisher_->tfMode() : std::string("off (publish_tf false)"));
  const std::optional<geodesy::Geodetic> datum = publisher_->datum();
  std::ostringstream datum_text;
  datum_text.precision(9);
  if (datum) {
    datum_text << geodesy::radToDeg(datum->latitude_rad) << " deg, " << geodesy::radToDeg(datum->longitude_rad)
               << " deg, " << datum->height_m << " m";
    datum_text << (configuration_.node.use_datum ? " (node.datum)" : " (first fix)");
  } else {
    datum_text << "not yet (first fix)";
  }
  status.add("map datum", datum_text.str());
  status.add("IMU rotation from", imu_frame_source_);
  status.add("antenna lever arm from", antenna_frame_source_);
}

}  // namespace rfgo::ros_adapter
