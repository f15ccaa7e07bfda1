# rfgo_sim scenario: a receiver standing still for 10 minutes under open sky (a static start that never
# moves): GPS + Galileo + BeiDou at 1 Hz, 100 Hz MEMS IMU. The estimator must fuse it from the first
# epochs (roll/pitch from gravity, yaw unknown, zero-velocity constraints), not wait for motion.
name: static
seed: 3
start: {gps_week: 2300, gps_tow_s: 352800}
origin: {lat_deg: 22.3193, lon_deg: 114.1694, height_m: 10.0}
initial_heading_deg: 35
ground_truth_rate_hz: 10
route:
  antenna_height_m: 1.5
  segments:
    - stop: 600
imu:
  rate_hz: 100
  noise_yaml: imu_noise_mems.yaml
  initial_gyro_bias_std_deg_per_s: 0.05
  initial_accel_bias_std_m_per_s2: 0.03
gnss:
  rate_hz: 1
  constellations: [GPS, Galileo, BeiDou]
  errors:
    elevation_mask_deg: 5
    pseudorange_noise_std_m: 0.5
    multipath_std_m: 0.8
