#pragma once
/// @file epoch_solution.h
/// What the estimator returns for every GNSS epoch: the state at the epoch and the solve's status
/// (mirrors FusionStatus.msg / SatelliteResidual.msg).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/protection_levels.h"
#include "rfgo/gnss/gnss_time.h"
#include "rfgo/gnss/satellite_id.h"

namespace rfgo::estimator {

/// The estimator's state machine (values match FusionStatus.msg STATE_*).
enum class EstimatorState : std::uint8_t {
  kWaitingForEphemeris = 0,
  kAligning = 1,
  kRunning = 2,
  kDegraded = 3,
  kReinitializing = 4,
};
std::string estimatorStateName(EstimatorState state);

/// The start-up acquisition of the IMU-GNSS time offset (startup_calibration.h; values match
/// FusionStatus.msg TIME_OFFSET_*).
enum class TimeOffsetAcquisitionState : std::uint8_t {
  kOff = 0,             ///< time_offset_acquisition.enabled false: the configured offset
  kSearching = 1,       ///< recording; the configured offset in use meanwhile
  kApplied = 2,         ///< found and applied (the estimator restarted with it)
  kConfirmed = 3,       ///< found within significance_sigmas of the configured offset: nothing changed
  kKeptConfigured = 4,  ///< no decision (no motion, flat or ambiguous correlation): the configured offset kept
};
std::string timeOffsetAcquisitionStateName(TimeOffsetAcquisitionState state);

/// Why the estimator is in its state: one value per transition or waiting condition of the state machine
/// (estimator_state_machine.h). EpochSolution::state_reason is its text plus the details.
enum class StatusReason : std::uint8_t {
  kNone = 0,
  kWaitingForEphemeris,          ///< fewer than 4 satellites with a usable ephemeris
  kAligningNoFix,                ///< no single-point fix
  kAligningTooFewSatellites,     ///< fewer than initialization.minimum_satellites in the fix
  kAligningPoorFix,              ///< the fix is more uncertain than initialization.maximum_horizontal_std_m
  kAligningNoVelocity,           ///< no Doppler velocity
  kAligningNoImu,                ///< the IMU data do not reach the epoch
  kAligningMeasuringAcceleration,///< a second Doppler velocity is needed to separate gravity
  kAligningWaitingForMotion,     ///< static alignment off and the vehicle slower than the yaw speed
  kAligned,                      ///< aligned at this epoch
  kTracking,                     ///< fused
  kTrackingHeadingUnknown,       ///< fused at rest, the yaw not yet observed
  kHeadingAligned,               ///< the one-time heading fix when the vehicle first moves
  kGnssOutage,                   ///< IMU-only propagation (DEGRADED)
  kEpochNotAfterPrevious,        ///< epoch skipped
  kReinitializedImuGap,          ///< re-initialized: the IMU data do not bridge the interval
  kReinitializedResidualsDiverged,  ///< re-initialized: median whitened residual too large for too long
  kReinitializedStateDiverged,   ///< re-initialized: speed not finite or above health.maximum_speed_m_per_s
  kReinitializedOutageTooLong,   ///< re-initialized: IMU-only bridging longer than health.maximum_outage_s
  kPredicted,                    ///< predict(): IMU propagation from the newest keyframe
  kPredictedThroughOutage,       ///< predict() beyond the outage threshold (DEGRADED)
  kNoStateToPropagate,           ///< predict() before alignment
  kNoImuForPrediction,           ///< predict() without IMU data up to the requested time
  kSolveNotConverged,            ///< the window's solve did not converge (no convergence, failure, non-finite): DEGRADED
  kAlignedFromPositionFix,       ///< aligned at this input, a position fix (position_fix.h), loosely coupled
  kGnssOutageVehicleConstrained, ///< GNSS outage bridged by the IMU with the vehicle constraints (DEGRADED)
};
/// The reason's text, e.g. "GNSS outage: IMU-only propagation".
std::string statusReasonText(StatusReason reason);

/// How a signal entered the solve (values match SatelliteResidual.msg USAGE_*).
enum class SignalUsage : std::uint8_t {
  kUsed = 0, kBelowElevationMask = 1, kBelowCn0Mask = 2, kNoEphemeris = 3, kUnhealthy = 4, kRejected = 5,
};

struct SatelliteResidualReport {
  gnss::SatelliteId satellite;
  std::string signal_code;
  SignalUsage usage = SignalUsage::kUsed;
  std::string reason;                 ///< why not used
  double elevation_rad = 0.0, azimuth_rad = 0.0;
  double cn0_dbhz = std::numeric_limits<double>::quiet_NaN();
  double pseudorange_residual_m = std::numeric_limits<double>::quiet_NaN();
  double pseudorange_sigma_m = std::numeric_limits<double>::quiet_NaN();
  double whitened_residual = std::numeric_limits<double>::quiet_NaN();
  double robust_weight = std::numeric_limits<double>::quiet_NaN();   ///< rho'(s), 1 = full weight
  double doppler_residual_m_per_s = std::numeric_limits<double>::quiet_NaN();
  /// Carrier phase (carrier_phase.enabled): the continuity check against the previous keyframe
  /// (gnss::phaseContinuityName; empty when not checked), and the TDCP factor's residual [m], sigma [m] and
  /// robust weight at the solution (NaN without a factor).
  std::string carrier_phase_continuity;
  double carrier_phase_residual_m = std::numeric_limits<double>::quiet_NaN();
  double carrier_phase_sigma_m = std::numeric_limits<double>::quiet_NaN();
  double carrier_phase_robust_weight = std::numeric_limits<double>::quiet_NaN();
};

struct EpochSolution {
  gnss::GnssTime time;
  bool valid = false;                 ///< a position is available (see gnss_only)
  /// The position is the single-point fix of this epoch, not a fused state (while ALIGNING or
  /// REINITIALIZING); orientation and biases are then not estimated.
  bool gnss_only = false;
  /// From a position fix (position_fix.h, NavSatFix) instead of raw measurements: satellites_used is 0.
  bool from_position_fix = false;
  EstimatorState state = EstimatorState::kWaitingForEphemeris;
  StatusReason status_reason = StatusReason::kNone;
  std::string state_reason;           ///< statusReasonText(status_reason) and the details

