#pragma once
/// @file estimator_options.h
/// Every tunable of the sliding-window estimator, with documented defaults (docs/estimator.md, "How the
/// defaults were chosen", has the measurements behind them). The keys are in estimator_options_schema.h; the
/// configuration loader (app/configuration_loader.h) fills this struct, part of app::RfgoConfiguration, for
/// rfgo_replay, rfgo_node and the other tools.

#include <ceres/types.h>

#include <Eigen/Core>

#include "rfgo/estimator/clock_factors.h"
#include "rfgo/estimator/loosely_coupled_factor.h"
#include "rfgo/estimator/position_fix.h"
#include "rfgo/estimator/protection_levels.h"
#include "rfgo/estimator/vehicle_options.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/spp.h"
#include "rfgo/imu/imu_sample.h"
#include "rfgo/imu/preintegration.h"
#include "rfgo/robust/robust_loss.h"

namespace rfgo::estimator {

/// Ceres solve per epoch.
struct SolverOptions {
  /// Levenberg-Marquardt iterations per epoch. Most epochs converge in 2-4; 20 leaves room for the epochs
  /// where the window must move far (leaving a stop in a canyon).
  int max_iterations = 20;
  double max_solver_time_s = 0.1;           ///< wall-time budget of one solve [s] (live; see below)
  /// Apply max_solver_time_s in offline replays too. Default false: offline the solver stops on
  /// max_iterations only, so that a replay's output does not depend on the machine's load.
  bool wall_time_budget_offline = false;
  /// SPARSE_NORMAL_CHOLESKY by default: see docs/estimator.md for the benchmark
  /// against DENSE_SCHUR at N = 10 and 20.
  ceres::LinearSolverType linear_solver = ceres::SPARSE_NORMAL_CHOLESKY;
  /// The sparse Cholesky of sparse_normal_cholesky / sparse_schur: Eigen's simplicial LDL^T (default),
  /// SuiteSparse (CHOLMOD) or CXSparse. Eigen's is a few per cent faster on the window's small banded systems
  /// with the same positions (docs/estimator.md, "Solve time").
  ceres::SparseLinearAlgebraLibraryType sparse_library = ceres::EIGEN_SPARSE;
  /// Ceres' convergence tolerances (Ceres' defaults): the solve stops when the relative cost decrease is below
  /// function_tolerance, the max-norm of the projected gradient below gradient_tolerance, or the relative step
  /// below parameter_tolerance.
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  /// Levenberg-Marquardt's first trust-region radius of every solve (Ceres' default 1e4). Larger radii take
  /// fewer iterations but can send the non-convex window into another minimum of the robust cost; the cautious
  /// first steps keep it in the basin it is in.
  double initial_trust_region_radius = 1e4;
  int threads = 1;
};

/// The marginal covariance of the newest keyframe (EpochSolution::covariance_position_velocity_orientation).
struct CovarianceOptions {
  /// How the marginal covariance is computed from the window problem (every factor with its robust weight at
  /// the solution, marginalization prior included).
  enum class Algorithm {
    /// The information matrix J^T J of the whole window, Jacobi-scaled, factored by a sparse LDL^T, and solved
    /// for the newest keyframe's 9 columns; rank deficient when a scaled pivot falls below
    /// minimum_relative_pivot. Several times cheaper than sparse_qr, to the same variances (docs/estimator.md).
    kNormalEquations,
    /// Ceres Covariance with SPARSE_QR on the window Jacobian: the reference (a QR never squares the
    /// condition number), slower.
    kSparseQr,
  };
  /// What the covariance assumes of the GNSS errors.
  enum class Uncertainty {
    /// The factors' variance models, independent errors: the inverse of the window's information.
    kModel,
    /// Cluster-robust (sandwich): each satellite's pseudoranges (and its Dopplers, its carrier-phase changes)
    /// across the window are one cluster whose residuals may be correlated; the clusters' empirical
    /// information replaces the model's where it is larger (never below the model's covariance). Accounts for
    /// the NLOS and multipath errors that persist over the window and for the robust down-weighting
    /// (docs/estimator.md, "Covariance"). normal_equations only: sparse_qr gives the model's.
    kClusteredSandwich,
  };
  /// clustered_sandwich: the error each satellite's pseudoranges share over the window (an NLOS delay, a
  /// multipath that changes with the reflection, not with the epoch). The fit cannot see the part of such a bias
  /// that moves the solution; its effect on the newest state, ratio² Σ_c g_c g_cᵀ (g_c: how a bias of one model σ
  /// on all of satellite c's pseudoranges moves the state), is added as a consider covariance, and the clusters'
  /// empirical excess only beyond it.
  enum class SatelliteBias {
    kNone,       ///< no shared-bias term (the sandwich alone)
    /// ratio² estimated from the window after every solve: each satellite's least-squares bias b_c along its rows'
    /// responses s, whose expectation is (1 − h_c)² ratio² + 1/sᵀs under the model (h_c = sᵀ H_cc s / sᵀ s the
    /// share of such a bias the fit absorbs), pooled with the weights sᵀs; at least 0, so a window whose residuals
    /// show no shared bias keeps the sandwich's covariance.
    kEstimated,
    kFixed,      ///< ratio = satellite_bias_sigma_ratio
  };
  /// Compute it after every solve.
  bool enabled = true;
  Uncertainty uncertainty = Uncertainty::kClusteredSandwich;
  SatelliteBias satellite_bias = SatelliteBias::kEstimated;
  /// satellite_bias kFixed: the shared bias's σ as a multiple of the pseudorange's variance-model σ.
  double satellite_bias_sigma_ratio = 0.5;
  /// clustered_sandwich: the variance model's persistent part (broadcast orbit and clock, code bias, the
  /// ionosphere and troposphere models' errors: gnss::pseudorangePersistentVarianceM2) is one error per satellite
  /// over the window, not noise that averages out over its epochs: its effect on the newest state is added as a
  /// consider covariance, Σ_c a_c a_cᵀ − Σ_k p_k² v_k v_kᵀ (a_c = Σ_{k∈c} p_k v_k, p_k the row's response to the
  /// persistent σ, plus the same error's effect through the marginalization prior, which carries it for the
  /// epochs it holds: LinearizedPrior::shared_error_residuals), which turns the normal equations' independent
  /// part into a shared one. false: as independent noise.
  bool persistent_satellite_errors = true;
  /// clustered_sandwich: the variance model's multipath part (its elevation and C/N0 terms:
  /// gnss::pseudorangeMultipathVarianceM2) is one error per satellite over the window, as an NLOS delay or a
  /// multipath that lasts while the reflecting surroundings do (seconds to tens of seconds): Σ_c m_c m_cᵀ −
  /// Σ_k q_k² v_k v_kᵀ is added with m_c = Σ_{k∈c} q_k v_k, q_k the row's response to its multipath σ; past the
  /// window it fades with multipath_correlation_time_s. false: as independent noise.
  bool correlated_multipath = true;
  /// clustered_sandwich, with correlated_multipath: the multipath errors' correlation time [s] beyond the window.
  /// With a positive value they are Gauss-Markov errors that the marginalization prior carries too (each
  /// satellite's own and each street side's, LinearizedPrior::shared_error_residuals), faded by exp(−dt/τ) at each
  /// marginalization: an epoch marginalized dt before the window's start shares exp(−dt/τ) of its multipath error
  /// with the window's, so an NLOS delay that outlasts the window is not counted as news by the epochs the prior
  /// holds. 0: the multipath error ends with the window (the prior holds it as independent noise). The default is
  /// the span of the default window (20 keyframes at 1 Hz), the correlation time the window's term already assumes.
  double multipath_correlation_time_s = 20.0;
  /// clustered_sandwich: what a robust down-weighting adds to a pseudorange's variance beyond what the loss gives a
  /// residual that follows the model, σ²(1/w − 1/w̄)₊ (w = ρ' its robust weight at the solution, w̄ = E[ρ'(z²)] for
  /// z ~ N(0, 1), σ its model σ: the weighted fit treats the measurement as having σ²/w), is the outlier the loss
  /// suspects there, an NLOS delay or a strong multipath, and lasts as long: it is counted as part of the
  /// satellite's multipath error over the window (its row's response to the multipath σ becomes the one to
  /// √(σ_m² + σ²(1/w − 1/w̄)₊)), not as noise that averages out over the window's epochs.
  bool correlated_downweighting = true;
  /// clustered_sandwich, with correlated_multipath: the multipath errors of satellites on one side of the vehicle
  /// are one error of that side, as NLOS delays off the facade across the street are: each pseudorange's multipath
  /// error (with what correlated_downweighting adds) is s_k of its side's shared error and √(1 − s_k²) of its
  /// satellite's own, s_k = |sin(azimuth − heading)| (its keyframe's heading, the body's forward axis), so the
  /// satellites abeam on one side share one error and those along the street none. false: independent satellites.
  bool multipath_street_sides = true;
  /// clustered_sandwich: the model's covariance and the terms sized by the variance model (persistent, multipath,
  /// down-weighting, street sides), and the protection levels' undetected biases, scaled by the window's pseudorange
  /// variance factor F = max(1, s²), s = 1.4826 median_k |z_k| / √(1 − h_k) the robust scale of the pseudoranges'
  /// studentized residuals over the window (z_k the whitened residual without the loss, h_k its leverage in the
  /// window's fit): the a posteriori variance factor, taken robustly. The sandwich and the estimated shared bias,
  /// which read the residuals themselves, are measured against the scaled terms. F says how much wider the
  /// residuals are than their model, whatever the cause; it is 1 for residuals narrower than the model and scatters
  /// just above 1 for residuals that follow it. Reported per epoch (EpochSolution::pseudorange_variance_factor).
  bool pseudorange_variance_factor = true;
  /// Raise the position covariance to the error that the persistent satellite residuals of the window (their
  /// robust-weighted means) leave in a single epoch's solution (estimator_covariance_floor.cpp).
  bool satellite_bias_floor = false;
  Algorithm algorithm = Algorithm::kNormalEquations;
  /// normal_equations: the information is rank deficient (no covariance) when a pivot of the Jacobi-scaled
  /// (unit-diagonal) information matrix is below this, i.e. a state direction is determined to less than
  /// sqrt(this) of its own information.
  double minimum_relative_pivot = 1e-12;
};

/// Online estimation of the IMU-GNSS time offset as a state of the window (as VINS-Mono does for camera-IMU):
/// the GNSS factors see the keyframe state moved by the correction, p - v dt and q Exp(-w dt), with the
/// keyframe velocity and the gyro rate at the epoch.
struct TimeOffsetEstimationOptions {
  bool enabled = false;        ///< estimate a correction of imu_time_offset_s online
  /// 1-sigma prior of the correction around 0 [s]: weak, so that it does not pull a real offset of a few tenths
  /// of a second toward 0.
  double prior_std_s = 0.5;
  double maximum_abs_s = 1.0;  ///< the correction is bounded to +-this [s]
  /// Random walk of the correction in the marginalization prior [s/sqrt(s)]: at each marginalization the
  /// prior's information on the correction is relaxed by a variance of this^2 times the time between the
  /// removed and the next keyframe (marginalization.h: addScalarRandomWalk), so that epochs fixed into the prior
  /// while the correction was still wrong do not hold it back. 0: the prior keeps all of it. 0.002 recovers
  /// offsets up to a few tenths of a second; a larger walk leaves the window's own, noisier information.
  double random_walk_std_s_per_sqrt_s = 0.002;
};

/// Start-up acquisition of the IMU-GNSS time offset (time_offset_acquisition.h, run by the epoch sequencer
/// through startup_calibration.h): the IMU's rate about its vertical and its horizontal specific force, averaged
/// over intervals between GNSS epochs, against the course rate and the acceleration of the GNSS single-point
/// velocities over the same intervals, for every correction of imu.time_offset_s on a grid. When the best
/// correction is significant, the sequencer restarts the estimator with it (the window then refines it with
/// time_offset_estimation).
struct TimeOffsetAcquisitionOptions {
  bool enabled = true;              ///< search the offset at start-up
  double search_range_s = 1.0;      ///< corrections of imu.time_offset_s searched: +-this [s]
  double search_step_s = 0.01;      ///< grid step; the minimum is refined by a parabola through 3 points [s]
  double interval_s = 1.0;          ///< GNSS velocities at least this far apart form one interval [s]
  /// Course rates only from intervals where the horizontal GNSS speed is above this at both ends [m/s].
  double minimum_speed_m_per_s = 0.5;
  /// The sensor's vertical at an interval: the mean specific force over the steady intervals within +-this
  /// of it (steady_sensor_vertical.h) [s].
  double gravity_half_window_s = 5.0;
  /// Steady intervals: a GNSS horizontal acceleration below this, at the interval and every interval within
  /// search_range_s of it [m/s^2].
  double steady_acceleration_m_per_s2 = 0.2;
  /// Floors on the 1-sigma of one interval's course rate and acceleration, for what the velocity sigmas do not
  /// cover: a body that turns and sways against its course, lever-arm motion, IMU noise.
  double course_rate_std_floor_rad_per_s = 0.02;
  double acceleration_std_floor_m_per_s2 = 0.05;
  /// A vehicle's GNSS course leads its heading in turns by its side slip (slip angle = k times the lateral
  /// acceleration), which would bias the course-rate term by k times the speed. k is estimated with the offset
  /// with this prior 1-sigma (cars: 0.1 ... 0.5 deg per m/s^2); 0: no slip term [rad per m/s^2].
  double side_slip_gradient_std_rad_per_m_per_s2 = 0.01;
  /// The course-rate term alone (gyro) and the acceleration term alone (accelerometer) must agree within this
  /// many sigma of their difference, else no single offset fits the IMU and the configured one is kept (an IMU
  /// whose channels are stamped apart); 0: not checked.
  double term_agreement_sigmas = 4.0;
  double evaluation_period_s = 5.0;  ///< the search runs every this much GNSS time while acquiring [s]
  /// Without a decision this long after the first GNSS velocity, the configured offset is kept [s].
  double maximum_duration_s = 300.0;
  /// The first correction is applied once its 1-sigma is below acquisition_std_s; the search goes on and
  /// applies a better one (differing by more than significance_sigmas of its sigma) until the sigma is below
  /// maximum_std_s (then it is final) or maximum_duration_s. A first correction good to 0.1 s already takes
  /// most of a large stamp error out (a 1 s one is found to 0.07 s after the first 15 s of motion), and a
  /// decision ends searching_offset_std_s's model sooner (on the drives of searching_offset_std_s, 0.05 s
  /// gave a worst case of 2.0 % against 0.7 %).
  double acquisition_std_s = 0.1;    ///< [s]
  double maximum_std_s = 0.01;       ///< [s]
  /// The best correction must explain this fraction of the GNSS signal (1 - cost / cost of a zero IMU
  /// signal); below it the correlation is flat: the configured offset is kept.
  double minimum_explained_fraction = 0.5;
  /// Every other local minimum of the cost (more than ambiguity_separation_s away) must cost more than the best
  /// by this many sigma (cost difference over the scaled chi-square: this^2), else the search is ambiguous
  /// (periodic motion, e.g. walking steps).
  double ambiguity_sigmas = 3.0;
  double ambiguity_separation_s = 0.1;  ///< [s]
  int minimum_moving_intervals = 10;    ///< fewer intervals above minimum_speed_m_per_s: no motion
  /// A correction within this many sigma of 0 confirms the configured offset (nothing is changed).
  double significance_sigmas = 3.0;
  /// A restart with a calibration change (an offset, or a mounting with mounting.estimate) processes the IMU
  /// and GNSS inputs of up to this much GNSS time before it again, the change applied, so the restarted
  /// estimator resumes with the state (biases, attitude, window) the configured change would have given it.
  /// 0: only the alignment's IMU is given again and the estimator re-aligns at the next epoch [s].
  double restart_replay_s = 120.0;
  /// Until the search decides (applied, confirmed or kept), the IMU factors model the offset in use as wrong
  /// by up to this 1-sigma (imu::Preintegration::setTimeShiftStd): they give way at an onset of acceleration
  /// or a turn by what such an offset would move their deltas, instead of pulling the state off the GNSS
  /// there. Once a search has a unique minimum, by its distance and sigma instead, if less. The cost: where
  /// the GNSS is poor (NLOS in a canyon) the IMU holds less at those moments. The default is the best worst
  /// case on simulated drives other than those the documentation quotes (seeds 3 and 4 of open_sky with the
  /// IMU stamped 1 s early and of urban_canyon synchronised: 2D RMSE within 0.7 % of the synchronised
  /// unmodelled runs; 0 leaves the stamp error 12 %, 0.3 s costs the canyon 3 %); 0: not modelled [s].
  double searching_offset_std_s = 0.15;
};

/// Detection of a wrong imu.imu_to_body_rpy_deg (mounting_detection.h): the sensor's vertical from the mean
/// specific force while unaccelerated (GNSS), and its forward axis from the IMU's horizontal specific force
/// against the GNSS acceleration along and across the course. Runs with the time-offset acquisition's
/// intervals, after the offset is decided.
struct MountingDetectionOptions {
  bool enabled = true;     ///< detect and report the rotation found (the replay summary, the node diagnostics)
  /// Apply the rotation found (restart the estimator with it) when it differs from the configured one by more
  /// than difference_threshold_deg. Default false: report only, with the config line to use.
  bool estimate = false;
  double difference_threshold_deg = 2.0;  ///< a larger difference is reported as a wrong mounting [deg]
  /// Intervals with a GNSS horizontal acceleration below this are unaccelerated (vertical from gravity) [m/s^2].
  double maximum_unaccelerated_m_per_s2 = 0.2;
  /// Intervals with a GNSS horizontal acceleration above this give the forward axis [m/s^2].
  double minimum_accelerated_m_per_s2 = 0.5;
  int minimum_unaccelerated_intervals = 10;  ///< needed for the vertical
  int minimum_accelerated_intervals = 10;    ///< needed for the forward axis
  /// |sum of the weighted unit phasors| / their count of the forward-axis angle: below this the intervals
  /// disagree and the axis is not decided.
  double minimum_coherence = 0.7;
};

/// Online adaptation of the pseudorange loss to the current whitened residuals of the window.
struct AdaptiveShapeOptions {
  /// How the loss adapts. kTruncatedLikelihood: the Barron α of Chebrolu et al. (alpha_estimator.h), one shape
  /// for all residuals at the configured c. kScaleMixture: a line-of-sight / outlier Gaussian mixture fitted by
  /// EM (scale_mixture.h) whose negative log-likelihood becomes the loss: shape and scale both from the data.
  enum class Method { kTruncatedLikelihood, kScaleMixture };
  bool enabled = false;        ///< re-estimate the loss after each solve
  Method method = Method::kTruncatedLikelihood;
  /// truncated_likelihood: search range of α. The bottom is the paper's grid range; the top 1 keeps the loss of
  /// bounded influence (its weight·residual ψ = ρ' stays bounded only for α <= 1; α in (1, 2] lets a gross
  /// error pull without limit, and a window's likelihood cannot see a few gross errors among hundreds of
  /// residuals, so the estimate would go there on most near-Gaussian windows).
  double alpha_min = -4.0;
  double alpha_max = 1.0;
  /// truncated_likelihood: the Huber density (Gaussian core to c, Laplace tails beyond) is a candidate beside the
  /// Barron α range; the loss of the next solve is Huber at c when its truncated likelihood of the standardized
  /// residuals is higher than that of the best α. Huber is the most efficient kernel of bounded influence for a
  /// Gaussian with a small share of gross errors (Huber 1964), the case the Barron family can only approach with
  /// α = 1 (whose weight already falls inside the core) or α > 1 (unbounded influence).
  bool huber_candidate = true;
  /// truncated_likelihood: the residuals are standardized by their robust spread 1.4826·MAD, at most this
  /// [whitened units] (robust::robustSpread). 1: the variance model's σ — a window wider than the model says is
  /// NLOS-dominated and is not rescaled to look Gaussian (which sends α to 2 when the outliers are most).
  /// 0: no ceiling.
  double maximum_spread = 1.0;
  /// scale_mixture: weight of the previous epoch's mixture in the fit, as a number of residuals (a window of 20
  /// epochs holds 150-400); 0 lets every fit start from the previous one but not lean on it.
  double mixture_prior_residuals = 0.0;
  /// scale_mixture: bounds of the fit in sigmas of the variance model. The line-of-sight σ_in is estimated
  /// within [mixture_minimum_inlier_sigma, mixture_maximum_inlier_sigma] (the floor wins); the default [1, 1] holds it at the
  /// variance model's own σ, so that the loss never down-weights what the model calls ordinary noise and σ_in
  /// cannot grow over an NLOS population in a window the outliers dominate; only the outlier share w and σ_out
  /// are estimated. σ_out is at least mixture_minimum_outlier_sigma (2: an outlier is at least twice the
  /// model's noise). A free σ_in (e.g. [0.02, 0]; 0: no ceiling) splits heterogeneous line-of-sight residuals
  /// into two populations and down-weights the wider one (docs/benchmark.md).
  double mixture_minimum_inlier_sigma = 1.0;
  double mixture_maximum_inlier_sigma = 1.0;
  double mixture_minimum_outlier_sigma = 2.0;
  /// Solves with the updated loss per epoch. 0 (default): the loss estimated after an epoch's solve is used
  /// from the next epoch on — the window changes by one epoch, and a second solve per epoch costs ~1.5× the
  /// time (measured: the same accuracy on the simulated urban_canyon at resolves 0 and 1).
  int resolves = 0;
};

/// Time-differenced carrier-phase (TDCP) factors between consecutive keyframes
/// (time_differenced_carrier_phase_factor.h), one per satellite whose phase is continuous at both
/// (gnss/carrier_phase.h). Noise of one phase, with E the elevation and s_rx the receiver-reported phase
/// standard deviation in metres (0 when the receiver gives none, or use_receiver_std is false):
///   sigma_phase^2 = max(a, s_rx)^2 + (b / sin E)^2,   sigma_TDCP^2 = sigma_phase,i^2 + sigma_phase,j^2
/// The defaults are a few millimetres of tracking noise and the centimetres of phase multipath of a car roof
/// in a city (RTKLIB's default carrier-phase error is 3 mm + 3 mm / sin E).
struct CarrierPhaseOptions {
  /// TDCP factors in the window. Off by default (docs/estimator.md, "Carrier phase", has the measurements:
  /// more accurate in the canyon, but an overconfident covariance and a worse IMU-only bridge of a long
  /// outage). Not used with time_offset_estimation (its factors see the state unshifted).
  bool enabled = false;
  double constant_std_m = 0.005;       ///< a [m]
  double elevation_std_m = 0.005;      ///< b [m]
  bool use_receiver_std = true;        ///< floor a by the receiver's phase standard deviation (u-blox cpStdev)
  /// Robust loss on the whitened TDCP residuals: Cauchy (Barron alpha 0) at 2 sigma. A phase that follows a
  /// changing reflection, or a slip that the checks missed, gives residuals of many sigma.
  robust::RobustKernelOptions loss = robust::makeKernelOptions("cauchy", 2.0, 2.0);
  gnss::CycleSlipOptions cycle_slips;  ///< when a phase pair is not continuous
  /// TDCP factors whose robust weight at the final estimate is below this are left out of the prior.
  double marginalization_minimum_robust_weight = 0.1;
};

/// GNSS-only initialization and the state machine around it.
struct InitializationOptions {
  int minimum_satellites = 5;               ///< SPP fix needed to align
  double minimum_speed_for_yaw_m_per_s = 2.0;  ///< yaw from the Doppler velocity heading above this speed
  double maximum_horizontal_std_m = 30.0;   ///< SPP fixes worse than this are not used to align
  bool raim_fde = false;                    ///< RAIM fault detection and exclusion in the aligning fix
  /// The aligning fix (and the GNSS-only fixes reported while aligning) with gnss.irls_kernel, the robust
  /// single-point default; false: plain WLS (see estimator_core.cpp for the case that decided it).
  bool robust_fix = false;
  double accelerometer_averaging_s = 1.0;   ///< window before the epoch for roll/pitch from gravity [s]
  /// An epoch is aligned or fused only when the IMU samples reach to within this of its time [s]; when the
  /// IMU stream stops, the estimator re-initializes and reports GNSS-only fixes instead of a fused state.
  double maximum_imu_lag_s = 0.1;
  /// Align a standing vehicle too (the default): roll/pitch from gravity, yaw unknown (prior sigma pi)
  /// until the vehicle first moves faster than minimum_speed_for_yaw_m_per_s; then every keyframe and the
  /// prior's linearization point are turned about the vertical to the velocity heading, keeping all the
  /// information of the stop. false: wait for motion (GNSS-only fixes until then).
  bool static_alignment = true;
  double static_gyro_threshold_rad_per_s = 0.02;     ///< |mean angular rate| below this: not rotating
  double static_accelerometer_std_m_per_s2 = 0.3;    ///< specific-force spread below this: not accelerating
  /// A keyframe is at a standstill when the IMU shows rest (the two thresholds above) over the interval to
  /// it and the estimated speed at both of its ends is below this [m/s]. It then gets a zero-velocity
  /// factor and a zero-rotation link to its predecessor.
  double static_speed_threshold_m_per_s = 0.5;
  double zero_velocity_std_m_per_s = 0.02;   ///< 1-sigma of the zero-velocity factor per axis [m/s]
  double zero_rotation_std_rad = 0.002;      ///< 1-sigma of the zero-rotation link per axis and keyframe [rad]
  /// Correlation time of the pseudorange errors at a standstill [s]: a standing keyframe's pseudoranges
  /// count as dt / this of an independent epoch (robust loss scaled by it), so that a stop with NLOS biases
  /// does not become a confident, biased position prior for the drive after it. <= 0: no scaling.
  double standstill_pseudorange_correlation_s = 100.0;
  // Initial 1-sigma of the prior on the first keyframe.
  double position_std_floor_m = 3.0;
  double velocity_std_m_per_s = 0.5;
  double roll_pitch_std_rad = 0.05;
  double yaw_std_floor_rad = 0.1;           ///< plus sigma_v / speed
  double accelerometer_bias_std_m_per_s2 = 0.2;
  double gyro_bias_std_rad_per_s = 0.01;
  double clock_bias_std_m = 100.0;
  double clock_drift_std_m_per_s = 10.0;
};

/// Divergence detection and recovery.
struct HealthOptions {
  int minimum_satellites_for_gnss_update = 1;  ///< below: IMU-only propagation (DEGRADED)
  /// Re-initialize when the median |whitened pseudorange residual| after the solve exceeds this ...
  double divergence_median_whitened_residual = 15.0;
  /// ... for this many consecutive epochs.
  int divergence_epochs = 5;
  double maximum_speed_m_per_s = 120.0;     ///< a faster estimate is divergence
  double maximum_imu_gap_s = 1.0;           ///< a larger gap in the IMU stream re-initializes
  double maximum_outage_s = 120.0;          ///< IMU-only bridging longer than this re-initializes
  /// A receiver clock step larger than this between epochs (u-blox millisecond jumps) drops the clock
  /// random walk for that step [m].
  double clock_jump_threshold_m = 3000.0;
  /// A pseudorange whose residual at the prediction exceeds this is rejected before the solve [m]
  /// (only gross errors: the robust loss handles the rest).
  double gross_error_threshold_m = 1000.0;
};

struct EpochSequencerOptions {
  /// An epoch waits until the IMU has reached its time + this [s] (IMU time, after the offset).
  double imu_lead_s = 0.05;
  /// ... or until it has waited this long on the caller's clock [s] (node: wall time; replay: data time).
  /// The same wait applies before a grid point with no epoch is declared a gap. When the start-up acquisition
  /// corrects imu.time_offset_s downwards (the IMU covers an epoch later than configured), the wait grows by
  /// the correction.
  double imu_wait_s = 0.5;
  /// IMU-only predict() outputs on the nominal epoch grid across GNSS gaps.
  bool fill_gnss_gaps = true;
  /// Nominal GNSS epoch interval [s]; <= 0: the upper median of the last spacings between processed epochs.
  double nominal_epoch_interval_s = 0.0;
  /// IMU samples are held this long behind the newest one to restore their order [s]; 0 = forwarded at once.
  double imu_reorder_window_s = 0.0;
  /// An IMU stamp more than this ahead of or behind the stream is a time jump [s]: it is held, not forwarded,
  /// until imu_resync_samples consecutive samples confirm it (then the stream is re-synchronized; a jump
  /// back resets the sequencer and the estimator, as when a bag loops); an isolated jump is rejected.
  double imu_jump_threshold_s = 1.0;
  /// Consecutive samples consistent with a jumped time that re-synchronize the stream.
  int imu_resync_samples = 20;
  /// An epoch more than this from the IMU time (newest sample, after the offset) is rejected as mis-stamped [s].
  double maximum_epoch_imu_mismatch_s = 10.0;
};

/// The estimator.
struct EstimatorOptions {
  int window_size = 20;                 ///< keyframes in the window (one per GNSS epoch)
  bool use_doppler = true;              ///< Doppler factors
  /// Robust loss on the whitened pseudorange residuals; paper default Barron α = −0.75, c = 1.2. The Barron
  /// loss is scaled to unit curvature (ρ'(0) = 1), so that inliers keep the information 1/σ² of the
  /// variance model, as with every other kernel; the paper's ζ differs from it by the constant factor c².
  robust::RobustKernelOptions pseudorange_loss =
      robust::makeKernelOptions("barron", -0.75, 1.2, robust::BarronScaling::kUnitCurvature);
  /// Robust loss on the whitened Doppler residuals: Huber at 3σ (Doppler outliers are rarer and smaller
  /// than pseudorange NLOS errors, and an aggressive kernel lets IMU errors reject good Dopplers).
  robust::RobustKernelOptions doppler_loss = robust::makeKernelOptions("huber", 2.0, 3.0);
  AdaptiveShapeOptions adaptive_shape;
  /// Used signals whose robust weight rho'(s) falls below this count as down-weighted.
  double downweight_threshold = 0.5;
  /// Pseudorange factors whose robust weight rho'(s) / rho'(0) at the final estimate is below this are left out
  /// of the marginalization prior (outliers are not made permanent). 0.1 leaves out the clear outliers; the
  /// down-weight threshold 0.5 (|r| > 1.6 sigma) would leave out inliers too.
  double marginalization_minimum_robust_weight = 0.1;

