#pragma once
// A short simulated open-sky drive for the baseline tests (made by rfgo_sim at test time, nothing stored).
#include <filesystem>
#include <fstream>
#include <string>

#include "test_support.h"

namespace rfgo::test {

/// Writes a 75 s scenario (5 s stop, straight, turn, straight; GPS + Galileo + BeiDou, 1 Hz, 100 Hz IMU) into
/// a scratch folder named after `tag` and simulates it (simulate()): short_drive.obs, .nav, imu.csv,
/// ground_truth.csv, and the scenario file as `scenario_file`.
inline SimulatedDataset simulateShortDrive(const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path directory = scratchDirectory("short_drive_" + tag);
  const fs::path noise = fs::path(RFGO_SOURCE_DIR) / "config" / "sim" / "imu_noise_mems.yaml";
  std::ofstream(directory / "short_drive.yaml") << R"(name: short_drive
seed: 3
start: {gps_week: 2300, gps_tow_s: 352800}
origin: {lat_deg: 22.3193, lon_deg: 114.1694, height_m: 10.0}
initial_heading_deg: 35
ground_truth_rate_hz: 10
route:
  max_acceleration_m_per_s2: 1.5
  max_deceleration_m_per_s2: 2.0
  max_lateral_acceleration_m_per_s2: 2.5
  transition_length_m: 10
  antenna_height_m: 1.5
  segments:
    - stop: 5
    - straight: {length_m: 300, speed_kmh: 45}
    - turn: {angle_deg: 90, radius_m: 25, speed_kmh: 30}
    - straight: {length_m: 300, speed_kmh: 50}
imu:
  rate_hz: 100
  noise_yaml: )" << noise.string() << R"(
  initial_gyro_bias_std_deg_per_s: 0.05
  initial_accel_bias_std_m_per_s2: 0.03
gnss:
  rate_hz: 1
  constellations: [GPS, Galileo, BeiDou]
  errors:
    elevation_mask_deg: 5
    pseudorange_noise_std_m: 0.5
    multipath_std_m: 0.8
)";
  const SimulatedDataset dataset = simulate((directory / "short_drive.yaml").string());
  EXPECT_TRUE(dataset.ok()) << dataset.describe();
  return dataset;
}

}  // namespace rfgo::test
