# rfgo configuration: every key with its default, unit and allowed range (printed by `rfgo_config`; the
# keys are defined in include/rfgo/estimator/estimator_options_schema.h). rfgo_node (param `config_file`)
# and rfgo_replay (--config) read this format. Every key is optional; an unknown key, a wrong type or an
# out-of-range value is an error that names the file, the line and the key.

window_size: 20                             # keyframes in the sliding window (one per GNSS epoch); [2, 500]
use_doppler: true                           # Doppler (range-rate) factors
# robust losses on the whitened residuals
robust:
  # paper: Barron alpha -0.75, c 1.2
  pseudorange:
    loss: barron                            # kernel; l2, huber, cauchy, tukey, geman_mcclure, welsch, pseudo_huber, barron
    alpha: -0.75                            # Barron shape (2 = L2, 0 = Cauchy, -2 = Geman-McClure, -.inf = Welsch); other kernels ignore it; <= 2 or -.inf
    scale: 1.2                              # threshold / Barron c, in sigmas of the whitened residual; > 0
    barron_scaling: unit_curvature          # Barron only: unit_curvature (rho'(0) = 1, inliers keep 1/sigma^2) or paper (cost = the paper's zeta); unit_curvature, paper
  doppler:
    loss: huber                             # kernel; l2, huber, cauchy, tukey, geman_mcclure, welsch, pseudo_huber, barron
    alpha: 2                                # Barron shape (2 = L2, 0 = Cauchy, -2 = Geman-McClure, -.inf = Welsch); other kernels ignore it; <= 2 or -.inf
    scale: 3                                # threshold / Barron c, in sigmas of the whitened residual; > 0
    barron_scaling: unit_curvature          # Barron only: unit_curvature (rho'(0) = 1, inliers keep 1/sigma^2) or paper (cost = the paper's zeta); unit_curvature, paper
  # online adaptation of the pseudorange loss
  adaptive:
    enabled: false                          # re-estimate the pseudorange loss from the window's residuals after each solve
    method: truncated_likelihood            # truncated_likelihood: Barron alpha at the configured c (Chebrolu et al. 2021); scale_mixture: line-of-sight / outlier Gaussian mixture fitted by EM, its likelihood is the loss; truncated_likelihood, scale_mixture
    alpha_min: -4                           # truncated_likelihood: lower end of the alpha search range; <= 2
    alpha_max: 1                            # truncated_likelihood: upper end of the alpha search range (1: the largest alpha whose loss has a bounded influence); <= 2
    huber_candidate: true                   # truncated_likelihood: the Huber density at c is a candidate beside the alpha range, used when its truncated likelihood of the window's residuals is higher
    maximum_spread: 1                       # truncated_likelihood: ceiling of the robust spread the residuals are standardized by, in sigmas of the variance model (0: none); >= 0
    mixture_prior_residuals: 0              # scale_mixture: weight of the previous epoch's mixture, in residuals (0: none); >= 0
    mixture_minimum_inlier_sigma: 1         # scale_mixture: floor of the line-of-sight sigma, in sigmas of the variance model (wins over the ceiling); > 0
    mixture_maximum_inlier_sigma: 1         # scale_mixture: ceiling of the line-of-sight sigma, in sigmas of the variance model (0: none); >= 0
    mixture_minimum_outlier_sigma: 2        # scale_mixture: floor of the outlier sigma, in sigmas of the variance model (0: none); >= 0
    resolves: 0                             # solves per epoch with the new loss (0: from the next epoch); >= 0
  downweight_threshold: 0.5                 # robust weight below which a signal counts as down-weighted; [0, 1]
  marginalization_minimum_weight: 0.1       # pseudoranges whose robust weight at the final estimate is below this are left out of the prior; [0, 1]
