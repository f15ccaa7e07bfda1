#pragma once
// rfgo_benchmark's command line.
#include <string>
#include <vector>

#include "rfgo/robust/grid_search.h"

namespace rfgo::tools {

struct BenchmarkArguments {
  std::string observation_path, ubx_path, imu_path, reference, config_path, scenario_path, output_dir = "benchmark";
  std::string wheel_speed_path;  ///< --wheel-speed (or the scenario's wheel_speed.csv): adds the vehicle rows
  std::vector<std::string> navigation_paths;
  double start_tow_s = -1.0, end_tow_s = -1.0, tolerance_s = 0.05, reference_step_s = 0.0;
  bool remove_mean_offset = false, batch = true, plots = true, grid_search = false, quiet = false;
  std::vector<std::string> methods;       ///< only these rows (names as in the tables); empty: all
  std::string title = "rfgo benchmark", data_description, plot_script;
  robust::GridSearchOptions grid;
  std::size_t shard_part = 1, shard_parts = 1;   ///< --shard K/N: the K-th of N parts of the grid
  std::vector<std::string> merge_grid_paths;     ///< --merge-grid: part files, or folders holding them
  int threads = 2;                        ///< grid search workers
  int window_size = 0;                    ///< > 0: overrides window_size of the configuration
  std::string command_line;
};

extern const char* kBenchmarkUsage;

/// Throws std::runtime_error on a bad option; returns false for --help.
bool parseBenchmarkArguments(int argc, char** argv, BenchmarkArguments* arguments);

}  // namespace rfgo::tools
