// EstimatorCore: tracking epochs once aligned (prediction, factors, solve, health, marginalization).
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "estimator_core.h"
#include "loosely_coupled.h"
#include "measurement_conversion.h"
#include "upper_median.h"
#include "window_covariance.h"
#include "rfgo/gnss/observation_model.h"

namespace rfgo::estimator::internal {
EpochSolution EstimatorCore::track(const gnss::ObservationEpoch& epoch, std::vector<gnss::PreparedMeasurement> prepared,
                                   EpochSolution solution) {
  Keyframe& previous = *window_.back();
  const double start_s = previous.time.gpsSeconds();
  const double end_s = epoch.time.gpsSeconds();
  if (!(end_s > start_s)) {
    describeSolution(status_.state(), StatusReason::kEpochNotAfterPrevious, "", &solution);
    return solution;
  }
  const std::vector<imu::ImuSample> samples = samplesBetween(start_s, end_s);
  double largest_gap_s = samples.empty() ? end_s - start_s : 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    largest_gap_s = std::max(largest_gap_s, samples[i].time_s - samples[i - 1].time_s);
  }
  // The IMU data must reach the epoch (a stream that stopped is not a gap to bridge by holding its last sample).
  const double maximum_lag_s = std::min(options_.health.maximum_imu_gap_s, options_.initialization.maximum_imu_lag_s);
  if (samples.size() < 2 || samples.front().time_s > start_s + options_.health.maximum_imu_gap_s ||
      samples.back().time_s < end_s - maximum_lag_s ||
      largest_gap_s > options_.health.maximum_imu_gap_s) {
    reinitialize(StatusReason::kReinitializedImuGap, "of " + std::to_string(largest_gap_s) + " s before the epoch");
    return align(epoch, std::move(prepared), std::move(solution));
  }

  auto keyframe = std::make_unique<Keyframe>();
  keyframe->time = epoch.time;
  keyframe->preintegration = imu::preintegrateBuffer(samples, start_s, end_s, options_.preintegration,
                                                     options_.imu_noise, imu::ImuBias::fromBlock(previous.blocks.imu_biases));
  predict(previous, *keyframe->preintegration, &keyframe->blocks);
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

  const Eigen::Vector3d predicted_ecef = frame_->enuToEcef(Eigen::Map<const Eigen::Vector3d>(keyframe->blocks.position_enu_m));
  gnss::applyReceiverGeometry(predicted_ecef, epoch.time, ephemerides_.ionosphere(), options_.spp.measurement, &prepared);
  attachMeasurements(prepared, angularRateAt(samples, end_s), keyframe.get(), &solution.residuals);
  if (options_.time_offset_estimation.enabled && !options_.loosely_coupled.enabled) {
    attachTimeShiftedFactors(samples, end_s, keyframe.get());
  }
  const int used = options_.loosely_coupled.enabled
                       ? attachLooselyCoupledFactor(prepared, epoch.time, ephemerides_.ionosphere(), predicted_ecef, options_,
                                                    *frame_, keyframe.get())
                       : static_cast<int>(keyframe->signals.size());
  window_.push_back(std::move(keyframe));

  status_.tracked(used >= options_.health.minimum_satellites_for_gnss_update, end_s, dt);
  solveWindow(&solution);
  if (status_.headingUnknown()) {
    const Eigen::Map<const Eigen::Vector3d> velocity(window_.back()->blocks.velocity_enu_m_per_s);
    if (velocity.head<2>().norm() >= options_.initialization.minimum_speed_for_yaw_m_per_s) {
      alignHeadingToVelocity();
      solveWindow(&solution);  // again, with the corrected heading
    } else {
      status_.trackingHeadingUnknown();
    }
  }

  // A solve that did not converge is never reported as RUNNING: DEGRADED with the solver's reason.
  if (!solve_failure_.empty()) status_.solveNotConverged(solve_failure_);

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
  const bool outage_too_long = status_.outageDuration(end_s) > options_.health.maximum_outage_s;
  const bool state_invalid = !std::isfinite(speed) || speed > options_.health.maximum_speed_m_per_s ||
                             !Eigen::Map<const Eigen::Vector3d>(newest.blocks.position_enu_m).allFinite() ||
                             !Eigen::Map<const Eigen::Vector4d>(newest.blocks.orientation_xyzw).allFinite();
  if (divergent_epochs >= options_.health.divergence_epochs || outage_too_long || state_invalid) {
    if (state_invalid) {
      reinitialize(StatusReason::kReinitializedStateDiverged, "speed " + std::to_string(speed) + " m/s");
    } else if (outage_too_long) {
      reinitialize(StatusReason::kReinitializedOutageTooLong, "");
    } else {
      reinitialize(StatusReason::kReinitializedResidualsDiverged,
                   "for " + std::to_string(divergent_epochs) + " epochs");
    }
    status_.report(&solution);
    solution.valid = false;
    return solution;
  }
  if (static_cast<int>(window_.size()) > options_.window_size) marginalizeOldest();
  status_.report(&solution);
  fillSolution(*window_.back(), &solution);
  if (newest_covariance_valid_) {
    solution.covariance_valid = true;
    solution.covariance_position_velocity_orientation = newest_covariance_;
    for (int i = 0; i < 3; ++i) solution.position_std_enu_m(i) = std::sqrt(newest_covariance_(i, i));
  }
  return solution;
}

