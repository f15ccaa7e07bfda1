# How one satellite signal entered the latest solve (for plots, tests and rviz).
uint8 constellation            # RawObservation CONSTELLATION_*
uint8 prn
string signal_code

float32 elevation_deg          # [deg] at the estimated position
float32 azimuth_deg            # [deg] clockwise from north
float32 cn0_dbhz               # [dB-Hz]

# usage of this signal in the solve
uint8 USAGE_USED = 0
uint8 USAGE_BELOW_ELEVATION_MASK = 1
uint8 USAGE_BELOW_CN0_MASK = 2
uint8 USAGE_NO_EPHEMERIS = 3
uint8 USAGE_UNHEALTHY = 4
uint8 USAGE_REJECTED = 5       # rejected by a gate (e.g. a gross residual before the solve)
uint8 usage

float64 pseudorange_residual_m     # [m] measured - predicted at the solution
float64 pseudorange_sigma_m        # [m] 1-sigma from the variance model
float64 whitened_residual          # [-] residual / sigma
float64 robust_weight              # [-] rho'(s) of the robust loss at the solution, 1 = full weight
float64 doppler_residual_m_per_s   # [m/s] range-rate residual; NaN if Doppler not used

# carrier phase (carrier_phase.enabled)
string carrier_phase_continuity    # continuity check against the previous epoch: continuous, loss_of_lock, doppler_mismatch, ... ("" if not checked)
float64 carrier_phase_residual_m   # [m] TDCP residual at the solution; NaN without a TDCP factor
float64 carrier_phase_sigma_m      # [m] its 1-sigma
float64 carrier_phase_robust_weight  # [-] rho'(s) of the TDCP loss, 1 = full weight
