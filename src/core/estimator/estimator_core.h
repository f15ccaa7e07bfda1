#pragma once
// Internal: the state behind SlidingWindowEstimator.
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/estimator/heading_gauge_manifold.h"
#include "rfgo/estimator/imu_prediction.h"
#include "rfgo/estimator/initial_alignment.h"
#include "rfgo/estimator/marginalization.h"
#include "rfgo/estimator/position_fix.h"
#include "rfgo/estimator/protection_levels.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/measurement_model.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/imu/imu_buffer.h"
#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/robust/alpha_estimator.h"
#include "rfgo/robust/robust_loss.h"
#include "rfgo/vehicle/wheel_speed.h"
#include "estimator_state_machine.h"
#include "position_fix_motion.h"
#include "window_problem.h"

namespace rfgo::estimator::internal {

class EstimatorCore {
 public:
  explicit EstimatorCore(const EstimatorOptions& options);

  gnss::EphemerisStore& ephemerides() { return ephemerides_; }
  const gnss::EphemerisStore& ephemeridesView() const { return ephemerides_; }
  void addImuSample(const imu::ImuSample& sensor_sample);
  /// A wheel-speed sample (GNSS time); kept for the keyframes' wheel-speed factors (estimator_vehicle.cpp).
  /// False when the buffer rejects it (not after the newest sample, not finite).
  bool addWheelSpeedSample(const vehicle::WheelSpeedSample& sample);
  /// SlidingWindowEstimator::setImuTimeOffsetUncertainty.
  void setImuTimeOffsetUncertainty(double std_s) { imu_time_offset_uncertainty_s_ = std_s; }
  EpochSolution processEpoch(const gnss::ObservationEpoch& epoch);
  /// A missing epoch of the grid: with a vehicle constraint on and vehicle.keyframes_in_outages, a keyframe
  /// without GNSS that the constraints and the IMU place; otherwise (or before alignment) predictAt().
  EpochSolution processMissingEpoch(const gnss::GnssTime& time, double nominal_interval_s);
  /// One position fix (position_fix.h), through the same alignment, tracking and health checks as an
  /// epoch (estimator_position_fix.cpp).
  EpochSolution processPositionFix(const PositionFix& fix);
  /// The state at `time` propagated from the newest keyframe (imu_prediction.h: one propagator, one outage rule).
  EpochSolution predictAt(const gnss::GnssTime& time, double nominal_interval_s, bool epoch_missing) const;
  /// The newest keyframe for a predictor; empty while not tracking.
  std::optional<PredictionSnapshot> predictionSnapshot() const;
  EstimatorState state() const { return status_.state(); }
  const EstimatorOptions& options() const { return options_; }
  std::size_t rejectedImuSamples() const { return imu_buffer_.rejectedSamples(); }

