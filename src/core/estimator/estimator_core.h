#pragma once
// Internal: the state behind SlidingWindowEstimator.
#include <deque>
#include <memory>
#include <optional>

#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/estimator/heading_gauge_manifold.h"
#include "rfgo/estimator/initial_alignment.h"
#include "rfgo/estimator/marginalization.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/measurement_model.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/robust/alpha_estimator.h"
#include "rfgo/robust/robust_loss.h"
#include "estimator_state_machine.h"
#include "window_problem.h"

namespace rfgo::estimator::internal {

class EstimatorCore {
 public:
  explicit EstimatorCore(const EstimatorOptions& options);

  gnss::EphemerisStore& ephemerides() { return ephemerides_; }
  const gnss::EphemerisStore& ephemeridesView() const { return ephemerides_; }
  void addImuSample(const imu::ImuSample& sensor_sample);
  EpochSolution processEpoch(const gnss::ObservationEpoch& epoch);
  EpochSolution predictAt(const gnss::GnssTime& time, double outage_after_s) const;
  EstimatorState state() const { return status_.state(); }
  const EstimatorOptions& options() const { return options_; }
  void setPseudorangeLoss(const robust::RobustKernelOptions& loss) { pseudorange_loss_.setOptions(loss); }
  std::size_t rejectedImuSamples() const { return rejected_imu_samples_; }

 private:
  EpochSolution align(const gnss::ObservationEpoch& epoch, std::vector<gnss::PreparedMeasurement> prepared,
                      EpochSolution solution);
  EpochSolution track(const gnss::ObservationEpoch& epoch, std::vector<gnss::PreparedMeasurement> prepared,
                      EpochSolution solution);
  /// Predicts keyframe j from the last keyframe with the preintegration.
  void predict(const Keyframe& previous, const imu::Preintegration& preintegration, KeyframeBlocks* predicted) const;
  /// Turns the usable prepared measurements into factors of `keyframe` (clock warm start, jump detection,
  /// gross-error gate); fills the usage of every signal into `reports`.
  /// `angular_rate_body_rad_per_s`: the gyro reading at the epoch, for the antenna velocity of the lever arm.
  void attachMeasurements(const std::vector<gnss::PreparedMeasurement>& prepared,
                          const Eigen::Vector3d& angular_rate_body_rad_per_s, Keyframe* keyframe,
                          std::vector<SatelliteResidualReport>* reports) const;
  /// The body angular rate at `time_s`, interpolated between the samples around it [rad/s].
  static Eigen::Vector3d angularRateAt(const std::vector<imu::ImuSample>& samples, double time_s);
  void addInitialPrior(const AlignmentResult& alignment);
  /// While aligning: report the single-point fix itself (flagged gnss_only).
  void fillGnssOnlySolution(const gnss::SppSolution& fix, EpochSolution* solution);
  void solveWindow(EpochSolution* solution);
  /// The losses, manifold and time-offset block every factor list uses (window_problem.h).
  SharedLosses sharedLosses(double pseudorange_prior_minimum_weight);
  /// With the online time offset: the time-shifted pseudorange and Doppler factors of every used signal of
  /// `keyframe`, at the gyro rate and the acceleration of the samples at `time_s` (estimator_time_offset.cpp).
  void attachTimeShiftedFactors(const std::vector<imu::ImuSample>& samples, double time_s, Keyframe* keyframe) const;
  /// The unwhitened pseudorange residual of a used signal at its keyframe's state [m] (time-shifted with the
  /// online time offset).
  double pseudorangeResidualMetres(const Keyframe& keyframe, const UsedSignal& signal) const;
  void marginalizeOldest();
  /// Re-estimates the Barron shape from the whitened pseudorange residuals of the whole window.
  void updateAdaptiveShape();
  void reinitialize(StatusReason reason, const std::string& detail);
  void fillSolution(const Keyframe& keyframe, EpochSolution* solution) const;
  int clockIndex(gnss::Constellation constellation) const;
  std::vector<imu::ImuSample> samplesBetween(double start_s, double end_s) const;

  EstimatorOptions options_;
  gnss::EphemerisStore ephemerides_;
  robust::RobustLoss pseudorange_loss_;
  robust::RobustLoss doppler_loss_;
  imu::OrientationManifold orientation_manifold_;
  HeadingGaugeManifold heading_gauge_manifold_;  ///< holds the yaw of a window at rest with the heading unknown
  std::unique_ptr<robust::AlphaEstimator> alpha_estimator_;  ///< only with adaptive_shape.enabled
  InitialAlignment alignment_;
  std::optional<geodesy::LocalEnuFrame> frame_;
  Eigen::Vector3d gravity_enu_ = Eigen::Vector3d(0.0, 0.0, -9.80665);

  EstimatorStateMachine status_;
  Window window_;
  std::unique_ptr<MarginalizationPrior> prior_;
  std::deque<imu::ImuSample> imu_buffer_;   ///< body frame
  std::size_t rejected_imu_samples_ = 0;
  /// Turns every keyframe of the window (and the prior's orientation linearization points) about the
  /// vertical so that the newest body x axis follows the estimated velocity heading (one-time heading fix
  /// of a vehicle aligned at rest; the information of the stop is kept).
  void alignHeadingToVelocity();
  /// Zero-velocity factor and zero-rotation link on a keyframe at a standstill: the IMU shows rest over
  /// the interval and the estimated speed is below static_speed_threshold_m_per_s at both ends.
  void attachStandstillFactors(const std::vector<imu::ImuSample>& samples, const Keyframe& previous,
                               Keyframe* keyframe) const;
  /// Reference constellation of the shared receiver clock (ClockModel::kSharedClockWithInterSystemBias),
  /// chosen at alignment; -1 with independent clocks or before alignment.
  int reference_clock_ = -1;
  /// Why the last solve is not to be trusted (no convergence, solver failure, non-finite cost); empty when fine.
  std::string solve_failure_;
  /// The newest keyframe's marginal covariance after the last solve (window_covariance.h).
  /// The online IMU-GNSS time offset correction [s] (a window block), its prior, and whether the prior is
  /// still a factor of the window (until the first marginalization takes it into the prior).
  double time_offset_correction_s_[1] = {0.0};
  std::unique_ptr<TimeOffsetPriorFactor> time_offset_prior_;
  bool time_offset_prior_in_window_ = true;
  bool newest_covariance_valid_ = false;
  Eigen::Matrix<double, 9, 9> newest_covariance_ = Eigen::Matrix<double, 9, 9>::Zero();
};

}  // namespace rfgo::estimator::internal
