# rfgo configuration for UrbanNav HK 2019-04-28 TST: u-blox M8T GPS + BeiDou at 1 Hz with the SYNTHETIC IMU
# that `rfgo_sim --reference-imu` derives from the SPAN reference (forward-left-up, 100 Hz, Xsens MTi-10 noise).
window_size: 20
use_doppler: true
robust:
  pseudorange: {loss: barron, alpha: -0.75, scale: 1.2}
gnss:
  constellations: [GPS, BeiDou]
  elevation_mask_deg: 10
imu:
  noise: {gyro_noise_density: 1.0270904839480961e-02, gyro_random_walk: 9.1355383994881894e-05,
          accel_noise_density: 1.1197412605492375e-02, accel_random_walk: 1.1751767903346351e-04, rate_hz: 100}
  imu_to_body_rpy_deg: [0.0, 0.0, 0.0]   # the synthetic IMU is in rfgo's forward-left-up body frame