EpochSolution EstimatorCore::predictAt(const gnss::GnssTime& time, double outage_after_s) const {
  EpochSolution solution;
  solution.time = time;
  if (window_.empty() || !status_.tracking()) {
    describeSolution(status_.state(), StatusReason::kNoStateToPropagate, status_.describe(), &solution);
    return solution;
  }
  const Keyframe& newest = *window_.back();
  const double start_s = newest.time.gpsSeconds(), end_s = time.gpsSeconds();
  const std::vector<imu::ImuSample> samples = samplesBetween(start_s, end_s);
  if (!(end_s > start_s) || samples.size() < 2 || samples.back().time_s < end_s - options_.health.maximum_imu_gap_s) {
    describeSolution(status_.state(), StatusReason::kNoImuForPrediction, "", &solution);
    return solution;
  }
  const auto preintegration = imu::preintegrateBuffer(samples, start_s, end_s, options_.preintegration, options_.imu_noise,
                                                      imu::ImuBias::fromBlock(newest.blocks.imu_biases));
  Keyframe predicted;
  predicted.time = time;
  predict(newest, *preintegration, &predicted.blocks);
  fillSolution(predicted, &solution);
  solution.window_keyframes = static_cast<int>(window_.size());
  solution.window_span_s = end_s - window_.front()->time.gpsSeconds();
  if (end_s - start_s > outage_after_s) {
    describeSolution(EstimatorState::kDegraded, StatusReason::kPredictedThroughOutage,
                     "for " + std::to_string(end_s - start_s) + " s", &solution);
  } else {
    describeSolution(status_.state(), StatusReason::kPredicted, "", &solution);
  }
  return solution;
}

Eigen::Vector3d EstimatorCore::angularRateAt(const std::vector<imu::ImuSample>& samples, double time_s) {
  if (samples.empty()) return Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (samples[i].time_s < time_s) continue;
    const double span = samples[i].time_s - samples[i - 1].time_s;
    const double weight = span > 0.0 ? (time_s - samples[i - 1].time_s) / span : 1.0;
    return (1.0 - weight) * samples[i - 1].angular_rate_rad_per_s + weight * samples[i].angular_rate_rad_per_s;
  }
  return samples.back().angular_rate_rad_per_s;
}