# time-differenced carrier phase (TDCP)
carrier_phase:
  enabled: false                            # time-differenced carrier-phase (TDCP) factors between consecutive keyframes
  constant_std_m: 0.005                     # a of sigma_phase^2 = max(a, receiver std)^2 + (b / sin E)^2 [m]; > 0
  elevation_std_m: 0.005                    # b of the same [m]; >= 0
  use_receiver_std: true                    # floor a by the receiver-reported phase standard deviation
  # robust loss on the whitened TDCP residuals
  loss:
    loss: cauchy                            # kernel; l2, huber, cauchy, tukey, geman_mcclure, welsch, pseudo_huber, barron
    alpha: 2                                # Barron shape (2 = L2, 0 = Cauchy, -2 = Geman-McClure, -.inf = Welsch); other kernels ignore it; <= 2 or -.inf
    scale: 2                                # threshold / Barron c, in sigmas of the whitened residual; > 0
    barron_scaling: unit_curvature          # Barron only: unit_curvature (rho'(0) = 1, inliers keep 1/sigma^2) or paper (cost = the paper's zeta); unit_curvature, paper
  # when two epochs' phases are not continuous
  cycle_slips:
    use_loss_of_lock_indicator: true        # no pair when the receiver's loss-of-lock bit is set
    reject_half_cycle_ambiguous: false      # no pair when either phase has an unresolved half-cycle ambiguity
    doppler_floor_m: 0.25                   # Doppler check: largest phase change the mean Doppler does not explain, at dt -> 0 [m]; > 0
    doppler_rate_m_per_s: 0.5               # ... growing by this per second of interval [m/s]; >= 0
    geometry_free_threshold_m: 0.05         # two carriers: largest change of lambda1 phi1 - lambda2 phi2 [m]; > 0
    melbourne_wubbena_threshold_cycles: 4   # two carriers: largest change of the Melbourne-Wuebbena combination [wide-lane cycles]; > 0
    maximum_interval_s: 10                  # longer keyframe intervals give no TDCP factor [s]; > 0
  marginalization_minimum_weight: 0.1       # TDCP factors whose robust weight at the final estimate is below this are left out of the prior; [0, 1]
