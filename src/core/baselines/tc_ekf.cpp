// TightlyCoupledEkf: alignment, IMU prediction (state and covariance) and the solution output. The update
// is in tc_ekf_update.cpp.
#include "rfgo/baselines/tc_ekf.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "rfgo/estimator/imu_prediction.h"
#include "rfgo/estimator/keyframe_prediction.h"
#include "rfgo/gnss/spp.h"
#include "rfgo/imu/preintegration.h"
#include "rfgo/imu/imu_factor.h"
#include "rfgo/imu/so3.h"

namespace rfgo::baselines {
namespace {

constexpr int kPosition = 0, kAttitude = 3, kVelocity = 6, kAccelBias = 9, kGyroBias = 12, kClock = 15;
constexpr int kDrift = 15 + gnss::kConstellationCount;
constexpr double kImuBufferSeconds = 30.0;
constexpr double kDifferenceStep = 1e-6;  // central-difference step of the transition Jacobians

estimator::InitializationOptions ekfInitialization(estimator::InitializationOptions options) {
  options.static_alignment = false;  // the EKF has no heading fix of a static start: wait for motion
  return options;
}

}  // namespace

TightlyCoupledEkf::TightlyCoupledEkf(const estimator::EstimatorOptions& options, const EkfOptions& ekf_options)
    : options_(options),
      ekf_options_(ekf_options),
      ephemerides_(options.ephemeris),
      pseudorange_loss_(options.pseudorange_loss),
      doppler_loss_(options.doppler_loss),
      alignment_(ekfInitialization(options.initialization), options.antenna_lever_arm_body_m),
      imu_buffer_(options.imu_to_body_rotation) {}

void TightlyCoupledEkf::addImuSample(const imu::ImuSample& sensor_sample) {
  const std::optional<imu::ImuSample> body = imu_buffer_.add(sensor_sample);
  if (!body) return;
  alignment_.addImuSample(*body);
  const double keep_after = aligned_ ? std::min(state_time_.gpsSeconds() - 1.0, body->time_s - kImuBufferSeconds)
                                     : body->time_s - kImuBufferSeconds;
  imu_buffer_.discardBefore(keep_after);
}

estimator::KeyframeBlocks TightlyCoupledEkf::propagate(const estimator::KeyframeBlocks& state,
                                                       const imu::Preintegration& preintegration,
                                                       const Eigen::Matrix<double, 9, 1>& noise) const {
  // The window's keyframe prediction (keyframe_prediction.h), with the preintegrated deltas perturbed by `noise`.
  imu::Preintegration::Delta delta = preintegration.corrected(imu::ImuBias::fromBlock(state.imu_biases));
  delta.rotation = delta.rotation * imu::quaternionExp(noise.segment<3>(0));
  delta.velocity += noise.segment<3>(3);
  delta.position += noise.segment<3>(6);
  return estimator::predictKeyframe(state, delta, preintegration.deltaTime(), gravity_enu_);
}

Eigen::Matrix<double, kEkfErrorStateSize, 1> TightlyCoupledEkf::difference(const estimator::KeyframeBlocks& a,
                                                                           const estimator::KeyframeBlocks& b) const {
  Eigen::Matrix<double, kEkfErrorStateSize, 1> delta;
  delta.segment<3>(kPosition) = Eigen::Map<const Eigen::Vector3d>(a.position_enu_m) - Eigen::Map<const Eigen::Vector3d>(b.position_enu_m);
  orientation_manifold_.Minus(a.orientation_xyzw, b.orientation_xyzw, delta.data() + kAttitude);
  delta.segment<3>(kVelocity) =
      Eigen::Map<const Eigen::Vector3d>(a.velocity_enu_m_per_s) - Eigen::Map<const Eigen::Vector3d>(b.velocity_enu_m_per_s);
  for (int i = 0; i < 6; ++i) delta(kAccelBias + i) = a.imu_biases[i] - b.imu_biases[i];
  for (int s = 0; s < gnss::kConstellationCount; ++s) delta(kClock + s) = a.clock_bias_m[s] - b.clock_bias_m[s];
  delta(kDrift) = a.clock_drift_m_per_s[0] - b.clock_drift_m_per_s[0];
  return delta;
}

estimator::KeyframeBlocks TightlyCoupledEkf::plus(const estimator::KeyframeBlocks& state,
                                                  const Eigen::Matrix<double, kEkfErrorStateSize, 1>& delta) const {
  estimator::KeyframeBlocks result = state;
  Eigen::Map<Eigen::Vector3d>(result.position_enu_m) += delta.segment<3>(kPosition);
  orientation_manifold_.Plus(state.orientation_xyzw, delta.data() + kAttitude, result.orientation_xyzw);
  Eigen::Map<Eigen::Vector3d>(result.velocity_enu_m_per_s) += delta.segment<3>(kVelocity);
  for (int i = 0; i < 6; ++i) result.imu_biases[i] += delta(kAccelBias + i);
  for (int s = 0; s < gnss::kConstellationCount; ++s) result.clock_bias_m[s] += delta(kClock + s);
  result.clock_drift_m_per_s[0] += delta(kDrift);
  return result;
}

void TightlyCoupledEkf::predictCovariance(const estimator::KeyframeBlocks& state, const imu::Preintegration& preintegration) {
  using ErrorVector = Eigen::Matrix<double, kEkfErrorStateSize, 1>;
  const Eigen::Matrix<double, 9, 1> no_noise = Eigen::Matrix<double, 9, 1>::Zero();
  const estimator::KeyframeBlocks nominal = propagate(state, preintegration, no_noise);
  EkfCovariance transition;
  for (int k = 0; k < kEkfErrorStateSize; ++k) {
    const ErrorVector step = ErrorVector::Unit(k) * kDifferenceStep;
    const ErrorVector forward = difference(propagate(plus(state, step), preintegration, no_noise), nominal);
    const ErrorVector backward = difference(propagate(plus(state, -step), preintegration, no_noise), nominal);
    transition.col(k) = (forward - backward) / (2.0 * kDifferenceStep);
  }
  Eigen::Matrix<double, kEkfErrorStateSize, 9> noise_map;
  for (int k = 0; k < 9; ++k) {
    const Eigen::Matrix<double, 9, 1> step = Eigen::Matrix<double, 9, 1>::Unit(k) * kDifferenceStep;
    const ErrorVector forward = difference(propagate(state, preintegration, step), nominal);
    const ErrorVector backward = difference(propagate(state, preintegration, -step), nominal);
    noise_map.col(k) = (forward - backward) / (2.0 * kDifferenceStep);
  }
  EkfCovariance process = noise_map * preintegration.covariance() * noise_map.transpose();
  const double dt = preintegration.deltaTime();
  const imu::ImuNoiseParameters& noise = options_.imu_noise;
  const double accel_walk = noise.accel_bias_random_walk_m_per_s3_sqrt_hz, gyro_walk = noise.gyro_bias_random_walk_rad_per_s2_sqrt_hz;
  for (int i = 0; i < 3; ++i) {
    process(kAccelBias + i, kAccelBias + i) += accel_walk * accel_walk * dt;
    process(kGyroBias + i, kGyroBias + i) += gyro_walk * gyro_walk * dt;
  }
  // Two-state clock per constellation sharing the drift (clock_factors.h densities).
  const double q_bias = options_.clock.bias_noise_density_m2_per_s, q_drift = options_.clock.drift_noise_density_m2_per_s3;
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    for (int t = 0; t < gnss::kConstellationCount; ++t) process(kClock + s, kClock + t) += q_drift * dt * dt * dt / 3.0;
    process(kClock + s, kClock + s) += q_bias * dt;
    process(kClock + s, kDrift) += q_drift * dt * dt / 2.0;
    process(kDrift, kClock + s) += q_drift * dt * dt / 2.0;
  }
  process(kDrift, kDrift) += q_drift * dt;
  covariance_ = transition * covariance_ * transition.transpose() + process;
  covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();
}

