# rfgo configuration for walk_20250828_boulder (hand-held, open sky, real IMU at ~150 Hz, u-blox at 4 Hz).
# Same format as config/rfgo.yaml; keys not given keep their defaults.
# 10 s of keyframes at 4 Hz: the consumer IMU at near-datasheet noise needs the longer window to settle
# its biases (from rover.ubx: 2D 0.66 m and up 1.19 m RMSE with 40; 2D 0.66 m but up 3.81 m with 20; docs/gnss_ubx.md).
window_size: 40
use_doppler: true
robust:
  pseudorange: {loss: barron, alpha: -0.75, scale: 1.2}
gnss:
  # Every satellite of rover.ubx: its BeiDou observations are B3I (6I, D1 clock reference: no TGD), B1C, B2a.
  constellations: [GPS, Galileo, BeiDou]
  signal_priority: {C: [2I, 6I]}
  elevation_mask_deg: 10
imu:
  # Sensor axes relate to forward-right-down by roll 180, pitch 0, yaw -90 (data README); rfgo's body frame
  # is forward-left-up, so sensor -> body is a +90 deg yaw.
  imu_to_body_rpy_deg: [0.0, 0.0, 90.0]
  # The logger stamps the IMU from its start time plus the tick counter (no time pulse), so the stamps may run
  # off GPST. No offset is configured: a value fitted on this walk would be judged on the data it was fitted
  # to. With the carrier phase the TDCP residuals are consistent at 0 (median 5 mm, against 11 mm at the -0.5 s
  # a sweep of the pseudorange-only fusion had picked); the start-up acquisition (imu.time_offset_acquisition,
  # on by default) searches it from the data (docs/gnss_ubx.md).
  time_offset_s: 0.0
  # 5x the datasheet densities of the data README (gyro 0.0038 deg/s/rtHz = 6.63e-5 rad/s/rtHz, accel
  # 70 ug/rtHz = 6.87e-4 m/s^2/rtHz; bias instabilities 3.8e-5 deg/s^2/rtHz = 6.63e-7 rad/s^2/rtHz and
  # 7 ug/rtHz = 6.87e-5 m/s^3/rtHz), for the body motion and the scale/misalignment errors of a hand-held
  # consumer IMU.
  noise:
    gyro_noise_density: 3.32e-4
    gyro_random_walk: 3.32e-6
    accel_noise_density: 3.43e-3
    accel_random_walk: 3.43e-4
    rate_hz: 150
initialization:
  minimum_speed_for_yaw_m_per_s: 0.8
  # rover.nav (convbin) holds ephemerides for only 4 usable satellites; rover.ubx gives 16 on average.
  minimum_satellites: 4