void EstimatorCore::attachMeasurements(const std::vector<gnss::PreparedMeasurement>& prepared,
                                       const Eigen::Vector3d& angular_rate_body_rad_per_s,
                                       Keyframe* keyframe, std::vector<SatelliteResidualReport>* reports) const {
  const Eigen::Vector3d antenna_enu =
      Eigen::Map<const Eigen::Vector3d>(keyframe->blocks.position_enu_m) +
      Eigen::Map<const Eigen::Quaterniond>(keyframe->blocks.orientation_xyzw) * options_.antenna_lever_arm_body_m;
  const Eigen::Vector3d antenna_ecef = frame_->enuToEcef(antenna_enu);
  // Clock warm start per constellation: median of (corrected pseudorange - range - predicted clock).
  std::array<std::vector<double>, gnss::kConstellationCount> clock_innovations;
  std::vector<GnssMeasurement> candidates;
  std::vector<std::size_t> candidate_index;
  for (std::size_t i = 0; i < prepared.size(); ++i) {
    const gnss::PreparedMeasurement& m = prepared[i];
    SatelliteResidualReport report;
    report.satellite = m.satellite;
    report.signal_code = m.signal_code;
    report.elevation_rad = m.elevation_rad;
    report.azimuth_rad = m.azimuth_rad;
    report.cn0_dbhz = m.cn0_dbhz;
    if (!m.usable) {
      report.usage = usageFromRejection(m.rejection);
      report.reason = gnss::measurementRejectionText(m.rejection);
    }
    reports->push_back(report);
    if (!m.usable) continue;
    GnssMeasurement measurement = toGnssMeasurement(m);
    if (!options_.use_doppler) measurement.corrected_range_rate_m_per_s = std::numeric_limits<double>::quiet_NaN();
    const int s = clockIndex(m.satellite.constellation);
    const double range = gnss::modelledRangeM(measurement.satellite_position_ecef_m, antenna_ecef);
    if (!std::isfinite(measurement.corrected_pseudorange_m - range)) {
      // Never into the clock median nor the problem: a non-finite value would poison the whole solve.
      reports->back().usage = SignalUsage::kRejected;
      reports->back().reason = "non-finite pseudorange or satellite position";
      continue;
    }
    clock_innovations[s].push_back(measurement.corrected_pseudorange_m - range - keyframe->blocks.clock_bias_m[s]);
    candidates.push_back(measurement);
    candidate_index.push_back(i);
  }
  std::array<double, gnss::kConstellationCount> clock_step{};
  std::array<bool, gnss::kConstellationCount> continued{};  // tracked before: its clock prediction holds
  std::vector<double> continued_steps;
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    if (clock_innovations[s].empty()) continue;
    clock_step[s] = upperMedian(clock_innovations[s]);
    const auto constellation = static_cast<gnss::Constellation>(s);
    // The window holds the previous keyframe too.
    for (const auto& kept : window_) continued[s] = continued[s] || kept->observes(constellation);
    if (continued[s]) continued_steps.push_back(clock_step[s]);
  }
  const double jump_m = continued_steps.empty() ? 0.0 : upperMedian(continued_steps);
  if (reference_clock_ >= 0 && std::abs(jump_m) > options_.health.clock_jump_threshold_m) {
    // One receiver clock: a jump (u-blox millisecond steps) moves every constellation's bias alike. The
    // reference clock's random walk is cut; the inter-system biases stay linked.
    for (int s = 0; s < gnss::kConstellationCount; ++s) {
      keyframe->blocks.clock_bias_m[s] += jump_m;
      clock_step[s] -= jump_m;
    }
    keyframe->clock_reset[reference_clock_] = true;
  }
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    if (clock_innovations[s].empty()) continue;
    const bool jumped = reference_clock_ < 0 && std::abs(clock_step[s]) > options_.health.clock_jump_threshold_m;
    if (jumped || !continued[s]) {
      keyframe->clock_reset[s] = true;
      keyframe->blocks.clock_bias_m[s] += clock_step[s];
      clock_step[s] = 0.0;
    }
  }
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const GnssMeasurement& measurement = candidates[c];
    const int s = clockIndex(measurement.satellite.constellation);
    const double range = gnss::modelledRangeM(measurement.satellite_position_ecef_m, antenna_ecef);
    const double innovation = measurement.corrected_pseudorange_m - range - keyframe->blocks.clock_bias_m[s];
    const std::size_t report_index = reports->size() - prepared.size() + candidate_index[c];
    SatelliteResidualReport& report = (*reports)[report_index];
    if (std::abs(innovation - clock_step[s]) > options_.health.gross_error_threshold_m) {
      report.usage = SignalUsage::kRejected;
      report.reason = "gross error of " + std::to_string(innovation - clock_step[s]) + " m at the prediction";
      continue;
    }
    UsedSignal signal;
    signal.measurement = measurement;
    signal.clock_index = s;
    signal.report_index = report_index;
    signal.pseudorange_factor = std::make_unique<PseudorangeFactor>(measurement, *frame_, options_.antenna_lever_arm_body_m);
    if (measurement.hasRangeRate()) {
      signal.doppler_factor = std::make_unique<DopplerFactor>(measurement, *frame_, options_.antenna_lever_arm_body_m,
                                                              angular_rate_body_rad_per_s);
    }
    if (signal.pseudorange_factor->leverArmIsZero()) {
      signal.body_origin_pseudorange_factor = std::make_unique<BodyOriginPseudorangeFactor>(signal.pseudorange_factor.get());
      if (signal.doppler_factor) {
        signal.body_origin_doppler_factor = std::make_unique<BodyOriginDopplerFactor>(signal.doppler_factor.get());
      }
    }
    keyframe->signals.push_back(std::move(signal));
  }
}