# measurement model, masks, variances, single-point positioning, ephemeris selection
gnss:
  constellations: [GPS, GLONASS, Galileo, BeiDou, QZSS]  # constellations used; any of GPS, GLONASS, Galileo, BeiDou, QZSS, SBAS, NavIC
  # RINEX 3 codes per constellation, first present is used
  signal_priority:
    G: [1C, 1W, 1P, 1X, 1L, 1S]             # GPS
    R: [1C, 1P]                             # GLONASS
    E: [1C, 1X, 1B]                         # Galileo
    C: [2I, 1I, 2Q, 2X]                     # BeiDou
    J: [1C, 1X, 1L, 1S]                     # QZSS
    S: [1C]                                 # SBAS
    I: [5A]                                 # NavIC
  allow_signal_fallback: false              # use another band (signal_fallback) when no signal_priority code has a pseudorange (one receiver clock for both)
  # RINEX 3 codes of other bands per constellation, tried only with allow_signal_fallback
  signal_fallback:
    G: [2W, 2L, 2S, 2X, 5Q, 5X, 5I]         # GPS
    R: [2C, 2P]                             # GLONASS
    E: [5Q, 5X, 5I, 7Q, 7X, 7I]             # Galileo
    C: [7I, 7Q, 6I, 1P, 1D, 1X, 5P, 5X]     # BeiDou
    J: [2L, 2X, 5Q, 5X]                     # QZSS
    S: []                                   # SBAS
    I: []                                   # NavIC
  rtklib_compatible_sagnac_rate: false      # RTKLIB 2.4.3's Sagnac range-rate sign (for agreement with RTKLIB only; not the derivative of the range)
  elevation_mask_deg: 10                    # satellites below are not used [deg]; [0, 90]
  minimum_cn0_dbhz: 0                       # C/N0 mask, 0: none [dB-Hz]; >= 0
  ionosphere: true                          # broadcast Klobuchar correction
  ionosphere_source: native                 # native: BDS Klobuchar for BeiDou, GPS for the others; gps_for_all: RTKLIB 2.4.3; native, gps_for_all
  # GPS Klobuchar set used when the navigation data has none
  fallback_gps_klobuchar:
    valid: false                            # false: no correction without broadcast coefficients
    alpha: [0, 0, 0, 0]                     # alpha_0..3 [s, s/semicircle, s/semicircle^2, s/semicircle^3]
    beta: [0, 0, 0, 0]                      # beta_0..3 [s, s/semicircle, s/semicircle^2, s/semicircle^3]
  troposphere: true                         # Saastamoinen correction, standard atmosphere
  # Saastamoinen model
  troposphere_model:
    relative_humidity: 0.7                  # of the standard atmosphere; [0, 1]
    zero_outside_heights: false             # RTKLIB: no delay below -100 m or above 10 km
  transmit_time_iterations: 3               # iterations of t_tx = t_rx - P/c - dt_sat(t_tx); [1, 20]
  # sigma^2 = k_sys^2 (a^2 + b^2/sin(E)^p) + c^2 10^((C_ref - C/N0)/10) + URA^2 + bias^2 + iono + tropo
  variance:
    constant_std_m: 0.3                     # a [m]; >= 0
    elevation_std_m: 0.3                    # b [m]; >= 0
    elevation_exponent: 1                   # p (1: RTKLIB's 1/sin E, 2: 1/sin^2 E); > 0
    cn0_std_m: 1                            # c [m], the C/N0 term at C = C_ref; >= 0
    cn0_reference_dbhz: 45                  # C_ref [dB-Hz]
    glonass_factor: 1.5                     # k_sys for GLONASS; > 0
    sbas_factor: 3                          # k_sys for SBAS; > 0
    include_ephemeris_variance: true        # add the broadcast URA / SISA
    code_bias_std_m: 0.3                    # TGD/DCB error [m]; >= 0
    ionosphere_model_fraction: 0.5          # broadcast-ionosphere error / delay; >= 0
    troposphere_model_std_m: 0.3            # zenith troposphere model error [m]; >= 0
    doppler_constant_std_m_per_s: 0.05      # d_0 [m/s]; >= 0
    doppler_elevation_std_m_per_s: 0.05     # d_E [m/s]; >= 0
    doppler_cn0_std_m_per_s: 0.1            # d_C [m/s]; >= 0
    doppler_std_hz: 0                       # > 0: constant Doppler sigma in Hz instead of d_0, d_E, d_C [Hz]; >= 0
    minimum_elevation_deg: 5                # floor on E in the variance [deg]; [0, 90]
  raim_fde: false                           # chi-square RAIM fault detection and exclusion in single-point positioning
  raim_false_alarm_probability: 0.001       # of the chi-square test; (0, 1)
  raim_max_exclusions: 3                    # satellites RAIM may exclude per epoch; >= 0
  irls_kernel: cauchy                       # robust single-point solution: iteratively reweighted least squares kernel (none: the paper's plain WLS); none, huber, cauchy
  irls_threshold: 2.385                     # IRLS kernel scale [whitened residual]; > 0
  irls_iterations: 50                       # IRLS re-weightings at most; >= 1
  irls_convergence_m: 0.001                 # IRLS stops when the position moves less [m]; > 0
  # the single-point solver
  spp:
    max_iterations: 10                      # Gauss-Newton iterations; >= 1
    convergence_threshold_m: 0.0001         # stop when |dx| is below [m]; > 0
    qzss_shares_gps_clock: true             # QZSS uses the GPS receiver clock
    solve_velocity: true                    # Doppler velocity and clock drift
    default_initial_position_m: [0, 0, 0]   # ECEF start without a prior fix (0: the Earth's centre) [m]
  time_offset_s: 0                          # added to every GNSS epoch stamp: GPST = stamp + this [s]
  # ephemeris selection
  ephemeris:
    gps_max_age_s: 7200                     # GPS |t - toe| limit without a fit interval [s]; > 0
    qzss_max_age_s: 7200                    # QZSS |t - toe| limit without a fit interval [s]; > 0
    galileo_max_age_s: 14400                # Galileo |t - toe| limit [s]; > 0
    beidou_max_age_s: 21600                 # BeiDou |t - toe| limit [s]; > 0
    glonass_max_age_s: 1800                 # GLONASS |t - tb| limit [s]; > 0
    use_fit_interval: true                  # GPS/QZSS: half the broadcast fit interval replaces the limit
    allow_unhealthy: false                  # use satellites flagged unhealthy
    check_gps_iode_iodc: true               # reject GPS/QZSS ephemerides with IODE != IODC mod 256
    require_transmitted: false              # real time: only ephemerides transmitted before the epoch
    prefer_galileo_inav: true               # prefer I/NAV over F/NAV
    prefer_gps_lnav: true                   # GPS/QZSS: prefer LNAV over CNAV (L2C/L5) ephemerides
    glonass_integration_step_s: 60          # RK4 step of the GLONASS orbit [s]; > 0
