// EstimatorCore: tracking epochs once aligned (prediction, factors, solve, health, marginalization).
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "estimator_core.h"
#include "loosely_coupled.h"
#include "upper_median.h"
#include "rfgo/estimator/keyframe_prediction.h"
#include "rfgo/estimator/measurement_gate.h"
#include "rfgo/estimator/protection_levels.h"
#include "rfgo/common/number_text.h"

namespace rfgo::estimator::internal {
namespace {

/// The heading fix tries the opposite heading when the cost of the window solved with the heading from the
/// velocity exceeds this many times the cost before the fix (see solveAndFixHeading()).
constexpr double kOppositeHeadingCostRatio = 2.0;

/// Turns every keyframe of the window, and the prior's orientation linearization points, by `angle_rad` about
/// the vertical. The prior's right-perturbation residual Log(q_lin^-1 q) is unchanged by turning both; its
/// multipath records' street sides follow the turn (turnSharedErrorsAboutVertical).
void turnWindowAboutVertical(double angle_rad, const ceres::Manifold* orientation_manifold, Window* window,
                             std::unique_ptr<MarginalizationPrior>* prior) {
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()));
  auto turn_orientation = [&turn](double* orientation_xyzw) {
    Eigen::Map<Eigen::Quaterniond> orientation(orientation_xyzw);
    orientation = (turn * orientation).normalized();
  };
  for (auto& keyframe : *window) turn_orientation(keyframe->blocks.orientation_xyzw);
  if (!*prior) return;
  LinearizedPrior turned = (*prior)->prior();
  for (std::size_t b = 0; b < turned.blocks.size(); ++b) {
    if (turned.blocks[b].manifold == orientation_manifold) turn_orientation(turned.linearization_points[b].data());
  }
  turnSharedErrorsAboutVertical(&turned, angle_rad);
  *prior = std::make_unique<MarginalizationPrior>(std::move(turned));
}

// The factors of a signal that passed the gate; with a zero lever arm also the body-origin versions on only
// the blocks they depend on.
UsedSignal makeUsedSignal(const GatedMeasurement& accepted, const geodesy::LocalEnuFrame& frame,
                          const Eigen::Vector3d& lever_arm_body_m, const Eigen::Vector3d& angular_rate_body_rad_per_s) {
  UsedSignal signal;
  signal.measurement = accepted.measurement;
  signal.clock_index = accepted.clock_index;
  signal.report_index = accepted.report_index;
  signal.pseudorange_factor = std::make_unique<PseudorangeFactor>(signal.measurement, frame, lever_arm_body_m);
  if (signal.measurement.hasRangeRate()) {
    signal.doppler_factor =
        std::make_unique<DopplerFactor>(signal.measurement, frame, lever_arm_body_m, angular_rate_body_rad_per_s);
  }
  if (signal.pseudorange_factor->leverArmIsZero()) {
    signal.body_origin_pseudorange_factor = std::make_unique<BodyOriginPseudorangeFactor>(signal.pseudorange_factor.get());
    if (signal.doppler_factor) {
      signal.body_origin_doppler_factor = std::make_unique<BodyOriginDopplerFactor>(signal.doppler_factor.get());
    }
  }
  return signal;
}

}  // namespace
EpochSolution EstimatorCore::track(const gnss::ObservationEpoch& epoch, std::vector<gnss::PreparedMeasurement> prepared,
                                   EpochSolution solution) {
  // The prepared measurements go to the factors or, after an IMU gap, to the new alignment.
  auto attach = [&](const std::vector<imu::ImuSample>& samples, Keyframe* keyframe, EpochSolution* reported) {
    const int used = attachGnss(epoch, samples, std::move(prepared), keyframe, reported);
    attachCarrierPhaseLinks(*window_.back(), keyframe, reported);
    return used >= options_.health.minimum_satellites_for_gnss_update;
  };
  auto realign = [&](EpochSolution unaligned) { return align(epoch, std::move(prepared), std::move(unaligned)); };
  return trackKeyframe(epoch.time, attach, realign, std::move(solution));
}

