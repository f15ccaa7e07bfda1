#pragma once
/// Helpers shared by the unit tests and the rostests: where the real datasets and the built tools are, a
/// per-process scratch folder, and simulate(), which runs rfgo_sim.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>

namespace rfgo::test {

/// The shared real-data folder: $RFGO_DATA, or else ../shared/data next to the source tree.
/// Empty when neither exists.
inline std::filesystem::path sharedDataDirectory() {
  if (const char* from_environment = std::getenv("RFGO_DATA"); from_environment && *from_environment) {
    return std::filesystem::path(from_environment);
  }
  const std::filesystem::path beside_repo = std::filesystem::path(RFGO_SOURCE_DIR) / ".." / "shared" / "data";
  if (std::filesystem::is_directory(beside_repo)) return std::filesystem::canonical(beside_repo);
  return {};
}

/// Path of a file in the shared data folder, or empty if it is not there.
inline std::filesystem::path sharedDataFile(const std::string& relative_path) {
  const std::filesystem::path directory = sharedDataDirectory();
  if (directory.empty()) return {};
  const std::filesystem::path file = directory / relative_path;
  return std::filesystem::exists(file) ? file : std::filesystem::path();
}

/// A built rfgo tool (rfgo_spp, rfgo_sim, ...).
inline std::filesystem::path toolPath(const std::string& tool_name) {
  return std::filesystem::path(RFGO_TOOL_DIR) / tool_name;
}

/// A folder of this test process, <temp>/rfgo_test_<pid>/<name>, created if missing.
inline std::filesystem::path scratchDirectory(const std::string& name) {
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("rfgo_test_" + std::to_string(::getpid())) / name;
  std::filesystem::create_directories(directory);
  return directory;
}

/// What rfgo_sim is asked for besides the scenario; each field is one of its flags, unset: the tool's default.
struct SimulateOptions {
  std::optional<std::uint32_t> seed;  ///< --seed: every random stream derives from it (default: the scenario's; 1)
  std::string noise_yaml;             ///< --noise-yaml (reference-IMU mode): the IMU noise densities
  std::optional<double> imu_rate_hz;  ///< --rate-hz (reference-IMU mode): IMU rate [Hz] (default 100)
  std::string run_name;               ///< non-empty: a run of its own, in its own folder, beside the usual one
};

/// What rfgo_sim wrote (docs/formats.md) and how it ran.
struct SimulatedDataset {
  std::filesystem::path scenario_file;     ///< the scenario YAML; empty in reference-IMU mode
  std::filesystem::path directory;         ///< the output folder
  std::filesystem::path observation_file;  ///< <scenario>.obs (RINEX 3.04); empty in reference-IMU mode
  std::filesystem::path navigation_file;   ///< <scenario>.nav; empty in reference-IMU mode
  std::filesystem::path imu_file;          ///< imu.csv
  std::filesystem::path truth_file;        ///< ground_truth.csv (the fitted reference in reference-IMU mode)
  std::filesystem::path gnss_truth_file;   ///< gnss_truth.csv, one row per observation; empty in reference-IMU mode
  std::filesystem::path log_file;          ///< rfgo_sim's standard output and error
  std::string command;                     ///< the command that ran
  int exit_status = -1;                    ///< std::system's result, 0 on success