  gnss::SppOptions spp;                          ///< measurement model, masks and the SPP used to align
  gnss::EphemerisSelectionOptions ephemeris;     ///< ephemeris selection
  imu::ImuNoiseParameters imu_noise;             ///< IMU noise densities
  imu::PreintegrationOptions preintegration;
  ClockModelOptions clock;
  /// Rotation from the IMU sensor axes to the estimator's body frame (forward-left-up): f_body = R * f_imu.
  Eigen::Matrix3d imu_to_body_rotation = Eigen::Matrix3d::Identity();
  /// GNSS antenna position in the body frame [m].
  Eigen::Vector3d antenna_lever_arm_body_m = Eigen::Vector3d::Zero();
  /// Gravity magnitude [m/s^2]; <= 0 means normal gravity at the ENU origin.
  double gravity_m_per_s2 = 0.0;
  /// Added to every IMU time tag before it is used [s]: GNSS time of a sample = IMU stamp + this.
  double imu_time_offset_s = 0.0;
  /// Added to every GNSS epoch time tag before it is used [s]: GPST of an epoch = its stamp + this.
  double gnss_time_offset_s = 0.0;
  TimeOffsetEstimationOptions time_offset_estimation;
  TimeOffsetAcquisitionOptions time_offset_acquisition;  ///< at start-up, in the epoch sequencer
  MountingDetectionOptions mounting;                     ///< imu_to_body_rotation checked from the data
  CovarianceOptions covariance;
  ProtectionLevelOptions protection_levels;  ///< from the covariance (protection_levels.h)

  SolverOptions solver;
  /// How IMU samples and GNSS epochs are put in order and released, live and offline (epoch_sequencer.h).
  EpochSequencerOptions sequencer;
  InitializationOptions initialization;
  HealthOptions health;
  CarrierPhaseOptions carrier_phase;  ///< TDCP factors; off by default
  /// Loosely coupled variant (SPP position/velocity factors instead of pseudoranges); off by default.
  LooselyCoupledOptions loosely_coupled;
  /// Position fixes (NavSatFix) of a receiver without raw measurements, fused loosely coupled (position_fix.h).
  PositionFixOptions position_fix;
  /// Wheel speed and the non-holonomic constraint (vehicle_options.h); off by default.
  VehicleOptions vehicle;
};

}  // namespace rfgo::estimator