EpochSolution EstimatorCore::trackKeyframe(const gnss::GnssTime& time, const GnssAttachment& attach,
                                           const Realignment& realign, EpochSolution solution) {
  const Keyframe& previous = *window_.back();
  const double start_s = previous.time.gpsSeconds();
  const double end_s = time.gpsSeconds();
  if (!(end_s > start_s)) {
    describeSolution(status_.state(), StatusReason::kEpochNotAfterPrevious, "", &solution);
    return solution;
  }
  const std::vector<imu::ImuSample> samples = imu_buffer_.between(start_s, end_s);
  double largest_gap_s = 0.0;
  if (!imuCoversInterval(samples, start_s, end_s, &largest_gap_s)) {
    reinitialize(StatusReason::kReinitializedImuGap, "of " + numberText(largest_gap_s, 3) + " s before the epoch");
    return realign(std::move(solution));
  }
  std::unique_ptr<Keyframe> keyframe = predictedKeyframe(previous, time, samples);
  const bool gnss_update = attach(samples, keyframe.get(), &solution);
  attachVehicleFactors(samples, previous, keyframe.get());
  const bool vehicle_constrained = keyframe->wheel_speed_factor || keyframe->non_holonomic_factor;
  window_.push_back(std::move(keyframe));
  status_.tracked(gnss_update, end_s, end_s - start_s, vehicle_constrained);
  solveAndFixHeading(&solution);
  // A solve that did not converge is never reported as RUNNING: DEGRADED with the solver's reason.
  if (!solve_failure_.empty()) status_.solveNotConverged(solve_failure_);
  if (reinitializeIfUnhealthy(solution, end_s)) {
    status_.report(&solution);
    solution.valid = false;
    return solution;
  }
  reportTrackedEpoch(&solution);
  return solution;
}

bool EstimatorCore::imuCoversInterval(const std::vector<imu::ImuSample>& samples, double start_s, double end_s,
                                      double* largest_gap_s) const {
  // The IMU data must reach the epoch to within maximum_imu_lag_s.
  const double maximum_lag_s = std::min(options_.health.maximum_imu_gap_s, options_.initialization.maximum_imu_lag_s);
  return imu::samplesBridgeInterval(samples, start_s, end_s, options_.health.maximum_imu_gap_s, maximum_lag_s, largest_gap_s);
}

std::unique_ptr<Keyframe> EstimatorCore::predictedKeyframe(const Keyframe& previous, const gnss::GnssTime& time,
                                                           const std::vector<imu::ImuSample>& samples) const {
  const double start_s = previous.time.gpsSeconds(), end_s = time.gpsSeconds();
  auto keyframe = std::make_unique<Keyframe>();
  keyframe->time = time;
  keyframe->preintegration = imu::preintegrateBuffer(samples, start_s, end_s, options_.preintegration,
                                                     options_.imu_noise, imu::ImuBias::fromBlock(previous.blocks.imu_biases));
  if (imu_time_offset_uncertainty_s_ > 0.0) {
    const Eigen::Quaterniond body_to_enu(Eigen::Map<const Eigen::Quaterniond>(previous.blocks.orientation_xyzw));
    keyframe->preintegration->setTimeShiftStd(imu_time_offset_uncertainty_s_, body_to_enu.conjugate() * Eigen::Vector3d::UnitZ());
  }
  keyframe->blocks = predictKeyframe(previous.blocks, *keyframe->preintegration, gravity_enu_);
  keyframe->imu_factor = std::make_unique<imu::ImuFactor>(keyframe->preintegration, gravity_enu_);
  const double dt = end_s - start_s;
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    if (reference_clock_ < 0 || s == reference_clock_) {
      keyframe->clock_bias_factors[s] = std::make_unique<ClockBiasRandomWalkFactor>(dt, options_.clock);
    } else {
      keyframe->inter_system_bias_factors[s] = std::make_unique<InterSystemBiasRandomWalkFactor>(dt, options_.clock);
    }
  }
  keyframe->clock_drift_factor = std::make_unique<ClockDriftRandomWalkFactor>(dt, options_.clock);
  attachStandstillFactors(samples, previous, keyframe.get());
  return keyframe;
}