  bool ok() const { return exit_status == 0; }
  /// The command and its log, for a failure message.
  std::string describe() const {
    std::ifstream log(log_file);
    std::ostringstream text;
    text << command << " exited with " << exit_status << ":\n" << log.rdbuf();
    return text.str();
  }
};

namespace detail {

/// Runs rfgo_sim with `arguments` into a folder of this process named after `name` and the arguments; a
/// folder that a successful run with the same arguments wrote (its file simulated_by.txt holds the command)
/// is used again instead. Removing the folder makes the next call simulate again.
inline SimulatedDataset runSimulator(const std::string& name, const std::string& arguments) {
  char arguments_hash[17];
  std::snprintf(arguments_hash, sizeof arguments_hash, "%016zx", std::hash<std::string>{}(arguments));
  SimulatedDataset dataset;
  dataset.directory = scratchDirectory("simulated") / (name + "_" + arguments_hash);
  dataset.log_file = dataset.directory / "rfgo_sim.log";
  dataset.imu_file = dataset.directory / "imu.csv";
  dataset.truth_file = dataset.directory / "ground_truth.csv";
  dataset.command = toolPath("rfgo_sim").string() + arguments + " --output-dir " + dataset.directory.string();
  const std::filesystem::path stamp = dataset.directory / "simulated_by.txt";
  std::ifstream previous(stamp);
  std::string previous_command;
  if (std::getline(previous, previous_command) && previous_command == dataset.command) {
    dataset.exit_status = 0;
    return dataset;
  }
  std::filesystem::remove_all(dataset.directory);
  std::filesystem::create_directories(dataset.directory);
  dataset.exit_status = std::system((dataset.command + " > " + dataset.log_file.string() + " 2>&1").c_str());
  if (dataset.ok()) std::ofstream(stamp) << dataset.command << "\n";
  return dataset;
}

}  // namespace detail

/// Simulates a scenario with rfgo_sim once per test process and set of options: `scenario` is a name of
/// config/sim (open_sky, urban_canyon, tunnel_outage, static, ...) or the path of a scenario YAML, whose
/// file name is its `name:` (the output files are named after it). Later calls with the same scenario and
/// options return the same folder, as long as it is there. Never fails the test itself: check ok().
inline SimulatedDataset simulate(const std::string& scenario, const SimulateOptions& options = {}) {
  const bool is_file = scenario.find('/') != std::string::npos;
  const std::filesystem::path file =
      is_file ? std::filesystem::path(scenario)
              : std::filesystem::path(RFGO_SOURCE_DIR) / "config" / "sim" / (scenario + ".yaml");
  const std::string name = file.stem().string();
  std::string arguments = " --scenario " + file.string();
  if (options.seed) arguments += " --seed " + std::to_string(*options.seed);
  SimulatedDataset dataset =
      detail::runSimulator(options.run_name.empty() ? name : name + "_" + options.run_name, arguments);
  dataset.scenario_file = file;
  dataset.observation_file = dataset.directory / (name + ".obs");
  dataset.navigation_file = dataset.directory / (name + ".nav");
  dataset.gnss_truth_file = dataset.directory / "gnss_truth.csv";
  return dataset;
}

/// Removes a dataset's folder, and the scratch folders above it once they are empty (the next simulate() of
/// the same scenario and options simulates again).
inline void removeSimulatedDataset(const SimulatedDataset& dataset) {
  std::filesystem::remove_all(dataset.directory);
  std::error_code not_empty;  // the folders above stay while they hold anything else
  std::filesystem::remove(dataset.directory.parent_path(), not_empty);
  std::filesystem::remove(dataset.directory.parent_path().parent_path(), not_empty);
}

/// rfgo_sim's reference-IMU mode: a synthetic IMU (imu.csv) and the fitted truth (ground_truth.csv) for a
/// recorded trajectory, `reference` as rfgo_sim takes it ("span:<file>", "tum:<file>", ...). Once per test
/// process and set of options, as simulate().
inline SimulatedDataset simulateReferenceImu(const std::string& reference, const SimulateOptions& options = {}) {
  std::string arguments = " --reference-imu " + reference;
  if (!options.noise_yaml.empty()) arguments += " --noise-yaml " + options.noise_yaml;
  if (options.imu_rate_hz) arguments += " --rate-hz " + std::to_string(*options.imu_rate_hz);
  if (options.seed) arguments += " --seed " + std::to_string(*options.seed);
  const std::string name = "reference_imu_" + std::filesystem::path(reference).stem().string();
  return detail::runSimulator(options.run_name.empty() ? name : name + "_" + options.run_name, arguments);
}

}  // namespace rfgo::test

/// Skips the current test with a visible message when a shared data file is missing.
#define RFGO_REQUIRE_SHARED_DATA(variable, relative_path)                                           \
  const std::filesystem::path variable = ::rfgo::test::sharedDataFile(relative_path);                 \
  if (variable.empty()) {                                                                             \
    GTEST_SKIP() << "shared data file " << (relative_path)                                           \
                 << " not found (set RFGO_DATA or place the data at ../shared/data)";                \
  }
