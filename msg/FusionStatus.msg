# Per-epoch status of the fusion, published after every solve.
std_msgs/Header header         # stamp: the GNSS epoch (ROS time); frame_id: the local ENU frame

# estimator state
uint8 STATE_WAITING_FOR_EPHEMERIS = 0
uint8 STATE_ALIGNING = 1          # collecting GNSS/IMU to align roll, pitch, yaw
uint8 STATE_RUNNING = 2
uint8 STATE_DEGRADED = 3          # running on IMU only, or with too few satellites
uint8 STATE_REINITIALIZING = 4    # divergence detected, re-aligning
uint8 state
string state_reason            # human-readable cause of the current state

# the solve
float64 solve_time_s           # [s] wall time of the Ceres solve (the covariance excluded)
float64 covariance_time_s      # [s] wall time of the newest keyframe's marginal covariance (0: not computed)
uint16 iterations              # Ceres iterations
float64 initial_cost           # Ceres cost before the solve
float64 final_cost             # Ceres cost after the solve
bool converged                 # Ceres reported convergence (not just the iteration or time limit)

# the window
uint16 window_keyframes        # keyframes in the sliding window
float64 window_span_s          # [s] time from the oldest to the newest keyframe

# satellites
uint16 satellites_received     # signals in the epoch
uint16 satellites_used         # signals with a factor in the solve
uint16 satellites_downweighted # used signals whose robust weight fell below the down-weight threshold
uint16 carrier_phases_used     # time-differenced carrier-phase factors to the previous epoch (carrier_phase.enabled)
uint16 cycle_slips_detected    # phase pairs refused by a cycle-slip check (loss of lock, Doppler, dual-frequency)

# robust loss
string loss_name               # "barron", "l2", "huber", "cauchy", "tukey", ...
float64 robust_alpha           # [-] Barron shape alpha (NaN for other losses)
float64 robust_scale           # [-] scale c in whitened units (scale_mixture: the line-of-sight sigma)
float64 robust_inlier_share    # [-] scale_mixture (adaptive): line-of-sight share of the residuals; NaN otherwise
float64 robust_outlier_scale   # [-] scale_mixture (adaptive): sigma of the outlier component, whitened units; NaN otherwise

# the estimate at the epoch
float64[3] position_std_enu_m  # [m] 1-sigma in East, North, Up from the window's marginal covariance; NaN if not computed

# covariance and time offset (EpochSolution)
bool covariance_valid          # the marginal covariance of the newest keyframe was computed
float64 pseudorange_variance_factor  # [-] >= 1: the window's pseudorange residuals are sqrt(this) wider than their variance model, and the covariance was scaled by it (covariance.pseudorange_variance_factor); NaN if none
float64 horizontal_protection_level_m  # [m] HPL at the configured integrity risk (protection_levels); NaN if none
float64 vertical_protection_level_m    # [m] VPL; NaN if none
bool protection_level_alert    # a protection level exceeds its alert limit
float64 horizontal_protection_level_fault_free_m  # [m] HPL's fault-free part (k sigma_major); NaN if none
string protection_level_satellites  # the satellites ("G05", "G05+C12") whose undetected bias sets the rest of HPL; "" if none
float64 protection_level_satellite_bias_m  # [m] the size of that bias (norm over the satellites); NaN if none
float64 imu_time_offset_s      # [s] IMU-GNSS time offset in use (configured or estimated online)
bool imu_time_offset_estimated # imu_time_offset_s is an online estimate
float64 imu_time_offset_std_s  # [s] 1-sigma of the start-up acquisition's offset; NaN when it found none
uint8 TIME_OFFSET_OFF = 0              # imu.time_offset_acquisition.enabled false
uint8 TIME_OFFSET_SEARCHING = 1        # recording; the configured offset in use meanwhile
uint8 TIME_OFFSET_APPLIED = 2          # found and applied (the estimator restarted with it)
uint8 TIME_OFFSET_CONFIRMED = 3        # found within significance_sigmas of the configured offset
uint8 TIME_OFFSET_KEPT_CONFIGURED = 4  # no motion, flat or ambiguous correlation: the configured offset kept
uint8 time_offset_acquisition_state
string time_offset_acquisition # what the acquisition found, or why it kept the configured offset
string imu_mounting            # the mounting check: confirmed, wrong (with the imu_to_body_rpy_deg to use) or applied

# vehicle constraints (section vehicle:)
bool wheel_speed_used          # the epoch's keyframe has a wheel-speed factor
bool non_holonomic_used        # ... a non-holonomic constraint
float64 odometer_scale         # [-] estimated odometer scale (true = scale * measured); NaN without the wheel speed
float64 wheel_speed_residual_m_per_s   # [m/s] forward speed minus scale * measured at the solution; NaN if unused
float64 lateral_velocity_m_per_s       # [m/s] lateral velocity at the odometer at the solution; NaN if unused

# the node (rfgo_node)
bool imu_only                  # an IMU-only output (GNSS gap), not a processed epoch
float64 latency_s              # [s] wall time from the epoch's arrival at the node to this output; NaN for IMU-only outputs
uint64 imu_samples_dropped     # IMU samples dropped so far (queue full, out of order, duplicate, rejected time jump)
uint64 epochs_dropped          # GNSS epochs dropped so far (queue full, late, duplicate, mis-stamped)

SatelliteResidual[] residuals