int EstimatorCore::attachGnss(const gnss::ObservationEpoch& epoch, const std::vector<imu::ImuSample>& samples,
                              std::vector<gnss::PreparedMeasurement> prepared, Keyframe* keyframe,
                              EpochSolution* solution) const {
  const double end_s = epoch.time.gpsSeconds();
  const Eigen::Vector3d predicted_ecef = frame_->enuToEcef(Eigen::Map<const Eigen::Vector3d>(keyframe->blocks.position_enu_m));
  gnss::applyReceiverGeometry(predicted_ecef, epoch.time, ephemerides_.ionosphere(), options_.spp.measurement, &prepared);
  attachMeasurements(prepared, imu::angularRateAt(samples, end_s), keyframe, &solution->residuals);
  if (options_.time_offset_estimation.enabled && !options_.loosely_coupled.enabled) {
    attachTimeShiftedFactors(samples, end_s, keyframe);
  }
  if (!options_.loosely_coupled.enabled) return static_cast<int>(keyframe->signals.size());
  return attachLooselyCoupledFactor(prepared, epoch.time, ephemerides_.ionosphere(), predicted_ecef, options_, *frame_,
                                    keyframe);
}

void EstimatorCore::solveAndFixHeading(EpochSolution* solution) {
  solveWindow(solution);
  if (!status_.headingUnknown()) return;
  const Eigen::Map<const Eigen::Vector3d> velocity(window_.back()->blocks.velocity_enu_m_per_s);
  if (velocity.head<2>().norm() >= options_.initialization.minimum_speed_for_yaw_m_per_s) {
    const double cost_before = solution->final_cost;
    alignHeadingToVelocity();
    solveWindow(solution);  // again, with the corrected heading
    // The heading from the velocity takes the body x axis as forward. With the IMU mounted backwards (or a
    // vehicle that starts in reverse) it is 180 deg off, a saddle the solver does not leave: when the cost
    // jumps, the opposite heading is solved too and the lower cost kept.
    if (!(solution->final_cost > kOppositeHeadingCostRatio * cost_before)) return;
    const double forward_cost = solution->final_cost;
    turnWindowAboutVertical(M_PI, &orientation_manifold_, &window_, &prior_);
    solveWindow(solution);
    if (solution->final_cost < forward_cost) {
      status_.headingAligned("body x axis opposite to it: solve cost " + numberText(solution->final_cost, 1) +
                             ", against " + numberText(forward_cost, 1) + " along it");
      return;
    }
    turnWindowAboutVertical(M_PI, &orientation_manifold_, &window_, &prior_);
    solveWindow(solution);
  } else {
    status_.trackingHeadingUnknown();
  }
}