estimator::EpochSolution TightlyCoupledEkf::processEpoch(const gnss::ObservationEpoch& epoch) {
  const auto started = std::chrono::steady_clock::now();
  estimator::EpochSolution solution;
  solution.time = epoch.time;
  solution.satellites_received = static_cast<int>(epoch.satellites.size());
  solution.loss_name = ekf_options_.robust ? "ekf_" + robust::kernelName(pseudorange_loss_.options().type) : "ekf_l2";
  solution.robust_scale = pseudorange_loss_.options().scale;
  solution.robust_alpha = ekf_options_.robust && pseudorange_loss_.options().type == robust::KernelType::kBarron
                              ? pseudorange_loss_.options().alpha
                              : std::numeric_limits<double>::quiet_NaN();
  std::vector<gnss::PreparedMeasurement> prepared = gnss::computeSatellites(epoch, ephemerides_, options_.spp.measurement);
  if (!aligned_) {
    solution = align(epoch, std::move(prepared), std::move(solution));
  } else {
    const double start_s = state_time_.gpsSeconds(), end_s = epoch.time.gpsSeconds();
    const std::vector<imu::ImuSample> samples = imu_buffer_.between(start_s, end_s);
    const double maximum_lag_s = std::min(options_.health.maximum_imu_gap_s, options_.initialization.maximum_imu_lag_s);
    if (!(end_s > start_s)) {
      estimator::describeSolution(estimator::EstimatorState::kRunning, estimator::StatusReason::kEpochNotAfterPrevious,
                                  "", &solution);
      return solution;
    }
    if (!imu::samplesBridgeInterval(samples, start_s, end_s, options_.health.maximum_imu_gap_s, maximum_lag_s)) {
      restartAlignment();
      solution = align(epoch, std::move(prepared), std::move(solution));
    } else {
      predictAndUpdate(epoch, samples, std::move(prepared), &solution);
    }
  }
  solution.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return solution;
}

