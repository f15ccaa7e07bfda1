# rfgo configuration for the datasets rfgo_sim generates (config/sim/*.yaml): the simulated IMU is in a
# forward-left-up body frame at 100 Hz with the noise of config/sim/imu_noise_mems.yaml, the
# trajectory point is both IMU and antenna (no lever arm), GNSS is GPS + Galileo + BeiDou at 1 Hz.
window_size: 20
use_doppler: true
robust:
  pseudorange: {loss: barron, alpha: -0.75, scale: 1.2}
gnss:
  constellations: [GPS, Galileo, BeiDou]
  elevation_mask_deg: 10
  variance:
    # The simulated satellites follow their broadcast ephemerides exactly: no URA/SISA term.
    include_ephemeris_variance: false
# The simulator's broadcast-model errors are a third of what the variance model budgets for them (its ionosphere
# residual is 15 % of the Klobuchar delay against ionosphere_model_fraction 0.5, its zenith troposphere residual
# 5 cm against 0.3 m). Counted as errors that persist over the window and the prior, that budget would make the
# simulated open sky three times too cautious in sigma, so the simulated drives keep the independent-error model
# for it (config/sim/open_sky_atmosphere.yaml simulates the budgeted size instead).
covariance:
  persistent_satellite_errors: false
imu:
  noise_file: sim/imu_noise_mems.yaml
  imu_to_body_rpy_deg: [0.0, 0.0, 0.0]   # rfgo_sim writes its IMU in rfgo's forward-left-up body frame
# rfgo_sim's car: the odometer (wheel_speed.csv) beneath the trajectory point. The vehicle constraints stay off
# (vehicle.non_holonomic.enabled, vehicle.wheel_speed.enabled or rfgo_replay --wheel-speed turn them on).
vehicle:
  odometer_lever_arm_body_m: [0.0, 0.0, -1.5]