bool EstimatorCore::reinitializeIfUnhealthy(const EpochSolution& solution, double epoch_s) {
  // Health: divergence by residuals, speed, outage length.
  const Keyframe& newest = *window_.back();
  const double speed = Eigen::Map<const Eigen::Vector3d>(newest.blocks.velocity_enu_m_per_s).norm();
  std::vector<double> whitened;
  for (const SatelliteResidualReport& report : solution.residuals) {
    if (report.usage == SignalUsage::kUsed) whitened.push_back(std::abs(report.whitened_residual));
  }
  const bool residuals_diverged =
      whitened.size() >= 4 && upperMedian(whitened) > options_.health.divergence_median_whitened_residual;
  const int divergent_epochs = status_.recordDivergence(residuals_diverged);
  const bool outage_too_long = status_.outageDuration(epoch_s) > options_.health.maximum_outage_s;
  const bool state_invalid = !std::isfinite(speed) || speed > options_.health.maximum_speed_m_per_s ||
                             !Eigen::Map<const Eigen::Vector3d>(newest.blocks.position_enu_m).allFinite() ||
                             !Eigen::Map<const Eigen::Vector4d>(newest.blocks.orientation_xyzw).allFinite();
  if (state_invalid) {
    reinitialize(StatusReason::kReinitializedStateDiverged, "speed " + numberText(speed, 1) + " m/s");
  } else if (outage_too_long) {
    reinitialize(StatusReason::kReinitializedOutageTooLong, "");
  } else if (divergent_epochs >= options_.health.divergence_epochs) {
    reinitialize(StatusReason::kReinitializedResidualsDiverged, "for " + std::to_string(divergent_epochs) + " epochs");
  } else {
    return false;
  }
  return true;
}

void EstimatorCore::reportTrackedEpoch(EpochSolution* solution) {
  if (static_cast<int>(window_.size()) > options_.window_size) marginalizeOldest();
  status_.report(solution);
  fillSolution(*window_.back(), solution);
  reportVehicleConstraints(solution);
  if (newest_covariance_valid_) {
    solution->covariance_valid = true;
    solution->covariance_position_velocity_orientation = newest_covariance_;
    for (int i = 0; i < 3; ++i) solution->position_std_enu_m(i) = std::sqrt(newest_covariance_(i, i));
    solution->pseudorange_variance_factor = newest_pseudorange_variance_factor_;
    if (options_.protection_levels.enabled) {
      const ProtectionLevels levels =
          computeProtectionLevels(newest_covariance_.topLeftCorner<3, 3>(), options_.protection_levels,
                                  newest_satellite_bias_sensitivity_);
      solution->horizontal_protection_level_m = levels.horizontal_m;
      solution->vertical_protection_level_m = levels.vertical_m;
      solution->protection_level_alert = levels.alert;
      solution->horizontal_protection_level_fault_free_m = levels.horizontal_fault_free_m;
      solution->protection_level_satellites = levels.horizontal_limiting_satellites;
      if (!levels.horizontal_limiting_satellites.empty()) {
        solution->protection_level_satellite_bias_m = levels.horizontal_limiting_bias_m;
      }
      solution->satellite_bias_sensitivity = newest_satellite_bias_sensitivity_;
    }
  }
}

EpochSolution EstimatorCore::predictAt(const gnss::GnssTime& time, double nominal_interval_s, bool epoch_missing) const {
  EpochSolution solution;
  solution.time = time;
  const std::optional<PredictionSnapshot> snapshot = predictionSnapshot();
  if (!snapshot) {
    describeSolution(status_.state(), StatusReason::kNoStateToPropagate, status_.describe(), &solution);
    return solution;
  }
  const double start_s = snapshot->time.gpsSeconds(), end_s = time.gpsSeconds();
  const std::vector<imu::ImuSample> samples = imu_buffer_.between(start_s, end_s);
  if (!(end_s > start_s) || samples.size() < 2 || samples.back().time_s < end_s - options_.health.maximum_imu_gap_s) {
    describeSolution(status_.state(), StatusReason::kNoImuForPrediction, "", &solution);
    return solution;
  }
  const auto preintegration = imu::preintegrateBuffer(samples, start_s, end_s, options_.preintegration, options_.imu_noise,
                                                      imu::ImuBias::fromBlock(snapshot->blocks.imu_biases));
  return predictFromSnapshot(*snapshot, *preintegration, time, nominal_interval_s, epoch_missing);
}