imu:
  # noise_file: <file>  # IMU noise YAML with the keys of `noise`, relative to this file; `noise` overrides
  # continuous-time noise densities, per axis
  noise:
    gyro_noise_density: 0.001               # angle random walk [rad/s/sqrt(Hz)]; > 0
    gyro_random_walk: 1e-05                 # gyro bias random walk [rad/s^2/sqrt(Hz)]; > 0
    accel_noise_density: 0.01               # velocity random walk [m/s^2/sqrt(Hz)]; > 0
    accel_random_walk: 0.0001               # accelerometer bias random walk [m/s^3/sqrt(Hz)]; > 0
    rate_hz: 100                            # nominal sample rate [Hz]; > 0
  preintegration:
    scheme: midpoint                        # integration scheme; midpoint, euler
    duplicate_tolerance_s: 1e-06            # samples closer than this to the newest are duplicates [s]; > 0
    max_sample_interval_s: 0.05             # longer intervals are counted as gaps [s]; > 0
    repropagation_threshold_accelerometer_m_per_s2: 0.05  # re-integrate when the accelerometer bias moved more [m/s^2]; > 0
    repropagation_threshold_gyroscope_rad_per_s: 0.002  # re-integrate when the gyro bias moved more [rad/s]; > 0
  imu_to_body_rpy_deg: [0, 0, 0]            # IMU axes -> body (forward-left-up): R = Rz(yaw) Ry(pitch) Rx(roll) [deg]
  antenna_lever_arm_body_m: [0, 0, 0]       # antenna in the body frame [m]
  gravity_m_per_s2: 0                       # 0: WGS-84 normal gravity at the ENU origin [m/s^2]; >= 0
  time_offset_s: 0                          # added to every IMU stamp: GNSS time = IMU stamp + this [s]
  # online IMU-GNSS time offset
  time_offset_estimation:
    enabled: false                          # estimate a correction of imu.time_offset_s online, as a state of the window
    prior_std_s: 0.5                        # 1-sigma prior of the correction around 0 [s]; > 0
    maximum_abs_s: 1                        # the correction is bounded to +-this [s]; > 0
    random_walk_std_s_per_sqrt_s: 0.002     # random walk of the correction in the marginalization prior, variance this^2 per second of marginalized window (0: the prior keeps all its information) [s/sqrt(s)]; >= 0
  # IMU-GNSS time offset searched at start-up
  time_offset_acquisition:
    enabled: true                           # search the IMU-GNSS offset at start-up (IMU rates against GNSS course and acceleration)
    search_range_s: 1                       # corrections of imu.time_offset_s searched: +-this [s]; > 0
    search_step_s: 0.01                     # grid step of the search [s]; > 0
    interval_s: 1                           # GNSS velocities at least this far apart form one interval [s]; > 0
    minimum_speed_m_per_s: 0.5              # course rates only above this horizontal speed [m/s]; > 0
    gravity_half_window_s: 5                # the sensor vertical: mean specific force over the steady intervals within +-this [s]; > 0
    steady_acceleration_m_per_s2: 0.2       # steady: GNSS horizontal acceleration below this, also within +-search_range_s [m/s^2]; > 0
    course_rate_std_floor_rad_per_s: 0.02   # floor on one interval's course-rate sigma [rad/s]; > 0
    acceleration_std_floor_m_per_s2: 0.05   # floor on one interval's acceleration sigma [m/s^2]; > 0
    side_slip_gradient_std_rad_per_m_per_s2: 0.01  # prior 1-sigma of the side-slip gradient estimated with the offset; 0: no slip term [rad per m/s^2]; >= 0
    term_agreement_sigmas: 4                # the gyro's (course rate) and the accelerometer's (acceleration) corrections alone must agree within this many sigma, else the configured offset is kept; 0: not checked; >= 0
    evaluation_period_s: 5                  # the search runs every this much GNSS time [s]; > 0
    maximum_duration_s: 300                 # no decision after this: the configured offset is kept [s]; > 0
    acquisition_std_s: 0.1                  # a correction is applied once its 1-sigma is below this [s]; > 0
    maximum_std_s: 0.01                     # ... and final once its 1-sigma is below this [s]; > 0
    minimum_explained_fraction: 0.5         # fraction of the GNSS signal the best correction must explain (else: flat, configured offset kept); [0, 1]
    ambiguity_sigmas: 3                     # every other local minimum must cost this many sigma more than the best (else: ambiguous); >= 0
    ambiguity_separation_s: 0.1             # ... among the minima further than this from it [s]; > 0
    minimum_moving_intervals: 10            # fewer moving intervals: no motion; >= 1
    significance_sigmas: 3                  # a correction within this many sigma of 0 confirms the configured offset; >= 0
    restart_replay_s: 120                   # a restart with a change (offset, mounting) processes the inputs of up to this long before it again, the change applied (0: the estimator re-aligns at the next epoch) [s]; >= 0
    searching_offset_std_s: 0.15            # until the search decides, the IMU factors take the offset in use as wrong by this 1-sigma, or less once a search has a unique minimum (they give way at onsets of acceleration and turns); 0: not modelled [s]; >= 0
  # imu_to_body_rpy_deg checked from the data
  mounting:
    enabled: true                           # check imu_to_body_rpy_deg from the data (gravity and the GNSS acceleration) and report it
    estimate: false                         # apply the rotation found (restart the estimator with it); false: report only
    difference_threshold_deg: 2             # a larger difference is a wrong mounting [deg]; > 0
    maximum_unaccelerated_m_per_s2: 0.2     # intervals below this GNSS acceleration give the vertical [m/s^2]; > 0
    minimum_accelerated_m_per_s2: 0.5       # intervals above this GNSS acceleration give the forward axis [m/s^2]; > 0
    minimum_unaccelerated_intervals: 10     # needed for the vertical; >= 1
    minimum_accelerated_intervals: 10       # needed for the forward axis; >= 1
    minimum_coherence: 0.7                  # agreement of the intervals on the forward axis needed; [0, 1]
