#pragma once
/// @file tc_ekf.h
/// The tightly coupled error-state EKF baseline of the paper's comparison (rfgo::baselines). It shares
/// everything but the estimator with the sliding window, so that a comparison isolates the estimator:
///   - measurement models: the window's PseudorangeFactor and DopplerFactor (observation_model.h) give the
///     whitened residuals and their Jacobians; the measurement preparation (gnss::computeSatellites +
///     applyReceiverGeometry at the predicted antenna), the variance model, the signal masks, and the
///     measurement gate with its clock warm start, jump handling and gross-error test (measurement_gate.h);
///   - IMU mechanization: the same IMU buffer (imu_buffer.h), preintegration (imu::preintegrateBuffer, the
///     window's scheme and noise) and keyframe prediction (keyframe_prediction.h); the error-state transition and the
///     noise mapping are the Jacobians of that prediction (central differences through the orientation
///     manifold, so the perturbation convention is the window's: right, body frame);
///   - initialization: estimator::InitialAlignment with the same fix (plain WLS unless initialization.robust_fix),
///     the prior sigmas of the window's first keyframe; a vehicle at rest waits for motion (the EKF has no
///     heading fix of a static start).
/// State: p, q, v (ENU, body forward-left-up), accelerometer and gyro biases, one receiver clock bias per
/// constellation and a shared drift. Error state (21): δp, δθ (right, body), δv, δb_a, δb_g, δclock[5], δdrift.
/// Clocks: each constellation's bias random-walks on its own (ClockModelOptions densities), i.e. the
/// independent_per_constellation model; a constellation seen again or a jump resets its clock.
/// Update: information-form iterated EKF (Gauss-Newton on prior + whitened residuals, `iterations` passes).
/// The robust variant re-weights every pseudorange residual by the kernel weight ρ'(r²) of the configured
/// loss at each pass (iteratively reweighted least squares with robust::RobustLoss); the Doppler residuals use
/// the window's Doppler loss in both variants' robust passes.

#include <Eigen/Core>

#include <deque>
#include <memory>
#include <optional>

#include "rfgo/baselines/baseline_options.h"
#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/estimator/initial_alignment.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/imu/imu_buffer.h"
#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/robust/robust_loss.h"

namespace rfgo::baselines {

struct EkfMeasurement;  // a gated measurement with its factors (tc_ekf_update.cpp)

/// Number of error-state components.
constexpr int kEkfErrorStateSize = 15 + gnss::kConstellationCount + 1;
using EkfCovariance = Eigen::Matrix<double, kEkfErrorStateSize, kEkfErrorStateSize>;

class TightlyCoupledEkf {
 public:
  TightlyCoupledEkf(const estimator::EstimatorOptions& options, const EkfOptions& ekf_options);

  void addNavigation(const gnss::NavigationData& navigation) { ephemerides_.add(navigation); }
  /// One IMU sample in the sensor frame, GNSS time (imu_time_offset_s already applied by the caller).
  void addImuSample(const imu::ImuSample& sensor_sample);
  /// Predicts to the epoch and updates with its pseudoranges and Dopplers.
  estimator::EpochSolution processEpoch(const gnss::ObservationEpoch& epoch);

  bool aligned() const { return aligned_; }
  const EkfCovariance& covariance() const { return covariance_; }

 private:
  /// The prediction of the nominal state by `dt` with the preintegration corrected to the state's biases;
  /// with a 9-vector `noise` (δθ, δv, δp of the preintegration) applied to the preintegrated deltas.
  estimator::KeyframeBlocks propagate(const estimator::KeyframeBlocks& state, const imu::Preintegration& preintegration,
                                      const Eigen::Matrix<double, 9, 1>& noise) const;
  /// The error of `a` relative to `b` (a ⊟ b) and its inverse.
  Eigen::Matrix<double, kEkfErrorStateSize, 1> difference(const estimator::KeyframeBlocks& a,
                                                          const estimator::KeyframeBlocks& b) const;
  estimator::KeyframeBlocks plus(const estimator::KeyframeBlocks& state,
                                 const Eigen::Matrix<double, kEkfErrorStateSize, 1>& delta) const;
  /// Covariance prediction over one interval (numerical Jacobians of propagate()).
  void predictCovariance(const estimator::KeyframeBlocks& state, const imu::Preintegration& preintegration);
  estimator::EpochSolution align(const gnss::ObservationEpoch& epoch, std::vector<gnss::PreparedMeasurement> prepared,
                                 estimator::EpochSolution solution);
  /// The state and covariance of the first epoch from the alignment.
  void initializeFrom(const estimator::AlignmentResult& aligned, const gnss::GnssTime& time);
  /// Predicts to the epoch with the IMU and updates with its measurements (aligned, IMU covering the interval).
  void predictAndUpdate(const gnss::ObservationEpoch& epoch, const std::vector<imu::ImuSample>& samples,
                        std::vector<gnss::PreparedMeasurement> prepared, estimator::EpochSolution* solution);
  /// Restarts the alignment (the EKF's re-initialization).
  void restartAlignment();
  /// Update (tc_ekf_update.cpp): the shared measurement gate, then the iterated update.
  void update(std::vector<gnss::PreparedMeasurement> prepared, const Eigen::Vector3d& angular_rate_body_rad_per_s,
              estimator::EpochSolution* solution);
  /// One Gauss-Newton pass of the information-form update; returns the information matrix at the pass.
  EkfCovariance updatePass(const std::vector<EkfMeasurement>& used, const estimator::KeyframeBlocks& predicted,
                           const EkfCovariance& prior_information, std::vector<double>* pseudorange_weights);
  /// The residual reports of the used measurements at the updated state.
  void reportResiduals(const std::vector<EkfMeasurement>& used, estimator::EpochSolution* solution) const;
  void fillSolution(estimator::EpochSolution* solution) const;

  estimator::EstimatorOptions options_;
  EkfOptions ekf_options_;
  gnss::EphemerisStore ephemerides_;
  robust::RobustLoss pseudorange_loss_, doppler_loss_;
  imu::OrientationManifold orientation_manifold_;
  estimator::InitialAlignment alignment_;
  std::optional<geodesy::LocalEnuFrame> frame_;
  Eigen::Vector3d gravity_enu_ = Eigen::Vector3d(0.0, 0.0, -9.80665);
  imu::ImuBuffer imu_buffer_;  ///< body frame
  bool aligned_ = false;
  gnss::GnssTime state_time_;
  estimator::KeyframeBlocks state_;
  EkfCovariance covariance_ = EkfCovariance::Zero();
  std::array<bool, gnss::kConstellationCount> clock_seen_{};  ///< observed at the previous epoch
};

}  // namespace rfgo::baselines