std::optional<PredictionSnapshot> EstimatorCore::predictionSnapshot() const {
  if (window_.empty() || !status_.tracking()) return std::nullopt;
  const Keyframe& newest = *window_.back();
  PredictionSnapshot snapshot;
  snapshot.time = newest.time;
  snapshot.blocks = newest.blocks;
  snapshot.frame = *frame_;
  snapshot.gravity_enu = gravity_enu_;
  snapshot.antenna_lever_arm_body_m = options_.antenna_lever_arm_body_m;
  snapshot.clock_estimated = computeClockActivity(window_, prior_.get(), reference_clock_).active.back();
  snapshot.covariance_valid = newest_covariance_valid_;
  snapshot.covariance = newest_covariance_;
  snapshot.state = status_.state();
  snapshot.window_keyframes = static_cast<int>(window_.size());
  snapshot.window_start = window_.front()->time;
  snapshot.imu_time_offset_estimated = options_.time_offset_estimation.enabled;
  snapshot.imu_time_offset_s =
      options_.imu_time_offset_s + (options_.time_offset_estimation.enabled ? time_offset_correction_s_[0] : 0.0);
  return snapshot;
}

void EstimatorCore::attachMeasurements(const std::vector<gnss::PreparedMeasurement>& prepared,
                                       const Eigen::Vector3d& angular_rate_body_rad_per_s,
                                       Keyframe* keyframe, std::vector<SatelliteResidualReport>* reports) const {
  const Eigen::Vector3d antenna_enu =
      Eigen::Map<const Eigen::Vector3d>(keyframe->blocks.position_enu_m) +
      Eigen::Map<const Eigen::Quaterniond>(keyframe->blocks.orientation_xyzw) * options_.antenna_lever_arm_body_m;
  ClockContinuity continuity;
  continuity.shared_reference = reference_clock_;
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    const auto clock = static_cast<gnss::Constellation>(s);
    // The window holds the previous keyframe too.
    for (const auto& kept : window_) continuity.continued[s] = continuity.continued[s] || kept->observes(clock);
  }
  const MeasurementGateResult gated = gateMeasurements(prepared, frame_->enuToEcef(antenna_enu), continuity,
                                                       measurementGateOptions(options_), &keyframe->blocks.clock_bias_m,
                                                       reports);
  // One receiver clock: a jump cuts the reference clock's random walk; the inter-system biases stay linked.
  if (gated.shared_clock_jumped) keyframe->clock_reset[reference_clock_] = true;
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    if (gated.clock_restarted[s]) keyframe->clock_reset[s] = true;
  }
  for (const GatedMeasurement& accepted : gated.accepted) {
    keyframe->signals.push_back(makeUsedSignal(accepted, *frame_, options_.antenna_lever_arm_body_m,
                                               angular_rate_body_rad_per_s));
  }
}

void EstimatorCore::attachStandstillFactors(const std::vector<imu::ImuSample>& samples, const Keyframe& previous,
                                            Keyframe* keyframe) const {
  const InitializationOptions& init = options_.initialization;
  const double previous_speed = Eigen::Map<const Eigen::Vector3d>(previous.blocks.velocity_enu_m_per_s).norm();
  const double predicted_speed = Eigen::Map<const Eigen::Vector3d>(keyframe->blocks.velocity_enu_m_per_s).norm();
  if (previous_speed >= init.static_speed_threshold_m_per_s || predicted_speed >= init.static_speed_threshold_m_per_s ||
      !imuShowsRest(samples, init)) {
    return;
  }
  keyframe->zero_velocity_factor = std::make_unique<ZeroVelocityFactor>(init.zero_velocity_std_m_per_s);
  keyframe->zero_rotation_factor = std::make_unique<ZeroRotationFactor>(init.zero_rotation_std_rad);
  const double dt = keyframe->time - previous.time;
  if (init.standstill_pseudorange_correlation_s > dt) {
    keyframe->standstill_pseudorange_loss = std::make_unique<ceres::ScaledLoss>(
        &pseudorange_loss_, dt / init.standstill_pseudorange_correlation_s, ceres::DO_NOT_TAKE_OWNERSHIP);
  }
}