# u-blox UBX decoder (--ubx inputs of rfgo_spp, rfgo_replay; rfgo_ubx2rinex)
ubx:
  max_payload_bytes: 8192                   # longest UBX payload accepted; longer lengths count as bad lengths (RAWX with 255 signals: 8176) [bytes]; [8, 65535]
  max_phase_std_index: 5                    # RXM-RAWX carrier phase kept when cpStdev <= this (0.004 cycles per step; RTKLIB: 5); [0, 15]
  max_sfrbx_before_first_epoch: 512         # RXM-SFRBX frames held until the first RAWX gives their week; more are dropped and reported; >= 0
  fallback_gps_minus_utc_leap_seconds: 18   # GPST - UTC for GLONASS times until GPS page 18 or a valid RAWX leapS gives it (reported when used) [s]; [0, 100]
# receiver clock random walk
clock:
  model: shared_with_inter_system_bias      # shared_with_inter_system_bias (one receiver clock, slow inter-system biases) or independent_per_constellation; shared_with_inter_system_bias, independent_per_constellation
  bias_noise_density_m2_per_s: 0.1          # q_bias of the two-state clock [m^2/s]; > 0
  drift_noise_density_m2_per_s3: 0.1        # q_drift [m^2/s^3]; > 0
  inter_system_bias_noise_density_m2_per_s: 0.001  # q_isb: random walk of each inter-system bias [m^2/s] (shared model); > 0
  minimum_sigma_m: 0.001                    # floor on the bias step sigma [m]; > 0
solver:
  max_iterations: 20                        # Levenberg-Marquardt iterations per epoch; >= 1
  max_solver_time_s: 0.1                    # wall-time budget of one solve, live [s]; > 0
  wall_time_budget_offline: false           # apply max_solver_time_s in offline replays too (false: iteration limit only, deterministic)
  linear_solver: sparse_normal_cholesky     # Ceres linear solver; sparse_normal_cholesky, dense_schur, sparse_schur, dense_qr, dense_normal_cholesky
  sparse_library: eigen_sparse              # sparse Cholesky of the sparse solvers (CHOLMOD, Eigen's or CXSparse); suite_sparse, eigen_sparse, cx_sparse
  function_tolerance: 1e-06                 # stop when the relative cost decrease is below this; > 0
  gradient_tolerance: 1e-10                 # stop when the max-norm of the projected gradient is below this; > 0
  parameter_tolerance: 1e-08                # stop when the relative step is below this; > 0
  initial_trust_region_radius: 10000        # Levenberg-Marquardt's first trust-region radius; > 0
  threads: 1                                # Ceres threads; >= 1
