#pragma once
/// @file imu_sample.h
/// One IMU sample and the IMU noise model, shared by preintegration, the simulator and the estimator.

#include <Eigen/Core>

#include <string>

namespace rfgo::imu {

/// One IMU sample in the body frame (forward-left-up or whatever the sensor's axes are; the estimator
/// applies the configured body-to-IMU rotation before preintegration).
struct ImuSample {
  double time_s = 0.0;  ///< GPST seconds since the GPS epoch (GnssTime::gpsSeconds()), ~0.2 us resolution
  Eigen::Vector3d specific_force_m_per_s2 = Eigen::Vector3d::Zero();  ///< accelerometer output [m/s^2]
  Eigen::Vector3d angular_rate_rad_per_s = Eigen::Vector3d::Zero();   ///< gyroscope output [rad/s]
};

/// Continuous-time IMU noise, as from an Allan-variance analysis. All values are per axis, in SI units.
struct ImuNoiseParameters {
  double gyro_noise_density_rad_per_s_sqrt_hz = 1e-3;     ///< angle random walk [rad/s/sqrt(Hz)]
  double gyro_bias_random_walk_rad_per_s2_sqrt_hz = 1e-5;  ///< gyro bias random walk [rad/s^2/sqrt(Hz)]
  double accel_noise_density_m_per_s2_sqrt_hz = 1e-2;     ///< velocity random walk [m/s^2/sqrt(Hz)]
  double accel_bias_random_walk_m_per_s3_sqrt_hz = 1e-4;   ///< accel bias random walk [m/s^3/sqrt(Hz)]
  double rate_hz = 100.0;                                   ///< nominal sample rate [Hz]
};

/// Reads an IMU noise YAML with the keys gyro_noise_density, gyro_random_walk, accel_noise_density,
/// accel_random_walk (and optionally rate_hz), as in UrbanNav's xsens_imu_noise.yaml.
/// The keys are defined once in imu_options_schema.h. Throws rfgo::InputError naming the file, the line and
/// the missing, malformed, out-of-range or unknown key.
ImuNoiseParameters loadImuNoiseYaml(const std::string& path);

}  // namespace rfgo::imu
