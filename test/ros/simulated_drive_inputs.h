#pragma once
/// The inputs of a simulated drive (rfgo_sim, run by test::simulate) read back for a test node to publish:
/// observations, navigation data, IMU samples, wheel speeds and the truth. The simulator's folder is removed afterwards.
#include <string>
#include <vector>

#include "rfgo/eval/trajectory_io.h"
#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/vehicle/wheel_speed_csv.h"
#include "test_support.h"

namespace rfgo::test {

struct SimulatedDriveInputs {
  std::string failure;  ///< why the simulation failed; empty when it ran
  gnss::RinexObservationFile observations;
  gnss::RinexNavigationReadResult navigation;
  std::vector<imu::ImuSample> samples;
  eval::Trajectory truth;
  std::vector<vehicle::WheelSpeedSample> wheel_speed;  ///< wheel_speed.csv
};

inline SimulatedDriveInputs loadSimulatedDrive(const std::string& scenario) {
  SimulatedDriveInputs inputs;
  const SimulatedDataset simulated = simulate(scenario);
  if (!simulated.ok()) {
    inputs.failure = simulated.describe();
    return inputs;
  }
  inputs.observations = gnss::readRinexObservationFile(simulated.observation_file.string());
  inputs.navigation = gnss::readRinexNavigation(simulated.navigation_file.string());
  InputReport report;
  inputs.samples = imu::readImuCsv(simulated.imu_file.string(), &report);
  inputs.truth = eval::readRfgoTrajectoryCsv(simulated.truth_file.string(), &report);
  inputs.wheel_speed = vehicle::readWheelSpeedCsv((simulated.directory / "wheel_speed.csv").string(), &report);
  removeSimulatedDataset(simulated);
  return inputs;
}

}  // namespace rfgo::test