# marginal covariance of the newest keyframe
covariance:
  enabled: true                             # marginal covariance of the newest keyframe's position, velocity, orientation after each solve
  algorithm: normal_equations               # normal_equations: LDL^T of the scaled information (fast); sparse_qr: Ceres Covariance (the reference); normal_equations, sparse_qr
  uncertainty: clustered_sandwich           # model: the factors' variances, independent errors; clustered_sandwich: each satellite's residuals over the window as one possibly correlated cluster, never below the model (normal_equations only); model, clustered_sandwich
  satellite_bias: estimated                 # clustered_sandwich: an error each satellite's pseudoranges share over the window, whose effect on the solution the residuals cannot show, added to the covariance: none; estimated (its size from the window's residuals after each solve); fixed (satellite_bias_sigma_ratio); none, estimated, fixed
  satellite_bias_sigma_ratio: 0.5           # satellite_bias fixed: sigma of the shared error, in sigmas of the pseudorange's variance model; >= 0
  persistent_satellite_errors: true         # clustered_sandwich: the variance model's persistent part (orbit and clock, code bias, atmosphere models) as one error per satellite over the window and the marginalized epochs, not as noise that averages out
  correlated_multipath: true                # clustered_sandwich: the variance model's multipath part (its elevation and C/N0 terms) as one error per satellite over the window, not as noise that averages out
  multipath_correlation_time_s: 20          # clustered_sandwich, with correlated_multipath: the multipath errors' correlation time [s]; above 0 the marginalization prior carries them too, faded by exp(-dt / this), so an NLOS delay that outlasts the window is one error with the epochs the prior holds; 0: the multipath error ends with the window; >= 0
  correlated_downweighting: true            # clustered_sandwich: the variance a robust down-weighting adds to a pseudorange beyond what the loss gives a residual that follows the model (sigma^2 (1/w - 1/w_model), w its robust weight) as part of its satellite's multipath error over the window, not as noise that averages out
  multipath_street_sides: true              # clustered_sandwich, with correlated_multipath: the multipath errors of the satellites on one side of the vehicle are |sin(azimuth - heading)| of one error of that side (the facade across the street that reflects them), the rest their own
  pseudorange_variance_factor: true         # clustered_sandwich: scale the covariance by the window's pseudorange variance factor, the squared robust scale (1.4826 x median) of the pseudoranges' studentized residuals, when it is above 1
  satellite_bias_floor: false               # raise the position covariance to what the window's persistent satellite residuals leave in one epoch
  minimum_relative_pivot: 1e-12             # normal_equations: smallest pivot of the unit-diagonal information; below it the window is rank deficient; [0, 1]
# HPL / VPL from the covariance at an integrity risk
protection_levels:
  enabled: true                             # horizontal and vertical protection levels from the covariance and the window's satellites
  integrity_risk: 0.001                     # probability per epoch that the error exceeds a level; [0, 0.5]
  horizontal_alert_limit_m: 40              # HAL: a larger HPL raises the alert [m]; > 0
  vertical_alert_limit_m: 50                # VAL: a larger VPL raises the alert [m]; > 0
  simultaneous_satellite_faults: 2          # satellites biased at once the levels protect against (RAIM-style, from the window's residuals and geometry): 0 fault-free levels only, 1 every satellite, 2 also every pair; [0, 2]
# ordering of IMU samples and GNSS epochs, live and offline
sequencer:
  imu_lead_s: 0.05                          # an epoch waits until the IMU has passed its time + this [s]; >= 0
  imu_wait_s: 0.5                           # ... or until it waited this long on the caller's clock (node: wall time) [s]; >= 0
  fill_gnss_gaps: true                      # IMU-only outputs on the nominal epoch grid across GNSS gaps
  nominal_epoch_interval_s: 0               # GNSS epoch interval (0: the median spacing of the processed epochs) [s]; >= 0
  imu_reorder_window_s: 0                   # IMU samples held this long behind the newest to restore their order (0: none) [s]; >= 0
  imu_jump_threshold_s: 1                   # an IMU stamp this far ahead of or behind the stream is a time jump, held until confirmed [s]; > 0
  imu_resync_samples: 20                    # consecutive samples confirming a time jump re-synchronize the IMU stream (a jump back resets); >= 1
  maximum_epoch_imu_mismatch_s: 10          # an epoch this far from the newest IMU time is rejected as mis-stamped [s]; > 0