void TightlyCoupledEkf::restartAlignment() {
  aligned_ = false;
  alignment_.reset();
}

void TightlyCoupledEkf::predictAndUpdate(const gnss::ObservationEpoch& epoch, const std::vector<imu::ImuSample>& samples,
                                         std::vector<gnss::PreparedMeasurement> prepared, estimator::EpochSolution* solution) {
  const double start_s = state_time_.gpsSeconds(), end_s = epoch.time.gpsSeconds();
  const auto preintegration = imu::preintegrateBuffer(samples, start_s, end_s, options_.preintegration, options_.imu_noise,
                                                      imu::ImuBias::fromBlock(state_.imu_biases));
  predictCovariance(state_, *preintegration);
  state_ = propagate(state_, *preintegration, Eigen::Matrix<double, 9, 1>::Zero());
  state_time_ = epoch.time;
  const Eigen::Vector3d antenna_enu = Eigen::Map<const Eigen::Vector3d>(state_.position_enu_m) +
                                      Eigen::Map<const Eigen::Quaterniond>(state_.orientation_xyzw) * options_.antenna_lever_arm_body_m;
  gnss::applyReceiverGeometry(frame_->enuToEcef(antenna_enu), epoch.time, ephemerides_.ionosphere(),
                              options_.spp.measurement, &prepared);
  // The body angular rate at the epoch, for the Doppler factor's lever-arm term.
  update(std::move(prepared), imu::angularRateAt(samples, end_s), solution);
  const double speed = Eigen::Map<const Eigen::Vector3d>(state_.velocity_enu_m_per_s).norm();
  if (!std::isfinite(speed) || speed > options_.health.maximum_speed_m_per_s) {
    restartAlignment();
    solution->valid = false;
    estimator::describeSolution(estimator::EstimatorState::kReinitializing,
                                estimator::StatusReason::kReinitializedStateDiverged, "", solution);
    return;
  }
  estimator::describeSolution(estimator::EstimatorState::kRunning, estimator::StatusReason::kTracking, "", solution);
  fillSolution(solution);
}

