#pragma once
/// Test helpers for replaying a simulated dataset (test_support.h: SimulatedDataset) the way the scenario tests
/// do: config/sim_drive.yaml's estimator options, the dataset's files as replay inputs, and the solutions scored
/// against the simulator's truth on its 1 s grid (the 1 Hz solutions against the 10 Hz ground truth).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rfgo/app/configuration_loader.h"
#include "rfgo/app/offline_replay.h"
#include "rfgo/app/solution_trajectory.h"
#include "rfgo/eval/error_metrics.h"
#include "rfgo/eval/trajectory_io.h"
#include "test_support.h"

namespace rfgo::test {

/// The estimator options of config/sim_drive.yaml, the configuration of the simulated drives.
inline estimator::EstimatorOptions simulatedDriveOptions() {
  return app::loadRfgoConfiguration((std::filesystem::path(RFGO_SOURCE_DIR) / "config" / "sim_drive.yaml").string())
      .estimator;
}

/// The dataset's observation, navigation and IMU files; with `wheel_speed`, its wheel_speed.csv too.
inline app::ReplayInputs replayInputsOf(const SimulatedDataset& dataset, bool wheel_speed = false) {
  app::ReplayInputs inputs;
  inputs.observation_path = dataset.observation_file.string();
  inputs.navigation_paths = {dataset.navigation_file.string()};
  inputs.imu_path = dataset.imu_file.string();
  if (wheel_speed) inputs.wheel_speed_path = (dataset.directory / "wheel_speed.csv").string();
  return inputs;
}

/// `solutions` (named `name`) matched to the dataset's ground truth on its 1 s grid, from `score_from` on.
inline eval::MatchResult matchToTruth(const SimulatedDataset& dataset, const std::vector<estimator::EpochSolution>& solutions,
                                      const std::string& name = "run",
                                      std::optional<gnss::GnssTime> score_from = std::nullopt) {
  InputReport report;
  const eval::Trajectory truth = eval::readRfgoTrajectoryCsv(dataset.truth_file.string(), &report);
  eval::MatchOptions options;
  options.reference_step_s = 1.0;
  options.start_time = score_from;
  return eval::matchToReference(app::toTrajectory(solutions, name), truth, options);
}

}  // namespace rfgo::test