initialization:
  minimum_satellites: 5                     # satellites of the SPP fix needed to align; >= 4
  minimum_speed_for_yaw_m_per_s: 2          # yaw from the Doppler velocity heading above this speed [m/s]; >= 0
  maximum_horizontal_std_m: 30              # SPP fixes worse than this are not used [m]; > 0
  raim_fde: false                           # RAIM FDE in the aligning fix
  robust_fix: false                         # the aligning fix with gnss.irls_kernel (false: plain WLS)
  accelerometer_averaging_s: 1              # window for roll/pitch from gravity [s]; > 0
  maximum_imu_lag_s: 0.1                    # an epoch is fused only if the IMU data reaches it within this [s]; > 0
  static_alignment: true                    # also align at rest (yaw fixed when the vehicle moves)
  static_gyro_threshold_rad_per_s: 0.02     # |mean rate| below: not rotating [rad/s]; > 0
  static_accelerometer_std_m_per_s2: 0.3    # specific-force spread below: not accelerating [m/s^2]; > 0
  static_speed_threshold_m_per_s: 0.5       # estimated speed below which an IMU-at-rest keyframe is standing [m/s]; > 0
  zero_velocity_std_m_per_s: 0.02           # zero-velocity factor sigma per axis [m/s]; > 0
  zero_rotation_std_rad: 0.002              # zero-rotation link sigma per axis [rad]; > 0
  standstill_pseudorange_correlation_s: 100  # pseudorange error correlation time at a standstill: losses scaled by dt / this (0: none) [s]; >= 0
  position_std_floor_m: 3                   # first-keyframe prior sigma, floor [m]; > 0
  velocity_std_m_per_s: 0.5                 # first-keyframe prior sigma [m/s]; > 0
  roll_pitch_std_rad: 0.05                  # first-keyframe prior sigma [rad]; > 0
  yaw_std_floor_rad: 0.1                    # first-keyframe prior sigma, plus sigma_v / speed [rad]; > 0
  accelerometer_bias_std_m_per_s2: 0.2      # first-keyframe prior sigma [m/s^2]; > 0
  gyro_bias_std_rad_per_s: 0.01             # first-keyframe prior sigma [rad/s]; > 0
  clock_bias_std_m: 100                     # first-keyframe prior sigma [m]; > 0
  clock_drift_std_m_per_s: 10               # first-keyframe prior sigma [m/s]; > 0
# divergence detection and recovery
health:
  minimum_satellites_for_gnss_update: 1     # fewer: IMU-only propagation (DEGRADED); >= 1
  divergence_median_whitened_residual: 15   # re-initialize when the median |whitened residual| exceeds this ...; > 0
  divergence_epochs: 5                      # ... for this many consecutive epochs; >= 1
  maximum_speed_m_per_s: 120                # a faster estimate is divergence [m/s]; > 0
  maximum_imu_gap_s: 1                      # a larger IMU gap re-initializes [s]; > 0
  maximum_outage_s: 120                     # longer IMU-only bridging re-initializes [s]; > 0
  clock_jump_threshold_m: 3000              # a larger receiver clock step drops the clock random walk for that step [m]; > 0
  gross_error_threshold_m: 1000             # pseudorange residuals above are rejected [m]; > 0
# LC variant (paper's LC equation), for comparisons
loosely_coupled:
  enabled: false                            # loosely coupled: SPP position/velocity factors instead of pseudorange/Doppler factors
  position_sigma_floor_m: 0.5               # floor on the fix's position sigmas [m]; > 0
  velocity_sigma_floor_m_per_s: 0.05        # floor on the fix's velocity sigmas [m/s]; > 0
# position fixes (NavSatFix) of a receiver without raw data, loosely coupled
position_fix:
  enabled: true                             # fuse position fixes (NavSatFix) when no raw epochs come; false: ignore them
  default_horizontal_std_m: 5               # East/North sigma of a fix whose covariance type is unknown [m]; > 0
  default_vertical_std_m: 8                 # Up sigma of such a fix [m]; > 0
  position_sigma_floor_m: 0.05              # floor on every position sigma of a fix [m]; > 0
  # robust loss on the squared whitened 3-D fix residual
  loss:
    loss: cauchy                            # kernel; l2, huber, cauchy, tukey, geman_mcclure, welsch, pseudo_huber, barron
    alpha: 2                                # Barron shape (2 = L2, 0 = Cauchy, -2 = Geman-McClure, -.inf = Welsch); other kernels ignore it; <= 2 or -.inf
    scale: 3                                # threshold / Barron c, in sigmas of the whitened residual; > 0
    barron_scaling: unit_curvature          # Barron only: unit_curvature (rho'(0) = 1, inliers keep 1/sigma^2) or paper (cost = the paper's zeta); unit_curvature, paper
  raw_epoch_precedence_s: 5                 # a fix within this of a raw epoch's time is ignored: raw epochs win [s]; >= 0
  heading_baseline_s: 3                     # alignment while moving: heading from the fixes' displacement over this span [s]; > 0
  heading_speed_sigmas: 3                   # ... once its speed exceeds the yaw speed and this many of its sigmas; > 0