void EstimatorCore::solveWindow(EpochSolution* solution) {
  solution->satellites_used = 0;
  solution->satellites_downweighted = 0;
  SharedLosses losses = sharedLosses(0.0);
  // At rest with the heading unknown the window's yaw is unobservable: held by a gauge (heading_gauge_manifold.h).
  if (status_.headingUnknown()) losses.heading_gauge = &heading_gauge_manifold_;
  const auto started = std::chrono::steady_clock::now();
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = options_.solver.linear_solver;
  solver_options.sparse_linear_algebra_library_type = options_.solver.sparse_library;
  solver_options.function_tolerance = options_.solver.function_tolerance;
  solver_options.gradient_tolerance = options_.solver.gradient_tolerance;
  solver_options.parameter_tolerance = options_.solver.parameter_tolerance;
  solver_options.initial_trust_region_radius = options_.solver.initial_trust_region_radius;
  solver_options.max_num_iterations = options_.solver.max_iterations;
  solver_options.max_solver_time_in_seconds = options_.solver.max_solver_time_s;
  solver_options.num_threads = options_.solver.threads;
  solver_options.logging_type = ceres::SILENT;
  const int solves = 1 + (options_.adaptive_shape.enabled ? options_.adaptive_shape.resolves : 0);
  ceres::Solver::Summary summary;
  for (int pass = 0; pass < solves; ++pass) {
    const ClockActivity activity = computeClockActivity(window_, prior_.get(), reference_clock_);
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    buildProblem(window_, prior_.get(), activity, losses, &problem);
    ceres::Solve(solver_options, &problem, &summary);
    if (pass + 1 == solves) {
      // The covariance at the solution, from the same problem (before any re-propagation moves the factors).
      newest_covariance_valid_ = false;
      if (options_.covariance.enabled) {
        const auto covariance_started = std::chrono::steady_clock::now();
        releaseHeadingGauge(window_, losses, &problem);
        newest_covariance_valid_ =
            newestKeyframeCovariance(&problem, parameterBlocksInWindowOrder(window_, problem), &window_.back()->blocks,
                                     options_.covariance, &newest_covariance_);
        solution->covariance_time_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - covariance_started).count();
      }
    }
    if (pass == 0 && solution->iterations == 0) solution->initial_cost = summary.initial_cost;
    solution->iterations += static_cast<int>(summary.iterations.size()) - 1;
    // Bias moved far from a preintegration's linearization point: re-integrate its samples.
    for (std::size_t k = 1; k < window_.size(); ++k) {
      const imu::ImuBias bias = imu::ImuBias::fromBlock(window_[k - 1]->blocks.imu_biases);
      if (window_[k]->preintegration && window_[k]->preintegration->needsRepropagation(bias)) {
        window_[k]->preintegration->repropagate(bias);
      }
    }
    if (options_.adaptive_shape.enabled) updateAdaptiveShape();
  }
  solution->final_cost = summary.final_cost;
  solution->converged = summary.termination_type == ceres::CONVERGENCE;
  solve_failure_.clear();
  if (summary.termination_type == ceres::NO_CONVERGENCE) {
    solve_failure_ = "no convergence in " + std::to_string(summary.iterations.size() - 1) + " iterations";
  } else if (summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE) {
    solve_failure_ = "solver failure: " + summary.message;
  } else if (!std::isfinite(summary.final_cost)) {
    solve_failure_ = "non-finite cost";
  }
  // The solve alone: the covariance has its own figure.
  solution->solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() - solution->covariance_time_s;

  // Residuals of the newest keyframe at the solution.
  Keyframe& newest = *window_.back();
  for (const UsedSignal& signal : newest.signals) {
    SatelliteResidualReport& report = solution->residuals.at(signal.report_index);
    const double residual = pseudorangeResidualMetres(newest, signal);
    report.pseudorange_residual_m = residual;
    report.pseudorange_sigma_m = signal.measurement.pseudorange_sigma_m;
    report.whitened_residual = residual / signal.measurement.pseudorange_sigma_m;
    report.robust_weight = robust::relativeWeight(pseudorange_loss_, report.whitened_residual * report.whitened_residual);
    if (signal.doppler_factor) {
      report.doppler_residual_m_per_s = signal.doppler_factor->residualMetresPerSecond(
          newest.blocks.position_enu_m, newest.blocks.orientation_xyzw, newest.blocks.velocity_enu_m_per_s,
          newest.blocks.imu_biases, newest.blocks.clock_drift_m_per_s);
    }
    ++solution->satellites_used;
    if (report.robust_weight < options_.downweight_threshold) ++solution->satellites_downweighted;
  }
  solution->loss_name = robust::kernelName(pseudorange_loss_.options().type);
  solution->robust_scale = pseudorange_loss_.options().scale;
  solution->robust_alpha = pseudorange_loss_.options().type == robust::KernelType::kBarron
                               ? pseudorange_loss_.options().alpha
                               : std::numeric_limits<double>::quiet_NaN();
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
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(correction, Eigen::Vector3d::UnitZ()));
  auto turn_orientation = [&turn](double* orientation_xyzw) {
    Eigen::Map<Eigen::Quaterniond> orientation(orientation_xyzw);
    orientation = (turn * orientation).normalized();
  };
  for (auto& keyframe : window_) turn_orientation(keyframe->blocks.orientation_xyzw);
  // The prior keeps everything the stop measured (position, clocks, biases, tilt): only its orientation
  // linearization points turn with the keyframes. Its right-perturbation residual Log(q_lin^-1 q) is
  // unchanged by turning both, and the yaw it held at rest was the arbitrary one of the alignment.
  if (prior_) {
    LinearizedPrior turned = prior_->prior();
    for (std::size_t b = 0; b < turned.blocks.size(); ++b) {
      if (turned.blocks[b].manifold == &orientation_manifold_) turn_orientation(turned.linearization_points[b].data());
    }
    prior_ = std::make_unique<MarginalizationPrior>(std::move(turned));
  }
  status_.headingAligned("turned by " + std::to_string(geodesy::radToDeg(correction)) + " deg");
}

