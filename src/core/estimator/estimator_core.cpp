#include "estimator_core.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "measurement_conversion.h"
#include "upper_median.h"
#include "rfgo/gnss/spp.h"

namespace rfgo::estimator::internal {
namespace {

constexpr double kImuBufferSeconds = 30.0;  // IMU history kept for preintegration and re-alignment

}  // namespace

EstimatorCore::EstimatorCore(const EstimatorOptions& options)
    : options_(options),
      ephemerides_(options.ephemeris),
      pseudorange_loss_(options.pseudorange_loss),
      doppler_loss_(options.doppler_loss),
      carrier_phase_loss_(options.carrier_phase.loss),
      position_fix_loss_(options.position_fix.loss),
      non_holonomic_loss_(options.vehicle.non_holonomic.loss),
      position_fix_motion_(options.position_fix.heading_baseline_s),
      alignment_(options.initialization, options.antenna_lever_arm_body_m),
      imu_buffer_(options.imu_to_body_rotation) {
  if (options_.time_offset_estimation.enabled) {
    time_offset_prior_ = std::make_unique<TimeOffsetPriorFactor>(options_.time_offset_estimation.prior_std_s);
  }
  if (options_.adaptive_shape.enabled &&
      options_.adaptive_shape.method == AdaptiveShapeOptions::Method::kTruncatedLikelihood) {
    robust::AlphaEstimatorOptions alpha_options;
    alpha_options.alpha_min = options_.adaptive_shape.alpha_min;
    alpha_options.alpha_max = options_.adaptive_shape.alpha_max;
    alpha_estimator_ = std::make_unique<robust::AlphaEstimator>(alpha_options);
    if (pseudorange_loss_.options().type != robust::KernelType::kBarron) {
      pseudorange_loss_.setOptions(robust::makeKernelOptions("barron", 2.0, pseudorange_loss_.options().scale));
    }
  }
  // scale_mixture: the configured loss serves until the first fit (estimator_adaptive_loss.cpp).
}

void EstimatorCore::addImuSample(const imu::ImuSample& sensor_sample) {
  const std::optional<imu::ImuSample> body = imu_buffer_.add(sensor_sample);
  if (!body) return;
  alignment_.addImuSample(*body);
  const double keep_after = window_.empty() ? body->time_s - kImuBufferSeconds
                                            : std::min(window_.back()->time.gpsSeconds() - 1.0,
                                                       body->time_s - kImuBufferSeconds);
  imu_buffer_.discardBefore(keep_after);
}

EpochSolution EstimatorCore::processEpoch(const gnss::ObservationEpoch& epoch) {
  EpochSolution solution;
  solution.time = epoch.time;
  solution.satellites_received = static_cast<int>(epoch.satellites.size());
  describePseudorangeLoss(&solution);
  std::vector<gnss::PreparedMeasurement> prepared = gnss::computeSatellites(epoch, ephemerides_, options_.spp.measurement);
  const int with_satellite = static_cast<int>(std::count_if(prepared.begin(), prepared.end(),
                                                            [](const auto& m) { return m.satellite_valid; }));
  if (status_.state() == EstimatorState::kWaitingForEphemeris) {
    if (with_satellite < 4) {
      status_.waitForEphemeris(std::to_string(with_satellite) + " of " + std::to_string(prepared.size()) +
                               " satellites have a usable ephemeris");
      status_.report(&solution);
      return solution;
    }
    status_.ephemerisAvailable();
  }
  if (status_.aligning()) {
    return align(epoch, std::move(prepared), std::move(solution));
  }
  return track(epoch, std::move(prepared), std::move(solution));
}

EpochSolution EstimatorCore::align(const gnss::ObservationEpoch& epoch, std::vector<gnss::PreparedMeasurement> prepared,
                                   EpochSolution solution) {
  const Eigen::Vector3d* initial = nullptr;
  Eigen::Vector3d origin;
  if (frame_) {
    origin = frame_->originEcef();
    initial = &origin;
  }
  // The first fix decides the prior of the whole run: exclude faulty satellites (RAIM FDE) when asked.
  gnss::SppOptions alignment_spp = options_.spp;
  alignment_spp.enable_raim_fde = alignment_spp.enable_raim_fde || options_.initialization.raim_fde;
  // Not the single-point IRLS default unless asked (initialization.robust_fix): with a third of the GPS
  // satellites biased by 40 m (SlidingWindowEstimator.RobustLossResistsBiasedSatellites) the Cauchy IRLS fix
  // converges to the biased mode (21 m off against 12 m for plain WLS) and the Barron tracking then stays
  // there (22.8 m instead of 0.59 m 2D RMS).
  if (!options_.initialization.robust_fix) alignment_spp.irls_kernel = gnss::SppRobustKernel::kNone;
  const gnss::SppSolution fix =
      gnss::solveSppFromSatellites(std::move(prepared), epoch.time, ephemerides_.ionosphere(), alignment_spp, initial);
  return alignWithFix(fix, AlignmentFixKind::kSinglePoint, std::move(solution));
}

EpochSolution EstimatorCore::alignWithFix(const gnss::SppSolution& fix, AlignmentFixKind kind, EpochSolution solution) {
  StatusReason reason = StatusReason::kNone;
  std::string detail;
  const std::optional<AlignmentResult> aligned = alignment_.tryAlign(fix, &frame_, &reason, &detail, kind);
  if (!aligned) {
    status_.notAligned(reason, detail);
    status_.report(&solution);
    if (fix.valid) fillGnssOnlySolution(fix, &solution);
    return solution;
  }
  window_.clear();
  prior_.reset();
  auto keyframe = std::make_unique<Keyframe>();
  keyframe->time = fix.time;
  keyframe->blocks = aligned->blocks;
  if (aligned->at_rest) {
    keyframe->zero_velocity_factor =
        std::make_unique<ZeroVelocityFactor>(options_.initialization.zero_velocity_std_m_per_s);
  }
  window_.push_back(std::move(keyframe));
  addInitialPrior(*aligned);
  gravity_enu_ = imu::gravityVectorEnu(options_.gravity_m_per_s2 > 0.0
                                           ? options_.gravity_m_per_s2
                                           : imu::defaultGravityMagnitude(frame_->originGeodetic()));
  const bool position_fix = kind == AlignmentFixKind::kPositionFix;
  const std::string source = position_fix ? std::string("no satellites counted")
                                          : std::to_string(fix.satellites_used) + " satellites";
  status_.aligned(aligned->heading_unknown,
                  source + (aligned->heading_unknown ? ", at rest: heading unknown until the vehicle moves" : ""),
                  position_fix);
  status_.report(&solution);
  solution.satellites_used = fix.satellites_used;
  fillSolution(*window_.back(), &solution);
  return solution;
}

void EstimatorCore::fillGnssOnlySolution(const gnss::SppSolution& fix, EpochSolution* solution) {
  if (!frame_) frame_.emplace(fix.position_ecef_m);
  solution->valid = true;
  solution->gnss_only = true;
  solution->position_ecef_m = fix.position_ecef_m;
  solution->position_geodetic = geodesy::ecefToGeodetic(fix.position_ecef_m);
  solution->position_enu_m = frame_->ecefToEnu(fix.position_ecef_m);
  solution->enu_origin = frame_->originGeodetic();
  if (fix.velocity_valid) solution->velocity_enu_m_per_s = frame_->rotateEcefToEnu(fix.velocity_ecef_m_per_s);
  for (int i = 0; i < 3; ++i) solution->position_std_enu_m(i) = std::sqrt(fix.position_covariance_enu_m2(i, i));
  solution->receiver_clock_bias_m = fix.receiver_clock_m;
  solution->receiver_clock_drift_m_per_s = fix.clock_drift_m_per_s;
  solution->satellites_used = fix.satellites_used;
}

void EstimatorCore::addInitialPrior(const AlignmentResult& alignment) {
  Keyframe& first = *window_.front();
  LinearizedPrior prior;
  std::vector<double> inverse_sigmas;
  auto add = [&](double* data, int ambient, const ceres::Manifold* manifold, const Eigen::VectorXd& sigmas) {
    prior.blocks.push_back({data, ambient, manifold});
    prior.linearization_points.emplace_back(data, data + ambient);
    for (int i = 0; i < sigmas.size(); ++i) inverse_sigmas.push_back(1.0 / sigmas(i));
  };
  const InitializationOptions& init = options_.initialization;
  add(first.blocks.position_enu_m, 3, nullptr, alignment.position_std_m);
  add(first.blocks.orientation_xyzw, 4, &orientation_manifold_, alignment.attitude_std_rad);
  add(first.blocks.velocity_enu_m_per_s, 3, nullptr, alignment.velocity_std_m_per_s);
  Eigen::VectorXd bias_sigmas(6);
  bias_sigmas << Eigen::Vector3d::Constant(init.accelerometer_bias_std_m_per_s2),
      Eigen::Vector3d::Constant(init.gyro_bias_std_rad_per_s);
  add(first.blocks.imu_biases, 6, nullptr, bias_sigmas);
  add(first.blocks.clock_drift_m_per_s, 1, nullptr, Eigen::VectorXd::Constant(1, init.clock_drift_std_m_per_s));
  if (options_.vehicle.wheel_speed.enabled) {
    first.blocks.odometer_scale[0] = 1.0;
    add(first.blocks.odometer_scale, 1, nullptr, Eigen::VectorXd::Constant(1, options_.vehicle.wheel_speed.initial_scale_std));
  }
  // The receiver clock's reference: the first constellation (in enum order) with a clock in the fix.
  reference_clock_ = -1;
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    const bool estimated = alignment.clock_estimated[s] &&
                           gnss::receiverClockIndex(static_cast<gnss::Constellation>(s), options_.spp.qzss_shares_gps_clock) == s;
    if (!estimated) continue;
    if (reference_clock_ < 0 && options_.clock.model == ClockModel::kSharedClockWithInterSystemBias) reference_clock_ = s;
    add(&first.blocks.clock_bias_m[s], 1, nullptr, Eigen::VectorXd::Constant(1, init.clock_bias_std_m));
  }
  const int size = static_cast<int>(inverse_sigmas.size());
  prior.jacobian = Eigen::Map<Eigen::VectorXd>(inverse_sigmas.data(), size).asDiagonal();
  prior.residual = Eigen::VectorXd::Zero(size);
  prior_ = std::make_unique<MarginalizationPrior>(std::move(prior));
}

}  // namespace rfgo::estimator::internal