# wheel speed and non-holonomic constraints of a wheeled vehicle
vehicle:
  # wheel odometry (forward speed)
  wheel_speed:
    enabled: false                          # a forward-speed factor per keyframe from the wheel odometry, with an odometer-scale state
    speed_std_m_per_s: 0.05                 # 1-sigma of the measured forward speed [m/s]; > 0
    initial_scale_std: 0.05                 # 1-sigma of the odometer scale (true = scale * measured) around 1; > 0
    scale_random_walk_per_sqrt_s: 0.0001    # random walk of the odometer scale [1/sqrt(s)]; > 0
    time_offset_s: 0                        # added to every wheel-speed stamp: GNSS time = stamp + this [s]
    # the speed at a keyframe's time
    lookup:
      maximum_interpolation_gap_s: 0.5      # two samples at most this far apart around a keyframe are interpolated [s]; > 0
      maximum_nearest_distance_s: 0.1       # otherwise the nearest sample, if at most this far from the keyframe [s]; >= 0
  # non-holonomic constraint
  non_holonomic:
    enabled: false                          # no lateral and no vertical velocity at the odometer (a wheeled vehicle)
    lateral_std_m_per_s: 0.1                # 1-sigma of the lateral velocity driving straight [m/s]; > 0
    side_slip_rad_per_m_per_s2: 0.01        # in turns, adds speed * this * lateral acceleration (in quadrature) [rad per m/s^2]; >= 0
    vertical_std_m_per_s: 0.05              # 1-sigma of the vertical velocity [m/s]; > 0
    # robust loss on the whitened lateral and vertical residuals
    loss:
      loss: huber                           # kernel; l2, huber, cauchy, tukey, geman_mcclure, welsch, pseudo_huber, barron
      alpha: 2                              # Barron shape (2 = L2, 0 = Cauchy, -2 = Geman-McClure, -.inf = Welsch); other kernels ignore it; <= 2 or -.inf
      scale: 3                              # threshold / Barron c, in sigmas of the whitened residual; > 0
      barron_scaling: unit_curvature        # Barron only: unit_curvature (rho'(0) = 1, inliers keep 1/sigma^2) or paper (cost = the paper's zeta); unit_curvature, paper
  odometer_lever_arm_body_m: [0, 0, 0]      # the odometer's reference point (a car: mid rear axle, on the ground) in the body frame [m]
  keyframes_in_outages: true                # with a constraint on: a keyframe at each missing GNSS epoch, so the constraints bridge outages
# rfgo_node: outputs, queues, monitoring (frames are ROS parameters)
node:
  imu_output_decimation: 1                  # odometry/imu every this many IMU samples (1: IMU rate); >= 1
  imu_output_budget_samples_per_s: 200000   # IMU-rate outputs are thinned to integrate at most this many IMU samples per second (GNSS outage) [1/s]; > 0
  tf_at_imu_rate: false                     # TF at the IMU rate instead of the epoch rate
  path_max_poses: 2000                      # nav_msgs/Path length bound; >= 1
  path_min_spacing_m: 0.5                   # a path pose after moving this far [m]; >= 0
  use_datum: false                          # map_frame anchored at `datum` (else at the first fix)
  datum: [0, 0, 0]                          # ENU datum: latitude [deg], longitude [deg], height [m]
  imu_queue_size: 4000                      # IMU samples queued for the solver thread; >= 1
  epoch_queue_size: 50                      # GNSS epochs queued for the solver thread; >= 1
  navigation_queue_size: 2000               # ephemeris/ionosphere messages queued; >= 1
  input_warn_clear_after_s: 10              # an input WARN clears once the input was clean this long [s]; > 0
  ephemeris_wait_error_after_s: 30          # waiting this long for ephemerides after the first epoch is an ERROR [s]; > 0
# comparison baselines of rfgo_benchmark
baselines:
  # tightly coupled error-state EKF
  ekf:
    robust: false                           # re-weight the pseudoranges with robust.pseudorange (rfgo_benchmark sets it per row)
    iterations: 3                           # Gauss-Newton / reweighting passes of the update (1: classic EKF); [1, 50]
  # batch factor graph (offline)
  batch:
    max_iterations: 50                      # Levenberg-Marquardt iterations of the one batch solve; >= 1
    passes: 2                               # batch solves; the preintegrations are re-integrated at the new biases in between; [1, 10]
