#pragma once
/// @file estimator_options_schema.h
/// The configuration schema of the estimator: visit() for every options struct of estimator_options.h
/// (see common/options_schema.h for the Visitor members). The GNSS, IMU and robust-loss keys come from the
/// visit() of their modules. The whole file (config/rfgo.yaml) is app::RfgoConfiguration's schema
/// (app/rfgo_configuration_schema.h), which puts these keys beside the `ubx`, `node` and `baselines` sections.
///
/// To add an option: one line in the visit() of its struct, e.g.
///   v.number("maximum_gap_s", o.maximum_gap_s, "longest bridged gap [s]", Range::positive());
/// and the same key with its default in config/rfgo.yaml (`rfgo_config` prints the whole file).

#include <ceres/types.h>

#include "rfgo/common/options_schema.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/gnss/gnss_options_schema.h"
#include "rfgo/imu/imu_options_schema.h"
#include "rfgo/robust/robust_options_schema.h"

namespace rfgo::vehicle {

template <typename Visitor>
void visit(Visitor& v, WheelSpeedLookupOptions& o) {
  using schema::Range;
  v.number("maximum_interpolation_gap_s", o.maximum_interpolation_gap_s,
           "two samples at most this far apart around a keyframe are interpolated [s]", Range::positive());
  v.number("maximum_nearest_distance_s", o.maximum_nearest_distance_s,
           "otherwise the nearest sample, if at most this far from the keyframe [s]", Range::atLeast(0.0));
}

}  // namespace rfgo::vehicle