 private:
  EpochSolution align(const gnss::ObservationEpoch& epoch, std::vector<gnss::PreparedMeasurement> prepared,
                      EpochSolution solution);
  /// The alignment step from a fix (a single-point fix of an epoch, or one made of a position fix).
  EpochSolution alignWithFix(const gnss::SppSolution& fix, AlignmentFixKind kind, EpochSolution solution);
  EpochSolution track(const gnss::ObservationEpoch& epoch, std::vector<gnss::PreparedMeasurement> prepared,
                      EpochSolution solution);
  /// Attaches a new keyframe's GNSS factors (IMU samples of the interval, the keyframe, the solution's
  /// reports); returns whether it got a GNSS update (else the epoch counts as an outage).
  using GnssAttachment = std::function<bool(const std::vector<imu::ImuSample>&, Keyframe*, EpochSolution*)>;
  /// Aligns again after an IMU gap at the same input.
  using Realignment = std::function<EpochSolution(EpochSolution)>;
  /// The tracking step shared by epochs and position fixes: a keyframe at `time` predicted with the IMU,
  /// its GNSS factors from `attach`, the solve, the health checks and the marginalization.
  EpochSolution trackKeyframe(const gnss::GnssTime& time, const GnssAttachment& attach, const Realignment& realign,
                              EpochSolution solution);
  /// processPositionFix() before the solution is marked from_position_fix.
  EpochSolution processPositionFixStep(const PositionFix& fix);
  /// The single-point-like fix of a position fix for the alignment: the velocity is zero when the IMU shows
  /// rest, the displacement of the fixes over position_fix.heading_baseline_s when it shows the heading, and
  /// absent otherwise (estimator_position_fix.cpp).
  gnss::SppSolution alignmentFixOf(const PositionFix& fix) const;
  /// The position factor of a position fix on `keyframe`.
  void attachPositionFix(const PositionFix& fix, Keyframe* keyframe) const;
  // The steps of track() (estimator_tracking.cpp).
  /// Whether `samples` cover the interval to the epoch without a gap the estimator may not bridge; the
  /// largest gap in `largest_gap_s` [s].
  bool imuCoversInterval(const std::vector<imu::ImuSample>& samples, double start_s, double end_s,
                         double* largest_gap_s) const;
  /// The next keyframe predicted from `previous` with the IMU, with its IMU, clock and standstill links.
  std::unique_ptr<Keyframe> predictedKeyframe(const Keyframe& previous, const gnss::GnssTime& time,
                                              const std::vector<imu::ImuSample>& samples) const;
  /// The epoch's GNSS factors on `keyframe`; returns the number of signals (or the LC fix) used.
  int attachGnss(const gnss::ObservationEpoch& epoch, const std::vector<imu::ImuSample>& samples,
                 std::vector<gnss::PreparedMeasurement> prepared, Keyframe* keyframe, EpochSolution* solution) const;
  /// Solves the window, and again after the heading fix when the vehicle first moves.
  void solveAndFixHeading(EpochSolution* solution);
  /// Divergence, speed and outage checks of the solved window; re-initializes and returns true when one fails.
  bool reinitializeIfUnhealthy(const EpochSolution& solution, double epoch_s);
  /// The newest keyframe's state and covariance into `solution`, after the marginalization.
  void reportTrackedEpoch(EpochSolution* solution);
  /// Turns the prepared measurements that pass the gate (measurement_gate.h) into factors of `keyframe`;
  /// fills the usage of every signal into `reports`.
  /// `angular_rate_body_rad_per_s`: the gyro reading at the epoch, for the antenna velocity of the lever arm.
  void attachMeasurements(const std::vector<gnss::PreparedMeasurement>& prepared,
                          const Eigen::Vector3d& angular_rate_body_rad_per_s, Keyframe* keyframe,
                          std::vector<SatelliteResidualReport>* reports) const;
  void addInitialPrior(const AlignmentResult& alignment);
  /// While aligning: report the single-point fix itself (flagged gnss_only).
  void fillGnssOnlySolution(const gnss::SppSolution& fix, EpochSolution* solution);
  void solveWindow(EpochSolution* solution);
  // The steps of solveWindow() (estimator_solve.cpp).
  ceres::Solver::Options solverOptions() const;
  /// Builds and solves the window problem once; the covariance after the last pass.
  void solvePass(const ceres::Solver::Options& solver_options, bool last_pass, ceres::Solver::Summary* summary,
                 EpochSolution* solution);
  /// Re-integrates the preintegrations whose bias moved far from their linearization point.
  void repropagateMovedPreintegrations();
  /// Why the solve is not to be trusted (solve_failure_), from its termination.
  void recordTermination(const ceres::Solver::Summary& summary, EpochSolution* solution);
  /// The residual reports of the newest keyframe's signals at the solution.
  void reportNewestResiduals(EpochSolution* solution) const;
  /// The losses, manifold and time-offset block every factor list uses (window_problem.h).
  WindowFactorContext factorContext(double pseudorange_prior_minimum_weight);
  /// With the online time offset: the time-shifted pseudorange and Doppler factors of every used signal of
  /// `keyframe`, at the gyro rate and the acceleration of the samples at `time_s` (estimator_time_offset.cpp).
  void attachTimeShiftedFactors(const std::vector<imu::ImuSample>& samples, double time_s, Keyframe* keyframe) const;
  /// The unwhitened pseudorange residual of a used signal at its keyframe's state [m] (time-shifted with the
  /// online time offset).
  double pseudorangeResidualMetres(const Keyframe& keyframe, const UsedSignal& signal) const;
  /// TDCP factors from the previous keyframe to `keyframe` (carrier_phase.enabled), for the satellites used at
  /// both whose phase is continuous; counts them and the slips into `solution` (estimator_carrier_phase.cpp).
  void attachCarrierPhaseLinks(const Keyframe& previous, Keyframe* keyframe, EpochSolution* solution) const;
  /// The TDCP residuals of the newest keyframe's links at the solution, into their signals' reports.
  void reportNewestCarrierPhases(EpochSolution* solution) const;
  /// Raises the newest keyframe's position covariance to what the window's persistent satellite residuals
  /// leave in a single epoch (covariance.satellite_bias_floor; estimator_covariance_floor.cpp).
  void applySatelliteBiasFloor();
  void marginalizeOldest();
  /// Re-estimates the pseudorange loss from the whitened pseudorange residuals of the whole window
  /// (robust.adaptive; estimator_adaptive_loss.cpp).
  void updateAdaptiveShape();
  /// The whitened pseudorange residuals of every used signal of the window at the current state.
  std::vector<double> windowWhitenedResiduals() const;
  /// Chebrolu et al.: the Barron α at the configured c, from the residuals standardized by their spread.
  void updateTruncatedLikelihoodAlpha(std::vector<double> whitened);
  /// The line-of-sight / outlier mixture, refitted by EM from the previous one; becomes the loss.
  void updateScaleMixture(const std::vector<double>& whitened);
  /// The pseudorange loss in use (name, α, c, mixture share and outlier scale) into a solution.
  void describePseudorangeLoss(EpochSolution* solution) const;
  void reinitialize(StatusReason reason, const std::string& detail);
  void fillSolution(const Keyframe& keyframe, EpochSolution* solution) const;