void EstimatorCore::marginalizeOldest() {
  // Pseudorange factors are linearized with their robust weight at the final estimate of the window; those
  // down-weighted below the floor (outliers as far as the window can tell) are left out of the prior.
  const SharedLosses losses = sharedLosses(options_.marginalization_minimum_robust_weight);
  const ClockActivity activity = computeClockActivity(window_, prior_.get(), reference_clock_);
  const MarginalizationInput input = collectOldestKeyframe(window_, prior_.get(), activity, losses);
  LinearizedPrior linearized = marginalize(input.factors, input.known_blocks, input.removed);
  const double random_walk = options_.time_offset_estimation.random_walk_std_s_per_sqrt_s;
  if (losses.time_offset_s && random_walk > 0.0) {
    const double marginalized_s = std::abs(window_[1]->time - window_[0]->time);
    addScalarRandomWalk(&linearized, losses.time_offset_s, random_walk * random_walk * marginalized_s);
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
}

void EstimatorCore::reinitialize(StatusReason reason, const std::string& detail) {
  window_.clear();
  prior_.reset();
  time_offset_prior_in_window_ = true;  // the prior that held the time offset's information is gone
  alignment_.reset();
  status_.reinitialize(reason, detail);
}

void EstimatorCore::fillSolution(const Keyframe& keyframe, EpochSolution* solution) const {
  solution->valid = true;
  solution->position_enu_m = Eigen::Map<const Eigen::Vector3d>(keyframe.blocks.position_enu_m);
  solution->velocity_enu_m_per_s = Eigen::Map<const Eigen::Vector3d>(keyframe.blocks.velocity_enu_m_per_s);
  solution->orientation_body_to_enu = Eigen::Map<const Eigen::Quaterniond>(keyframe.blocks.orientation_xyzw).normalized();
  solution->accelerometer_bias_m_per_s2 = Eigen::Map<const Eigen::Vector3d>(keyframe.blocks.imu_biases);
  solution->gyro_bias_rad_per_s = Eigen::Map<const Eigen::Vector3d>(keyframe.blocks.imu_biases + 3);
  const ClockActivity activity = computeClockActivity(window_, prior_.get(), reference_clock_);
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    solution->receiver_clock_bias_m[s] =
        activity.active.back()[s] ? keyframe.blocks.clock_bias_m[s] : std::numeric_limits<double>::quiet_NaN();
  }
  solution->receiver_clock_drift_m_per_s = keyframe.blocks.clock_drift_m_per_s[0];
  const Eigen::Vector3d antenna_enu =
      solution->position_enu_m + solution->orientation_body_to_enu * options_.antenna_lever_arm_body_m;
  solution->position_ecef_m = frame_->enuToEcef(antenna_enu);
  solution->position_geodetic = geodesy::ecefToGeodetic(solution->position_ecef_m);
  solution->enu_origin = frame_->originGeodetic();
  solution->window_keyframes = static_cast<int>(window_.size());
  solution->window_span_s = window_.back()->time - window_.front()->time;
  solution->imu_time_offset_estimated = options_.time_offset_estimation.enabled;
  solution->imu_time_offset_s =
      options_.imu_time_offset_s + (options_.time_offset_estimation.enabled ? time_offset_correction_s_[0] : 0.0);
}

}  // namespace rfgo::estimator::internal