namespace rfgo::estimator {

inline const schema::Choices<ceres::LinearSolverType>& linearSolverChoices() {
  static const schema::Choices<ceres::LinearSolverType> kChoices{
      {"sparse_normal_cholesky", ceres::SPARSE_NORMAL_CHOLESKY}, {"dense_schur", ceres::DENSE_SCHUR},
      {"sparse_schur", ceres::SPARSE_SCHUR},                     {"dense_qr", ceres::DENSE_QR},
      {"dense_normal_cholesky", ceres::DENSE_NORMAL_CHOLESKY}};
  return kChoices;
}

template <typename Visitor>
void visit(Visitor& v, SolverOptions& o) {
  using schema::Range;
  v.integer("max_iterations", o.max_iterations, "Levenberg-Marquardt iterations per epoch", Range::atLeast(1));
  v.number("max_solver_time_s", o.max_solver_time_s, "wall-time budget of one solve, live [s]", Range::positive());
  v.flag("wall_time_budget_offline", o.wall_time_budget_offline,
         "apply max_solver_time_s in offline replays too (false: iteration limit only, deterministic)");
  v.choice("linear_solver", o.linear_solver, "Ceres linear solver", linearSolverChoices());
  static const schema::Choices<ceres::SparseLinearAlgebraLibraryType> kSparseLibraries{
      {"suite_sparse", ceres::SUITE_SPARSE}, {"eigen_sparse", ceres::EIGEN_SPARSE}, {"cx_sparse", ceres::CX_SPARSE}};
  v.choice("sparse_library", o.sparse_library, "sparse Cholesky of the sparse solvers (CHOLMOD, Eigen's or CXSparse)",
           kSparseLibraries);
  v.number("function_tolerance", o.function_tolerance, "stop when the relative cost decrease is below this",
           Range::positive());
  v.number("gradient_tolerance", o.gradient_tolerance, "stop when the max-norm of the projected gradient is below this",
           Range::positive());
  v.number("parameter_tolerance", o.parameter_tolerance, "stop when the relative step is below this", Range::positive());
  v.number("initial_trust_region_radius", o.initial_trust_region_radius, "Levenberg-Marquardt's first trust-region radius",
           Range::positive());
  v.integer("threads", o.threads, "Ceres threads", Range::atLeast(1));
}

template <typename Visitor>
void visit(Visitor& v, CovarianceOptions& o) {
  using schema::Range;
  static const schema::Choices<CovarianceOptions::Algorithm> kAlgorithms{
      {"normal_equations", CovarianceOptions::Algorithm::kNormalEquations},
      {"sparse_qr", CovarianceOptions::Algorithm::kSparseQr}};
  v.flag("enabled", o.enabled, "marginal covariance of the newest keyframe's position, velocity, orientation after each solve");
  v.choice("algorithm", o.algorithm,
           "normal_equations: LDL^T of the scaled information (fast); sparse_qr: Ceres Covariance (the reference)",
           kAlgorithms);
  static const schema::Choices<CovarianceOptions::Uncertainty> kUncertainties{
      {"model", CovarianceOptions::Uncertainty::kModel},
      {"clustered_sandwich", CovarianceOptions::Uncertainty::kClusteredSandwich}};
  v.choice("uncertainty", o.uncertainty,
           "model: the factors' variances, independent errors; clustered_sandwich: each satellite's residuals over "
           "the window as one possibly correlated cluster, never below the model (normal_equations only)",
           kUncertainties);
  static const schema::Choices<CovarianceOptions::SatelliteBias> kSatelliteBiases{
      {"none", CovarianceOptions::SatelliteBias::kNone},
      {"estimated", CovarianceOptions::SatelliteBias::kEstimated},
      {"fixed", CovarianceOptions::SatelliteBias::kFixed}};
  v.choice("satellite_bias", o.satellite_bias,
           "clustered_sandwich: an error each satellite's pseudoranges share over the window, whose effect on the "
           "solution the residuals cannot show, added to the covariance: none; estimated (its size from the window's "
           "residuals after each solve); fixed (satellite_bias_sigma_ratio)",
           kSatelliteBiases);
  v.number("satellite_bias_sigma_ratio", o.satellite_bias_sigma_ratio,
           "satellite_bias fixed: sigma of the shared error, in sigmas of the pseudorange's variance model",
           Range::atLeast(0.0));
  v.flag("persistent_satellite_errors", o.persistent_satellite_errors,
         "clustered_sandwich: the variance model's persistent part (orbit and clock, code bias, atmosphere models) as "
         "one error per satellite over the window and the marginalized epochs, not as noise that averages out");
  v.flag("correlated_multipath", o.correlated_multipath,
         "clustered_sandwich: the variance model's multipath part (its elevation and C/N0 terms) as one error per "
         "satellite over the window, not as noise that averages out");
  v.number("multipath_correlation_time_s", o.multipath_correlation_time_s,
           "clustered_sandwich, with correlated_multipath: the multipath errors' correlation time [s]; above 0 the "
           "marginalization prior carries them too, faded by exp(-dt / this), so an NLOS delay that outlasts the "
           "window is one error with the epochs the prior holds; 0: the multipath error ends with the window",
           Range::atLeast(0.0));
  v.flag("correlated_downweighting", o.correlated_downweighting,
         "clustered_sandwich: the variance a robust down-weighting adds to a pseudorange beyond what the loss gives a "
         "residual that follows the model (sigma^2 (1/w - 1/w_model), w its robust weight) as part of its satellite's "
         "multipath error over the window, not as noise that averages out");
  v.flag("multipath_street_sides", o.multipath_street_sides,
         "clustered_sandwich, with correlated_multipath: the multipath errors of the satellites on one side of the "
         "vehicle are |sin(azimuth - heading)| of one error of that side (the facade across the street that reflects "
         "them), the rest their own");
  v.flag("pseudorange_variance_factor", o.pseudorange_variance_factor,
         "clustered_sandwich: scale the covariance by the window's pseudorange variance factor, the squared robust scale "
         "(1.4826 x median) of the pseudoranges' studentized residuals, when it is above 1");
  v.flag("satellite_bias_floor", o.satellite_bias_floor,
         "raise the position covariance to what the window's persistent satellite residuals leave in one epoch");
  v.number("minimum_relative_pivot", o.minimum_relative_pivot,
           "normal_equations: smallest pivot of the unit-diagonal information; below it the window is rank deficient",
           Range::between(0.0, 1.0));
}

template <typename Visitor>
void visit(Visitor& v, ProtectionLevelOptions& o) {
  using schema::Range;
  v.flag("enabled", o.enabled, "horizontal and vertical protection levels from the covariance and the window's satellites");
  v.number("integrity_risk", o.integrity_risk, "probability per epoch that the error exceeds a level",
           Range::between(1e-12, 0.5));
  v.number("horizontal_alert_limit_m", o.horizontal_alert_limit_m, "HAL: a larger HPL raises the alert [m]",
           Range::positive());
  v.number("vertical_alert_limit_m", o.vertical_alert_limit_m, "VAL: a larger VPL raises the alert [m]",
           Range::positive());
  v.integer("simultaneous_satellite_faults", o.simultaneous_satellite_faults,
            "satellites biased at once the levels protect against (RAIM-style, from the window's residuals and "
            "geometry): 0 fault-free levels only, 1 every satellite, 2 also every pair",
            Range::between(0, 2));
}

template <typename Visitor>
void visit(Visitor& v, TimeOffsetEstimationOptions& o) {
  using schema::Range;
  v.flag("enabled", o.enabled, "estimate a correction of imu.time_offset_s online, as a state of the window");
  v.number("prior_std_s", o.prior_std_s, "1-sigma prior of the correction around 0 [s]", Range::positive());
  v.number("maximum_abs_s", o.maximum_abs_s, "the correction is bounded to +-this [s]", Range::positive());
  v.number("random_walk_std_s_per_sqrt_s", o.random_walk_std_s_per_sqrt_s,
           "random walk of the correction in the marginalization prior, variance this^2 per second of marginalized "
           "window (0: the prior keeps all its information) [s/sqrt(s)]",
           Range::atLeast(0.0));
}

template <typename Visitor>
void visit(Visitor& v, TimeOffsetAcquisitionOptions& o) {
  using schema::Range;
  v.flag("enabled", o.enabled, "search the IMU-GNSS offset at start-up (IMU rates against GNSS course and acceleration)");
  v.number("search_range_s", o.search_range_s, "corrections of imu.time_offset_s searched: +-this [s]", Range::positive());
  v.number("search_step_s", o.search_step_s, "grid step of the search [s]", Range::positive());
  v.number("interval_s", o.interval_s, "GNSS velocities at least this far apart form one interval [s]", Range::positive());
  v.number("minimum_speed_m_per_s", o.minimum_speed_m_per_s, "course rates only above this horizontal speed [m/s]",
           Range::positive());
  v.number("gravity_half_window_s", o.gravity_half_window_s,
           "the sensor vertical: mean specific force over the steady intervals within +-this [s]", Range::positive());
  v.number("steady_acceleration_m_per_s2", o.steady_acceleration_m_per_s2,
           "steady: GNSS horizontal acceleration below this, also within +-search_range_s [m/s^2]", Range::positive());
  v.number("course_rate_std_floor_rad_per_s", o.course_rate_std_floor_rad_per_s,
           "floor on one interval's course-rate sigma [rad/s]", Range::positive());
  v.number("acceleration_std_floor_m_per_s2", o.acceleration_std_floor_m_per_s2,
           "floor on one interval's acceleration sigma [m/s^2]", Range::positive());
  v.number("side_slip_gradient_std_rad_per_m_per_s2", o.side_slip_gradient_std_rad_per_m_per_s2,
           "prior 1-sigma of the side-slip gradient estimated with the offset; 0: no slip term [rad per m/s^2]",
           Range::nonNegative());
  v.number("term_agreement_sigmas", o.term_agreement_sigmas,
           "the gyro's (course rate) and the accelerometer's (acceleration) corrections alone must agree within this "
           "many sigma, else the configured offset is kept; 0: not checked", Range::nonNegative());
  v.number("evaluation_period_s", o.evaluation_period_s, "the search runs every this much GNSS time [s]", Range::positive());
  v.number("maximum_duration_s", o.maximum_duration_s, "no decision after this: the configured offset is kept [s]",
           Range::positive());
  v.number("acquisition_std_s", o.acquisition_std_s, "a correction is applied once its 1-sigma is below this [s]",
           Range::positive());
  v.number("maximum_std_s", o.maximum_std_s, "... and final once its 1-sigma is below this [s]", Range::positive());
  v.number("minimum_explained_fraction", o.minimum_explained_fraction,
           "fraction of the GNSS signal the best correction must explain (else: flat, configured offset kept)",
           Range::between(0.0, 1.0));
  v.number("ambiguity_sigmas", o.ambiguity_sigmas,
           "every other local minimum must cost this many sigma more than the best (else: ambiguous)", Range::nonNegative());
  v.number("ambiguity_separation_s", o.ambiguity_separation_s, "... among the minima further than this from it [s]",
           Range::positive());
  v.integer("minimum_moving_intervals", o.minimum_moving_intervals, "fewer moving intervals: no motion", Range::atLeast(1));
  v.number("significance_sigmas", o.significance_sigmas,
           "a correction within this many sigma of 0 confirms the configured offset", Range::nonNegative());
  v.number("restart_replay_s", o.restart_replay_s,
           "a restart with a change (offset, mounting) processes the inputs of up to this long before it again, the "
           "change applied (0: the estimator re-aligns at the next epoch) [s]",
           Range::nonNegative());
  v.number("searching_offset_std_s", o.searching_offset_std_s,
           "until the search decides, the IMU factors take the offset in use as wrong by this 1-sigma, or less once a "
           "search has a unique minimum (they give way at onsets of acceleration and turns); 0: not modelled [s]",
           Range::nonNegative());
}

template <typename Visitor>
void visit(Visitor& v, MountingDetectionOptions& o) {
  using schema::Range;
  v.flag("enabled", o.enabled, "check imu_to_body_rpy_deg from the data (gravity and the GNSS acceleration) and report it");
  v.flag("estimate", o.estimate, "apply the rotation found (restart the estimator with it); false: report only");
  v.number("difference_threshold_deg", o.difference_threshold_deg, "a larger difference is a wrong mounting [deg]",
           Range::positive());
  v.number("maximum_unaccelerated_m_per_s2", o.maximum_unaccelerated_m_per_s2,
           "intervals below this GNSS acceleration give the vertical [m/s^2]", Range::positive());
  v.number("minimum_accelerated_m_per_s2", o.minimum_accelerated_m_per_s2,
           "intervals above this GNSS acceleration give the forward axis [m/s^2]", Range::positive());
  v.integer("minimum_unaccelerated_intervals", o.minimum_unaccelerated_intervals, "needed for the vertical",
            Range::atLeast(1));
  v.integer("minimum_accelerated_intervals", o.minimum_accelerated_intervals, "needed for the forward axis",
            Range::atLeast(1));
  v.number("minimum_coherence", o.minimum_coherence, "agreement of the intervals on the forward axis needed",
           Range::between(0.0, 1.0));
}

template <typename Visitor>
void visit(Visitor& v, AdaptiveShapeOptions& o) {
  using schema::Range;
  static const schema::Choices<AdaptiveShapeOptions::Method> kMethods{
      {"truncated_likelihood", AdaptiveShapeOptions::Method::kTruncatedLikelihood},
      {"scale_mixture", AdaptiveShapeOptions::Method::kScaleMixture}};
  v.flag("enabled", o.enabled, "re-estimate the pseudorange loss from the window's residuals after each solve");
  v.choice("method", o.method,
           "truncated_likelihood: Barron alpha at the configured c (Chebrolu et al. 2021); scale_mixture: "
           "line-of-sight / outlier Gaussian mixture fitted by EM, its likelihood is the loss",
           kMethods);
  v.number("alpha_min", o.alpha_min, "truncated_likelihood: lower end of the alpha search range", Range::atMost(2.0));
  v.number("alpha_max", o.alpha_max,
           "truncated_likelihood: upper end of the alpha search range (1: the largest alpha whose loss has a "
           "bounded influence)",
           Range::atMost(2.0));
  v.flag("huber_candidate", o.huber_candidate,
         "truncated_likelihood: the Huber density at c is a candidate beside the alpha range, used when its "
         "truncated likelihood of the window's residuals is higher");
  v.number("maximum_spread", o.maximum_spread,
           "truncated_likelihood: ceiling of the robust spread the residuals are standardized by, in sigmas of "
           "the variance model (0: none)",
           Range::atLeast(0.0));
  v.number("mixture_prior_residuals", o.mixture_prior_residuals,
           "scale_mixture: weight of the previous epoch's mixture, in residuals (0: none)", Range::atLeast(0.0));
  v.number("mixture_minimum_inlier_sigma", o.mixture_minimum_inlier_sigma,
           "scale_mixture: floor of the line-of-sight sigma, in sigmas of the variance model (wins over the ceiling)",
           Range::positive());
  v.number("mixture_maximum_inlier_sigma", o.mixture_maximum_inlier_sigma,
           "scale_mixture: ceiling of the line-of-sight sigma, in sigmas of the variance model (0: none)",
           Range::atLeast(0.0));
  v.number("mixture_minimum_outlier_sigma", o.mixture_minimum_outlier_sigma,
           "scale_mixture: floor of the outlier sigma, in sigmas of the variance model (0: none)", Range::atLeast(0.0));
  v.integer("resolves", o.resolves, "solves per epoch with the new loss (0: from the next epoch)", Range::atLeast(0));
  v.check(o.alpha_min < o.alpha_max, "alpha_min", "must be below alpha_max");
}

template <typename Visitor>
void visit(Visitor& v, InitializationOptions& o) {
  using schema::Range;
  v.integer("minimum_satellites", o.minimum_satellites, "satellites of the SPP fix needed to align", Range::atLeast(4));
  v.number("minimum_speed_for_yaw_m_per_s", o.minimum_speed_for_yaw_m_per_s,
           "yaw from the Doppler velocity heading above this speed [m/s]", Range::nonNegative());
  v.number("maximum_horizontal_std_m", o.maximum_horizontal_std_m, "SPP fixes worse than this are not used [m]",
           Range::positive());
  v.flag("raim_fde", o.raim_fde, "RAIM FDE in the aligning fix");
  v.flag("robust_fix", o.robust_fix, "the aligning fix with gnss.irls_kernel (false: plain WLS)");
  v.number("accelerometer_averaging_s", o.accelerometer_averaging_s, "window for roll/pitch from gravity [s]",
           Range::positive());
  v.number("maximum_imu_lag_s", o.maximum_imu_lag_s,
           "an epoch is fused only if the IMU data reaches it within this [s]", Range::positive());
  v.flag("static_alignment", o.static_alignment, "also align at rest (yaw fixed when the vehicle moves)");
  v.number("static_gyro_threshold_rad_per_s", o.static_gyro_threshold_rad_per_s, "|mean rate| below: not rotating [rad/s]",
           Range::positive());
  v.number("static_accelerometer_std_m_per_s2", o.static_accelerometer_std_m_per_s2,
           "specific-force spread below: not accelerating [m/s^2]", Range::positive());
  v.number("static_speed_threshold_m_per_s", o.static_speed_threshold_m_per_s,
           "estimated speed below which an IMU-at-rest keyframe is standing [m/s]", Range::positive());
  v.number("zero_velocity_std_m_per_s", o.zero_velocity_std_m_per_s, "zero-velocity factor sigma per axis [m/s]",
           Range::positive());
  v.number("zero_rotation_std_rad", o.zero_rotation_std_rad, "zero-rotation link sigma per axis [rad]",
           Range::positive());
  v.number("standstill_pseudorange_correlation_s", o.standstill_pseudorange_correlation_s,
           "pseudorange error correlation time at a standstill: losses scaled by dt / this (0: none) [s]",
           Range::nonNegative());
  v.number("position_std_floor_m", o.position_std_floor_m, "first-keyframe prior sigma, floor [m]", Range::positive());
  v.number("velocity_std_m_per_s", o.velocity_std_m_per_s, "first-keyframe prior sigma [m/s]", Range::positive());
  v.number("roll_pitch_std_rad", o.roll_pitch_std_rad, "first-keyframe prior sigma [rad]", Range::positive());
  v.number("yaw_std_floor_rad", o.yaw_std_floor_rad, "first-keyframe prior sigma, plus sigma_v / speed [rad]",
           Range::positive());
  v.number("accelerometer_bias_std_m_per_s2", o.accelerometer_bias_std_m_per_s2, "first-keyframe prior sigma [m/s^2]",
           Range::positive());
  v.number("gyro_bias_std_rad_per_s", o.gyro_bias_std_rad_per_s, "first-keyframe prior sigma [rad/s]", Range::positive());
  v.number("clock_bias_std_m", o.clock_bias_std_m, "first-keyframe prior sigma [m]", Range::positive());
  v.number("clock_drift_std_m_per_s", o.clock_drift_std_m_per_s, "first-keyframe prior sigma [m/s]", Range::positive());
}

template <typename Visitor>
void visit(Visitor& v, HealthOptions& o) {
  using schema::Range;
  v.integer("minimum_satellites_for_gnss_update", o.minimum_satellites_for_gnss_update,
            "fewer: IMU-only propagation (DEGRADED)", Range::atLeast(1));
  v.number("divergence_median_whitened_residual", o.divergence_median_whitened_residual,
           "re-initialize when the median |whitened residual| exceeds this ...", Range::positive());
  v.integer("divergence_epochs", o.divergence_epochs, "... for this many consecutive epochs", Range::atLeast(1));
  v.number("maximum_speed_m_per_s", o.maximum_speed_m_per_s, "a faster estimate is divergence [m/s]", Range::positive());
  v.number("maximum_imu_gap_s", o.maximum_imu_gap_s, "a larger IMU gap re-initializes [s]", Range::positive());
  v.number("maximum_outage_s", o.maximum_outage_s, "longer IMU-only bridging re-initializes [s]", Range::positive());
  v.number("clock_jump_threshold_m", o.clock_jump_threshold_m,
           "a larger receiver clock step drops the clock random walk for that step [m]", Range::positive());
  v.number("gross_error_threshold_m", o.gross_error_threshold_m, "pseudorange residuals above are rejected [m]",
           Range::positive());
}

template <typename Visitor>
void visit(Visitor& v, ClockModelOptions& o) {
  using schema::Range;
  static const schema::Choices<ClockModel> kModels{
      {"shared_with_inter_system_bias", ClockModel::kSharedClockWithInterSystemBias},
      {"independent_per_constellation", ClockModel::kIndependentPerConstellation}};
  v.choice("model", o.model,
           "shared_with_inter_system_bias (one receiver clock, slow inter-system biases) or independent_per_constellation",
           kModels);
  v.number("bias_noise_density_m2_per_s", o.bias_noise_density_m2_per_s, "q_bias of the two-state clock [m^2/s]",
           Range::positive());
  v.number("drift_noise_density_m2_per_s3", o.drift_noise_density_m2_per_s3, "q_drift [m^2/s^3]", Range::positive());
  v.number("inter_system_bias_noise_density_m2_per_s", o.inter_system_bias_noise_density_m2_per_s,
           "q_isb: random walk of each inter-system bias [m^2/s] (shared model)", Range::positive());
  v.number("minimum_sigma_m", o.minimum_sigma_m, "floor on the bias step sigma [m]", Range::positive());
}

template <typename Visitor>
void visit(Visitor& v, EpochSequencerOptions& o) {
  using schema::Range;
  v.number("imu_lead_s", o.imu_lead_s, "an epoch waits until the IMU has passed its time + this [s]", Range::nonNegative());
  v.number("imu_wait_s", o.imu_wait_s, "... or until it waited this long on the caller's clock (node: wall time) [s]",
           Range::nonNegative());
  v.flag("fill_gnss_gaps", o.fill_gnss_gaps, "IMU-only outputs on the nominal epoch grid across GNSS gaps");
  v.number("nominal_epoch_interval_s", o.nominal_epoch_interval_s,
           "GNSS epoch interval (0: the median spacing of the processed epochs) [s]", Range::nonNegative());
  v.number("imu_reorder_window_s", o.imu_reorder_window_s,
           "IMU samples held this long behind the newest to restore their order (0: none) [s]", Range::nonNegative());
  v.number("imu_jump_threshold_s", o.imu_jump_threshold_s,
           "an IMU stamp this far ahead of or behind the stream is a time jump, held until confirmed [s]",
           Range::positive());
  v.integer("imu_resync_samples", o.imu_resync_samples,
            "consecutive samples confirming a time jump re-synchronize the IMU stream (a jump back resets)",
            Range::atLeast(1));
  v.number("maximum_epoch_imu_mismatch_s", o.maximum_epoch_imu_mismatch_s,
           "an epoch this far from the newest IMU time is rejected as mis-stamped [s]", Range::positive());
}

template <typename Visitor>
void visit(Visitor& v, LooselyCoupledOptions& o) {
  using schema::Range;
  v.flag("enabled", o.enabled, "loosely coupled: SPP position/velocity factors instead of pseudorange/Doppler factors");
  v.number("position_sigma_floor_m", o.position_sigma_floor_m, "floor on the fix's position sigmas [m]", Range::positive());
  v.number("velocity_sigma_floor_m_per_s", o.velocity_sigma_floor_m_per_s, "floor on the fix's velocity sigmas [m/s]",
           Range::positive());
}

template <typename Visitor>
void visit(Visitor& v, CarrierPhaseOptions& o) {
  using schema::Range;
  v.flag("enabled", o.enabled, "time-differenced carrier-phase (TDCP) factors between consecutive keyframes");
  v.number("constant_std_m", o.constant_std_m, "a of sigma_phase^2 = max(a, receiver std)^2 + (b / sin E)^2 [m]",
           Range::positive());
  v.number("elevation_std_m", o.elevation_std_m, "b of the same [m]", Range::atLeast(0.0));
  v.flag("use_receiver_std", o.use_receiver_std, "floor a by the receiver-reported phase standard deviation");
  schema::nested(v, "loss", "robust loss on the whitened TDCP residuals", o.loss);
  schema::nested(v, "cycle_slips", "when two epochs' phases are not continuous", o.cycle_slips);
  v.number("marginalization_minimum_weight", o.marginalization_minimum_robust_weight,
           "TDCP factors whose robust weight at the final estimate is below this are left out of the prior",
           Range::between(0.0, 1.0));
}

template <typename Visitor>
void visit(Visitor& v, PositionFixOptions& o) {
  using schema::Range;
  v.flag("enabled", o.enabled, "fuse position fixes (NavSatFix) when no raw epochs come; false: ignore them");
  v.number("default_horizontal_std_m", o.default_horizontal_std_m,
           "East/North sigma of a fix whose covariance type is unknown [m]", Range::positive());
  v.number("default_vertical_std_m", o.default_vertical_std_m, "Up sigma of such a fix [m]", Range::positive());
  v.number("position_sigma_floor_m", o.position_sigma_floor_m, "floor on every position sigma of a fix [m]",
           Range::positive());
  schema::nested(v, "loss", "robust loss on the squared whitened 3-D fix residual", o.loss);
  v.number("raw_epoch_precedence_s", o.raw_epoch_precedence_s,
           "a fix within this of a raw epoch's time is ignored: raw epochs win [s]", Range::atLeast(0.0));
  v.number("heading_baseline_s", o.heading_baseline_s,
           "alignment while moving: heading from the fixes' displacement over this span [s]", Range::positive());
  v.number("heading_speed_sigmas", o.heading_speed_sigmas,
           "... once its speed exceeds the yaw speed and this many of its sigmas", Range::positive());
}


template <typename Visitor>
void visit(Visitor& v, WheelSpeedOptions& o) {
  using schema::Range;
  v.flag("enabled", o.enabled, "a forward-speed factor per keyframe from the wheel odometry, with an odometer-scale state");
  v.number("speed_std_m_per_s", o.speed_std_m_per_s, "1-sigma of the measured forward speed [m/s]", Range::positive());
  v.number("initial_scale_std", o.initial_scale_std, "1-sigma of the odometer scale (true = scale * measured) around 1",
           Range::positive());
  v.number("scale_random_walk_per_sqrt_s", o.scale_random_walk_per_sqrt_s, "random walk of the odometer scale [1/sqrt(s)]",
           Range::positive());
  v.number("time_offset_s", o.time_offset_s, "added to every wheel-speed stamp: GNSS time = stamp + this [s]");
  schema::nested(v, "lookup", "the speed at a keyframe's time", o.lookup);
}

template <typename Visitor>
void visit(Visitor& v, NonHolonomicOptions& o) {
  using schema::Range;
  v.flag("enabled", o.enabled, "no lateral and no vertical velocity at the odometer (a wheeled vehicle)");
  v.number("lateral_std_m_per_s", o.lateral_std_m_per_s, "1-sigma of the lateral velocity driving straight [m/s]",
           Range::positive());
  v.number("side_slip_rad_per_m_per_s2", o.side_slip_rad_per_m_per_s2,
           "in turns, adds speed * this * lateral acceleration (in quadrature) [rad per m/s^2]", Range::atLeast(0.0));
  v.number("vertical_std_m_per_s", o.vertical_std_m_per_s, "1-sigma of the vertical velocity [m/s]", Range::positive());
  schema::nested(v, "loss", "robust loss on the whitened lateral and vertical residuals", o.loss);
}

template <typename Visitor>
void visit(Visitor& v, VehicleOptions& o) {
  schema::nested(v, "wheel_speed", "wheel odometry (forward speed)", o.wheel_speed);
  schema::nested(v, "non_holonomic", "non-holonomic constraint", o.non_holonomic);
  v.numberList("odometer_lever_arm_body_m", o.odometer_lever_arm_body_m.data(), 3,
               "the odometer's reference point (a car: mid rear axle, on the ground) in the body frame [m]");
  v.flag("keyframes_in_outages", o.keyframes_in_outages,
         "with a constraint on: a keyframe at each missing GNSS epoch, so the constraints bridge outages");
}

/// The first keys of the estimator in the file: the window, the robust losses and the GNSS and IMU
/// measurement models (window_size, use_doppler, robust, gnss, imu).
template <typename Visitor>
void visitWindowAndMeasurementKeys(Visitor& v, EstimatorOptions& o) {
  using schema::Range;
  v.integer("window_size", o.window_size, "keyframes in the sliding window (one per GNSS epoch)", Range::between(2, 500));
  v.flag("use_doppler", o.use_doppler, "Doppler (range-rate) factors");
  v.section("robust", "robust losses on the whitened residuals", [&](auto& r) {
    schema::nested(r, "pseudorange", "paper: Barron alpha -0.75, c 1.2", o.pseudorange_loss);
    schema::nested(r, "doppler", "", o.doppler_loss);
    schema::nested(r, "adaptive", "online adaptation of the pseudorange loss", o.adaptive_shape);
    r.number("downweight_threshold", o.downweight_threshold, "robust weight below which a signal counts as down-weighted",
             Range::between(0.0, 1.0));
    r.number("marginalization_minimum_weight", o.marginalization_minimum_robust_weight,
             "pseudoranges whose robust weight at the final estimate is below this are left out of the prior",
             Range::between(0.0, 1.0));
  });
  schema::nested(v, "carrier_phase", "time-differenced carrier phase (TDCP)", o.carrier_phase);
  v.section("gnss", "measurement model, masks, variances, single-point positioning, ephemeris selection", [&](auto& g) {
    visit(g, o.spp);
    g.number("time_offset_s", o.gnss_time_offset_s, "added to every GNSS epoch stamp: GPST = stamp + this [s]");
    schema::nested(g, "ephemeris", "ephemeris selection", o.ephemeris);
  });
  v.section("imu", "", [&](auto& i) {
    i.include("noise_file", o.imu_noise, "IMU noise YAML with the keys of `noise`, relative to this file; `noise` overrides",
              [](const std::string& path) { return imu::loadImuNoiseYaml(path); });
    schema::nested(i, "noise", "continuous-time noise densities, per axis", o.imu_noise);
    schema::nested(i, "preintegration", "", o.preintegration);
    i.rotationRpyDegrees("imu_to_body_rpy_deg", o.imu_to_body_rotation,
                         "IMU axes -> body (forward-left-up): R = Rz(yaw) Ry(pitch) Rx(roll) [deg]");
    i.numberList("antenna_lever_arm_body_m", o.antenna_lever_arm_body_m.data(), 3, "antenna in the body frame [m]");
    i.number("gravity_m_per_s2", o.gravity_m_per_s2, "0: WGS-84 normal gravity at the ENU origin [m/s^2]",
             Range::nonNegative());
    i.number("time_offset_s", o.imu_time_offset_s, "added to every IMU stamp: GNSS time = IMU stamp + this [s]");
    schema::nested(i, "time_offset_estimation", "online IMU-GNSS time offset", o.time_offset_estimation);
    schema::nested(i, "time_offset_acquisition", "IMU-GNSS time offset searched at start-up", o.time_offset_acquisition);
    schema::nested(i, "mounting", "imu_to_body_rpy_deg checked from the data", o.mounting);
  });
}

/// The other keys of the estimator: the clock model, the solver, the covariance, the sequencer, the
/// initialization, the health checks, the loosely coupled variant, position fixes and the vehicle constraints (clock ... vehicle).
template <typename Visitor>
void visitStateAndSolverKeys(Visitor& v, EstimatorOptions& o) {
  schema::nested(v, "clock", "receiver clock random walk", o.clock);
  schema::nested(v, "solver", "", o.solver);
  schema::nested(v, "covariance", "marginal covariance of the newest keyframe", o.covariance);
  schema::nested(v, "protection_levels", "HPL / VPL from the covariance at an integrity risk", o.protection_levels);
  schema::nested(v, "sequencer", "ordering of IMU samples and GNSS epochs, live and offline", o.sequencer);
  schema::nested(v, "initialization", "", o.initialization);
  schema::nested(v, "health", "divergence detection and recovery", o.health);
  schema::nested(v, "loosely_coupled", "LC variant (paper's LC equation), for comparisons", o.loosely_coupled);
  schema::nested(v, "position_fix", "position fixes (NavSatFix) of a receiver without raw data, loosely coupled",
                 o.position_fix);
  schema::nested(v, "vehicle", "wheel speed and non-holonomic constraints of a wheeled vehicle", o.vehicle);
}

/// Every key of the estimator, in the order of the file. The file's top level (app::RfgoConfiguration)
/// visits the two halves itself, with the `ubx` section between them, where config/rfgo.yaml has it.
template <typename Visitor>
void visit(Visitor& v, EstimatorOptions& o) {
  visitWindowAndMeasurementKeys(v, o);
  visitStateAndSolverKeys(v, o);
}

}  // namespace rfgo::estimator
