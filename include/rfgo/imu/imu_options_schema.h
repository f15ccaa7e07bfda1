#pragma once
/// @file imu_options_schema.h
/// The keys of the IMU noise model and of the preintegration (see common/options_schema.h). The noise keys
/// are those of an IMU noise file (imu::loadImuNoiseYaml) and of `imu.noise` in config/rfgo.yaml.

#include "rfgo/common/options_schema.h"
#include "rfgo/imu/imu_sample.h"
#include "rfgo/imu/preintegration.h"

namespace rfgo::imu {

template <typename Visitor>
void visit(Visitor& v, ImuNoiseParameters& o) {
  using schema::Range;
  v.number("gyro_noise_density", o.gyro_noise_density_rad_per_s_sqrt_hz, "angle random walk [rad/s/sqrt(Hz)]",
           Range::positive());
  v.number("gyro_random_walk", o.gyro_bias_random_walk_rad_per_s2_sqrt_hz, "gyro bias random walk [rad/s^2/sqrt(Hz)]",
           Range::positive());
  v.number("accel_noise_density", o.accel_noise_density_m_per_s2_sqrt_hz, "velocity random walk [m/s^2/sqrt(Hz)]",
           Range::positive());
  v.number("accel_random_walk", o.accel_bias_random_walk_m_per_s3_sqrt_hz,
           "accelerometer bias random walk [m/s^3/sqrt(Hz)]", Range::positive());
  v.number("rate_hz", o.rate_hz, "nominal sample rate [Hz]", Range::positive());
}

inline const schema::Choices<IntegrationScheme>& integrationSchemeChoices() {
  static const schema::Choices<IntegrationScheme> kChoices{{"midpoint", IntegrationScheme::kMidpoint},
                                                           {"euler", IntegrationScheme::kEuler}};
  return kChoices;
}

template <typename Visitor>
void visit(Visitor& v, PreintegrationOptions& o) {
  using schema::Range;
  v.choice("scheme", o.scheme, "integration scheme", integrationSchemeChoices());
  v.number("duplicate_tolerance_s", o.duplicate_tolerance_s, "samples closer than this to the newest are duplicates [s]",
           Range::positive());
  v.number("max_sample_interval_s", o.max_sample_interval_s, "longer intervals are counted as gaps [s]",
           Range::positive());
  v.number("repropagation_threshold_accelerometer_m_per_s2", o.repropagation_threshold_accelerometer_m_per_s2,
           "re-integrate when the accelerometer bias moved more [m/s^2]", Range::positive());
  v.number("repropagation_threshold_gyroscope_rad_per_s", o.repropagation_threshold_gyroscope_rad_per_s,
           "re-integrate when the gyro bias moved more [rad/s]", Range::positive());
}

}  // namespace rfgo::imu
