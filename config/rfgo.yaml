# rfgo configuration: every key with its default. rfgo_node (param `config_file`) and rfgo_replay (--config)
# read this same format (src/core/estimator/config_loader.cpp). Every key is optional; an unknown key, a wrong
# type or an out-of-range value is an error that names this file, the line and the key.

window_size: 20                 # keyframes in the sliding window (one per GNSS epoch); the oldest is marginalized
use_doppler: true               # Doppler (range-rate) factors

robust:
  # Loss on the whitened pseudorange residuals: l2, huber, cauchy, tukey, geman_mcclure, welsch, pseudo_huber,
  # barron. `scale` is in whitened units (sigmas); `alpha` is Barron's shape (2 = L2, 0 = Cauchy, -2 =
  # Geman-McClure, -inf = Welsch). Paper values: Barron alpha -0.75, c 1.2. barron_scaling: unit_curvature
  # (rho'(0) = 1, inliers keep their 1/sigma^2) or paper (the cost is exactly the paper's zeta(r, alpha, c)).
  pseudorange: {loss: barron, alpha: -0.75, scale: 1.2, barron_scaling: unit_curvature}
  doppler: {loss: huber, scale: 3.0}
  adaptive:
    enabled: false              # re-estimate alpha after each solve (Chebrolu et al. 2021)
    alpha_min: -4.0
    alpha_max: 2.0
    resolves: 1                 # extra solves per epoch with the new alpha
  downweight_threshold: 0.5     # robust weight below which a used signal counts as down-weighted

gnss:
  constellations: [GPS, GLONASS, Galileo, BeiDou, QZSS]
  elevation_mask_deg: 10
  minimum_cn0_dbhz: 0           # 0: no C/N0 mask
  ionosphere: true              # broadcast Klobuchar (GPS, BeiDou coefficients)
  troposphere: true             # Saastamoinen, standard atmosphere
  raim_fde: false               # chi-square RAIM FDE in single-point positioning
  # signal_priority: {G: [1C, 1W], C: [2I, 1I], E: [1C, 1X], R: [1C], J: [1C]}
  variance:                     # sigma^2 = a^2 + b^2/sin(E)^p + c^2 10^((C_ref - C/N0)/10) + URA^2 + ...
    constant_std_m: 0.3                 # a
    elevation_std_m: 0.3                # b
    elevation_exponent: 1.0             # p
    cn0_std_m: 1.0                      # c
    cn0_reference_dbhz: 45.0            # C_ref
    include_ephemeris_variance: true    # URA / SISA
    code_bias_std_m: 0.3
    ionosphere_model_fraction: 0.5
    troposphere_model_std_m: 0.3
    doppler_constant_std_m_per_s: 0.05
    doppler_elevation_std_m_per_s: 0.05
    doppler_cn0_std_m_per_s: 0.1
  ephemeris:
    allow_unhealthy: false
    require_transmitted: false  # real time: use only ephemerides transmitted before the epoch

imu:
  # noise_file: imu_noise.yaml  # keys as below (relative to this file); `noise` then overrides single keys
  noise:
    gyro_noise_density: 1.0e-3          # rad/s/sqrt(Hz)
    gyro_random_walk: 1.0e-5            # rad/s^2/sqrt(Hz)
    accel_noise_density: 1.0e-2         # m/s^2/sqrt(Hz)
    accel_random_walk: 1.0e-4           # m/s^3/sqrt(Hz)
    rate_hz: 100
  imu_to_body_rpy_deg: [0.0, 0.0, 0.0]  # IMU axes -> rfgo body (forward-left-up): R = Rz(y) Ry(p) Rx(r)
  antenna_lever_arm_body_m: [0.0, 0.0, 0.0]
  gravity_m_per_s2: 0                   # 0: WGS-84 normal gravity at the ENU origin

clock:
  bias_noise_density_m2_per_s: 0.1      # receiver clock random walk (two-state model)
  drift_noise_density_m2_per_s3: 0.1

solver:
  max_iterations: 10
  max_solver_time_s: 0.1
  linear_solver: sparse_normal_cholesky # or dense_schur, sparse_schur, dense_qr, dense_normal_cholesky
  threads: 1

initialization:
  minimum_satellites: 5
  minimum_speed_for_yaw_m_per_s: 2.0    # yaw from the Doppler velocity heading above this speed
  maximum_horizontal_std_m: 30.0
  raim_fde: false                       # RAIM FDE in the aligning fix
  static_alignment: true                # also align at rest (yaw fixed when the vehicle moves); false: wait for motion
  static_gyro_threshold_rad_per_s: 0.02
  static_accelerometer_std_m_per_s2: 0.3
  heading_fix_position_std_m: 10.0
  position_std_floor_m: 3.0
  velocity_std_m_per_s: 0.5
  roll_pitch_std_rad: 0.05
  yaw_std_floor_rad: 0.1
  accelerometer_bias_std_m_per_s2: 0.2
  gyro_bias_std_rad_per_s: 0.01

health:
  minimum_satellites_for_gnss_update: 1 # fewer: IMU-only propagation (DEGRADED)
  divergence_median_whitened_residual: 15.0
  divergence_epochs: 5
  maximum_speed_m_per_s: 120.0
  maximum_imu_gap_s: 1.0
  maximum_outage_s: 120.0
  clock_jump_threshold_m: 3000.0
  gross_error_threshold_m: 1000.0