void EstimatorCore::alignHeadingToVelocity() {
  Keyframe& newest = *window_.back();
  const Eigen::Map<const Eigen::Vector3d> velocity(newest.blocks.velocity_enu_m_per_s);
  const Eigen::Vector3d forward = Eigen::Map<const Eigen::Quaterniond>(newest.blocks.orientation_xyzw) * Eigen::Vector3d::UnitX();
  const double correction = std::atan2(velocity.y(), velocity.x()) - std::atan2(forward.y(), forward.x());
  // The prior keeps everything the stop measured (position, clocks, biases, tilt): only its orientation
  // linearization points turn with the keyframes; the yaw it held at rest was the arbitrary one of the alignment.
  turnWindowAboutVertical(correction, &orientation_manifold_, &window_, &prior_);
  status_.headingAligned("turned by " + numberText(geodesy::radToDeg(correction), 1) + " deg");
}

void EstimatorCore::marginalizeOldest() {
  // Pseudorange factors are linearized with their robust weight at the final estimate of the window; those
  // down-weighted below the floor (outliers as far as the window can tell) are left out of the prior.
  const WindowFactorContext losses = factorContext(options_.marginalization_minimum_robust_weight);
  const ClockActivity activity = computeClockActivity(window_, prior_.get(), reference_clock_);
  const MarginalizationInput input = collectOldestKeyframe(window_, prior_.get(), activity, losses);
  LinearizedPrior linearized = marginalize(input.factors, input.known_blocks, input.removed);
  const double marginalized_s = std::abs(window_[1]->time - window_[0]->time);
  const double random_walk = options_.time_offset_estimation.random_walk_std_s_per_sqrt_s;
  if (losses.time_offset_s && random_walk > 0.0) {
    addScalarRandomWalk(&linearized, losses.time_offset_s, random_walk * random_walk * marginalized_s);
  }
  // The prior's multipath errors are Gauss-Markov: over the time to the window's new oldest keyframe they keep
  // exp(-dt / tau) of their correlation with the window's.
  if (losses.multipath_in_prior) {
    decayTimeCorrelatedSharedErrors(&linearized,
                                    std::exp(-marginalized_s / options_.covariance.multipath_correlation_time_s));
  }
  prior_ = std::make_unique<MarginalizationPrior>(std::move(linearized));
  if (losses.time_offset_prior) time_offset_prior_in_window_ = false;  // the prior holds its information now
  window_.pop_front();
  Keyframe& oldest = *window_.front();
  oldest.imu_factor.reset();
  oldest.preintegration.reset();
  for (auto& factor : oldest.clock_bias_factors) factor.reset();
  for (auto& factor : oldest.inter_system_bias_factors) factor.reset();
  oldest.clock_drift_factor.reset();
  oldest.zero_rotation_factor.reset();
  oldest.odometer_scale_factor.reset();
  oldest.carrier_phase_links.clear();
}

void EstimatorCore::reinitialize(StatusReason reason, const std::string& detail) {
  window_.clear();
  prior_.reset();
  time_offset_prior_in_window_ = true;  // the prior that held the time offset's information is gone
  alignment_.reset();
  status_.reinitialize(reason, detail);
}

void EstimatorCore::fillSolution(const Keyframe& keyframe, EpochSolution* solution) const {
  const ClockActivity activity = computeClockActivity(window_, prior_.get(), reference_clock_);
  fillStateOfKeyframe(keyframe.blocks, *frame_, options_.antenna_lever_arm_body_m, activity.active.back(), solution);
  solution->window_keyframes = static_cast<int>(window_.size());
  solution->window_span_s = window_.back()->time - window_.front()->time;
  solution->imu_time_offset_estimated = options_.time_offset_estimation.enabled;
  solution->imu_time_offset_s =
      options_.imu_time_offset_s + (options_.time_offset_estimation.enabled ? time_offset_correction_s_[0] : 0.0);
}

}  // namespace rfgo::estimator::internal