estimator::EpochSolution TightlyCoupledEkf::align(const gnss::ObservationEpoch& epoch,
                                                  std::vector<gnss::PreparedMeasurement> prepared,
                                                  estimator::EpochSolution solution) {
  // The window's aligning fix (estimator_core.cpp): plain WLS (+RAIM when asked) unless robust_fix.
  gnss::SppOptions alignment_spp = options_.spp;
  alignment_spp.enable_raim_fde = alignment_spp.enable_raim_fde || options_.initialization.raim_fde;
  if (!options_.initialization.robust_fix) alignment_spp.irls_kernel = gnss::SppRobustKernel::kNone;
  Eigen::Vector3d origin;
  const Eigen::Vector3d* initial = nullptr;
  if (frame_) {
    origin = frame_->originEcef();
    initial = &origin;
  }
  const gnss::SppSolution fix =
      gnss::solveSppFromSatellites(std::move(prepared), epoch.time, ephemerides_.ionosphere(), alignment_spp, initial);
  estimator::StatusReason reason = estimator::StatusReason::kNone;
  std::string detail;
  const std::optional<estimator::AlignmentResult> aligned = alignment_.tryAlign(fix, &frame_, &reason, &detail);
  solution.satellites_used = fix.satellites_used;
  if (!aligned) {
    estimator::describeSolution(estimator::EstimatorState::kAligning, reason, detail, &solution);
    if (fix.valid) {
      if (!frame_) frame_.emplace(fix.position_ecef_m);
      solution.valid = true;
      solution.gnss_only = true;
      solution.position_ecef_m = fix.position_ecef_m;
      solution.position_geodetic = geodesy::ecefToGeodetic(fix.position_ecef_m);
      solution.position_enu_m = frame_->ecefToEnu(fix.position_ecef_m);
      solution.enu_origin = frame_->originGeodetic();
      for (int i = 0; i < 3; ++i) solution.position_std_enu_m(i) = std::sqrt(fix.position_covariance_enu_m2(i, i));
      solution.receiver_clock_bias_m = fix.receiver_clock_m;
    }
    return solution;
  }
  initializeFrom(*aligned, epoch.time);
  estimator::describeSolution(estimator::EstimatorState::kRunning, estimator::StatusReason::kAligned, "", &solution);
  fillSolution(&solution);
  return solution;
}

void TightlyCoupledEkf::initializeFrom(const estimator::AlignmentResult& aligned, const gnss::GnssTime& time) {
  state_ = aligned.blocks;
  state_time_ = time;
  const estimator::InitializationOptions& init = options_.initialization;
  covariance_ = EkfCovariance::Zero();
  for (int i = 0; i < 3; ++i) {
    covariance_(kPosition + i, kPosition + i) = std::pow(aligned.position_std_m(i), 2);
    covariance_(kAttitude + i, kAttitude + i) = std::pow(aligned.attitude_std_rad(i), 2);
    covariance_(kVelocity + i, kVelocity + i) = std::pow(aligned.velocity_std_m_per_s(i), 2);
    covariance_(kAccelBias + i, kAccelBias + i) = std::pow(init.accelerometer_bias_std_m_per_s2, 2);
    covariance_(kGyroBias + i, kGyroBias + i) = std::pow(init.gyro_bias_std_rad_per_s, 2);
  }
  for (int s = 0; s < gnss::kConstellationCount; ++s) covariance_(kClock + s, kClock + s) = std::pow(init.clock_bias_std_m, 2);
  covariance_(kDrift, kDrift) = std::pow(init.clock_drift_std_m_per_s, 2);
  clock_seen_ = aligned.clock_estimated;
  gravity_enu_ = imu::gravityVectorEnu(options_.gravity_m_per_s2 > 0.0 ? options_.gravity_m_per_s2
                                                                        : imu::defaultGravityMagnitude(frame_->originGeodetic()));
  aligned_ = true;
}

void TightlyCoupledEkf::fillSolution(estimator::EpochSolution* solution) const {
  solution->gnss_only = false;
  estimator::fillStateOfKeyframe(state_, *frame_, options_.antenna_lever_arm_body_m, clock_seen_, solution);
  for (int i = 0; i < 3; ++i) solution->position_std_enu_m(i) = std::sqrt(covariance_(kPosition + i, kPosition + i));
  // [p, v, orientation error as an ENU rotation vector] = T * error state (δθ_enu = R δθ_body).
  Eigen::Matrix<double, 9, kEkfErrorStateSize> selection = Eigen::Matrix<double, 9, kEkfErrorStateSize>::Zero();
  selection.block<3, 3>(0, kPosition).setIdentity();
  selection.block<3, 3>(3, kVelocity).setIdentity();
  selection.block<3, 3>(6, kAttitude) = solution->orientation_body_to_enu.toRotationMatrix();
  solution->covariance_position_velocity_orientation = selection * covariance_ * selection.transpose();
  solution->covariance_valid = true;
  solution->window_keyframes = 1;
}

}  // namespace rfgo::baselines