  // The state at the epoch (local ENU frame anchored at initialization, body = forward-left-up).
  Eigen::Vector3d position_enu_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_enu_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_body_to_enu = Eigen::Quaterniond::Identity();
  Eigen::Vector3d accelerometer_bias_m_per_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_rad_per_s = Eigen::Vector3d::Zero();
  std::array<double, gnss::kConstellationCount> receiver_clock_bias_m{};  ///< NaN where not estimated
  double receiver_clock_drift_m_per_s = 0.0;
  Eigen::Vector3d position_ecef_m = Eigen::Vector3d::Zero();
  geodesy::Geodetic position_geodetic;
  Eigen::Vector3d position_std_enu_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  geodesy::Geodetic enu_origin;       ///< the anchor of the ENU frame
  /// The marginal covariance of the newest keyframe's state from the window's information, in the order
  /// [position ENU (m), velocity ENU (m/s), orientation error (rad)]; the orientation error is a rotation
  /// vector in the ENU frame (q_true = Exp(error) * q_estimate). Meaningful only when covariance_valid.
  bool covariance_valid = false;
  Eigen::Matrix<double, 9, 9> covariance_position_velocity_orientation =
      Eigen::Matrix<double, 9, 9>::Constant(std::numeric_limits<double>::quiet_NaN());
  /// F >= 1, the window's pseudorange variance factor that scaled the covariance
  /// (covariance.pseudorange_variance_factor): the pseudoranges' residuals are sqrt(F) wider than their variance
  /// model. NaN when none was computed (the option off, no covariance, covariance.uncertainty model or
  /// covariance.algorithm sparse_qr).
  double pseudorange_variance_factor = std::numeric_limits<double>::quiet_NaN();
  /// Horizontal and vertical protection levels [m] at the configured integrity risk (protection_levels.h);
  /// NaN when not computed. protection_level_alert: a level exceeds its configured alert limit.
  double horizontal_protection_level_m = std::numeric_limits<double>::quiet_NaN();
  double vertical_protection_level_m = std::numeric_limits<double>::quiet_NaN();
  bool protection_level_alert = false;
  /// HPL's fault-free part (k_H sigma_major), the satellites whose undetected bias sets the rest and that bias's
  /// size [m] (none when no satellite term was computed: protection_levels.simultaneous_satellite_faults 0,
  /// covariance.uncertainty: model).
  double horizontal_protection_level_fault_free_m = std::numeric_limits<double>::quiet_NaN();
  std::vector<gnss::SatelliteId> protection_level_satellites;
  double protection_level_satellite_bias_m = std::numeric_limits<double>::quiet_NaN();
  /// How biases on the window's satellites move the position and show in the residuals (protection_levels.h);
  /// empty when not computed.
  SatelliteBiasSensitivity satellite_bias_sensitivity;
  /// The IMU-GNSS time offset in use (s): the configured imu.time_offset_s, or its online estimate.
  double imu_time_offset_s = 0.0;
  bool imu_time_offset_estimated = false;  ///< imu_time_offset_s is an online estimate
  /// 1-sigma of the start-up acquisition's offset [s] (NaN when it found none); the acquisition's state and
  /// what it found or why it kept the configured offset; the mounting check's finding (empty when off).
  double imu_time_offset_std_s = std::numeric_limits<double>::quiet_NaN();
  TimeOffsetAcquisitionState time_offset_acquisition_state = TimeOffsetAcquisitionState::kOff;
  std::string time_offset_acquisition;
  std::string imu_mounting;