  EstimatorOptions options_;
  gnss::EphemerisStore ephemerides_;
  robust::RobustLoss pseudorange_loss_;
  robust::RobustLoss doppler_loss_;
  robust::RobustLoss carrier_phase_loss_;
  robust::RobustLoss position_fix_loss_;
  robust::RobustLoss non_holonomic_loss_;
  vehicle::WheelSpeedBuffer wheel_speed_buffer_;  ///< GNSS time
  PositionFixMotion position_fix_motion_;  ///< recent position fixes, for the heading of an alignment without raw epochs
  imu::OrientationManifold orientation_manifold_;
  HeadingGaugeManifold heading_gauge_manifold_;  ///< holds the yaw of a window at rest with the heading unknown
  std::unique_ptr<robust::AlphaEstimator> alpha_estimator_;  ///< only with adaptive truncated_likelihood
  /// adaptive scale_mixture: the last fitted mixture (the next fit starts from it), once there is one.
  std::optional<robust::ScaleMixture> scale_mixture_;
  InitialAlignment alignment_;
  std::optional<geodesy::LocalEnuFrame> frame_;
  Eigen::Vector3d gravity_enu_ = Eigen::Vector3d(0.0, 0.0, -9.80665);

  EstimatorStateMachine status_;
  Window window_;
  std::unique_ptr<MarginalizationPrior> prior_;
  imu::ImuBuffer imu_buffer_;   ///< body frame
  /// Turns every keyframe of the window (and the prior's orientation linearization points) about the
  /// vertical so that the newest body x axis follows the estimated velocity heading (one-time heading fix
  /// of a vehicle aligned at rest; the information of the stop is kept).
  void alignHeadingToVelocity();
  /// Zero-velocity factor and zero-rotation link on a keyframe at a standstill: the IMU shows rest over
  /// the interval and the estimated speed is below static_speed_threshold_m_per_s at both ends.
  void attachStandstillFactors(const std::vector<imu::ImuSample>& samples, const Keyframe& previous,
                               Keyframe* keyframe) const;
  /// The wheel-speed factor (with a sample near the keyframe), the odometer-scale random walk and the
  /// non-holonomic factor of `keyframe`, as vehicle.* asks (estimator_vehicle.cpp).
  void attachVehicleFactors(const std::vector<imu::ImuSample>& samples, const Keyframe& previous,
                            Keyframe* keyframe) const;
  /// The newest keyframe's vehicle constraints at the solution, into `solution`.
  void reportVehicleConstraints(EpochSolution* solution) const;
  /// Reference constellation of the shared receiver clock (ClockModel::kSharedClockWithInterSystemBias),
  /// chosen at alignment; -1 with independent clocks or before alignment.
  int reference_clock_ = -1;
  /// Why the last solve is not to be trusted (no convergence, solver failure, non-finite cost); empty when fine.
  std::string solve_failure_;
  /// The newest keyframe's marginal covariance after the last solve (window_covariance.h).
  /// The online IMU-GNSS time offset correction [s] (a window block), its prior, and whether the prior is
  /// still a factor of the window (until the first marginalization takes it into the prior).
  double time_offset_correction_s_[1] = {0.0};
  double imu_time_offset_uncertainty_s_ = 0.0;  ///< for the new keyframes' IMU factors [s]
  std::unique_ptr<TimeOffsetPriorFactor> time_offset_prior_;
  bool time_offset_prior_in_window_ = true;
  bool newest_covariance_valid_ = false;
  Eigen::Matrix<double, 9, 9> newest_covariance_ = Eigen::Matrix<double, 9, 9>::Zero();
  SatelliteBiasSensitivity newest_satellite_bias_sensitivity_;  ///< of the window solved with the covariance
  double newest_pseudorange_variance_factor_ = std::numeric_limits<double>::quiet_NaN();  ///< NaN: none computed
};

}  // namespace rfgo::estimator::internal