  // The solve.
  double solve_time_s = 0.0;          ///< wall time of the window's Ceres solve(s), the covariance excluded [s]
  double covariance_time_s = 0.0;     ///< wall time of the covariance computation (included in no other figure) [s]
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  bool converged = false;
  int window_keyframes = 0;
  double window_span_s = 0.0;
  int satellites_received = 0, satellites_used = 0, satellites_downweighted = 0;
  /// Carrier phase (carrier_phase.enabled): TDCP factors to the previous keyframe, and the phase pairs that a
  /// cycle-slip check refused (loss of lock, Doppler, geometry-free, Melbourne-Wuebbena).
  int carrier_phases_used = 0, cycle_slips_detected = 0;
  /// The vehicle constraints on this epoch's keyframe (vehicle.*, vehicle_motion_factors.h): whether the wheel
  /// speed and the non-holonomic constraint were used, the measured speed and its residual at the solution
  /// (true - scale * measured), the lateral velocity at the odometer, and the odometer scale; NaN where not used.
  bool wheel_speed_used = false, non_holonomic_used = false;
  double wheel_speed_m_per_s = std::numeric_limits<double>::quiet_NaN();
  double wheel_speed_residual_m_per_s = std::numeric_limits<double>::quiet_NaN();
  double lateral_velocity_m_per_s = std::numeric_limits<double>::quiet_NaN();
  double odometer_scale = std::numeric_limits<double>::quiet_NaN();
  std::string loss_name;
  double robust_alpha = std::numeric_limits<double>::quiet_NaN();
  double robust_scale = std::numeric_limits<double>::quiet_NaN();  ///< c; scale_mixture: σ_in [whitened units]
  /// Adaptive scale_mixture (robust.adaptive.method): the fitted line-of-sight share w and the outlier
  /// component's standard deviation σ_out [whitened units]; NaN for every other loss.
  double robust_inlier_share = std::numeric_limits<double>::quiet_NaN();
  double robust_outlier_scale = std::numeric_limits<double>::quiet_NaN();
  std::vector<SatelliteResidualReport> residuals;
};

/// Sets the state, status_reason and state_reason ("reason text (detail)") of a solution.
void describeSolution(EstimatorState state, StatusReason reason, const std::string& detail, EpochSolution* solution);

}  // namespace rfgo::estimator
