// rfgo_benchmark: the paper's comparison in one command (see --help and docs/benchmark.md).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "benchmark_arguments.h"
#include "rfgo/app/benchmark_grid_search.h"
#include "rfgo/app/benchmark_grid_table.h"
#include "rfgo/app/benchmark_methods.h"
#include "rfgo/app/benchmark_report.h"
#include "rfgo/common/input_report_warnings.h"
#include "rfgo/app/configuration_loader.h"
#include "rfgo/eval/report.h"
#include "rfgo/eval/trajectory_source.h"
#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/gnss/ubx/ubx_log_reader.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/vehicle/wheel_speed_csv.h"

namespace fs = std::filesystem;
using namespace rfgo;

namespace {

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

fs::path executableDirectory() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path(".") : self.parent_path();
}

std::string plotScript(const tools::BenchmarkArguments& arguments) {
  if (!arguments.plot_script.empty()) return arguments.plot_script;
  if (const char* from_environment = std::getenv("RFGO_BENCHMARK_PLOT_SCRIPT"); from_environment && *from_environment) {
    return from_environment;
  }
#ifdef RFGO_BENCHMARK_PLOT_SCRIPT_DEFAULT
  return RFGO_BENCHMARK_PLOT_SCRIPT_DEFAULT;
#else
  return "rfgo_benchmark_plots.py";
#endif
}

std::string machineDescription() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  std::ifstream loadavg("/proc/loadavg");
  double load1 = 0.0;
  loadavg >> load1;
  std::ostringstream text;
  text << model << ", " << std::thread::hardware_concurrency() << " logical CPUs (shared), load average " << load1
       << " at the start of the run";
  return text.str();
}

/// rfgo_sim makes the scenario's data in DIR/sim; fills the input paths and the reference.
void simulateScenario(tools::BenchmarkArguments* arguments) {
  const fs::path directory = fs::path(arguments->output_dir) / "sim";
  const std::string command = (executableDirectory() / "rfgo_sim").string() + " --scenario " +
                              shellQuote(arguments->scenario_path) + " --output-dir " + shellQuote(directory.string()) +
                              " >/dev/null";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("rfgo_sim failed: " + command);
  for (const fs::directory_entry& entry : fs::directory_iterator(directory)) {
    if (entry.path().extension() == ".obs") arguments->observation_path = entry.path().string();
    if (entry.path().extension() == ".nav") arguments->navigation_paths.push_back(entry.path().string());
  }
  arguments->imu_path = (directory / "imu.csv").string();
  if (arguments->wheel_speed_path.empty()) arguments->wheel_speed_path = (directory / "wheel_speed.csv").string();
  if (arguments->reference.empty()) arguments->reference = "rfgo:" + (directory / "ground_truth.csv").string();
  if (arguments->reference_step_s <= 0.0) arguments->reference_step_s = 1.0;
  if (arguments->observation_path.empty() || arguments->navigation_paths.empty()) {
    throw std::runtime_error("rfgo_sim wrote no .obs/.nav into " + directory.string());
  }
}

app::BenchmarkData loadData(const tools::BenchmarkArguments& arguments, const gnss::ubx::UbxStreamDecoderOptions& ubx_decoder,
                            double* start_s, double* end_s) {
  app::BenchmarkData data;
  data.observation_path = arguments.observation_path;
  data.navigation_paths = arguments.navigation_paths;
  for (const std::string& path : arguments.navigation_paths) data.navigation.merge(gnss::readRinexNavigation(path).data);
  std::vector<gnss::ObservationEpoch> epochs;
  if (!arguments.ubx_path.empty()) {
    gnss::ubx::UbxLogReadOptions ubx_options;
    ubx_options.decoder = ubx_decoder;
    gnss::ubx::UbxLogContent log = gnss::ubx::readUbxLog(arguments.ubx_path, ubx_options);
    warnAboutInput(std::cerr, "rfgo_benchmark", log.report, "UBX records");
    data.navigation.merge(log.navigation);
    epochs = std::move(log.epochs);
    std::cerr << gnss::ubx::summarizeUbxLog(log);
  } else {
    gnss::RinexObservationFile observations = gnss::readRinexObservationFile(arguments.observation_path);
    warnAboutInput(std::cerr, "rfgo_benchmark", observations.report, "observation epochs");
    epochs = std::move(observations.epochs);
  }
  const int week = epochs.empty() ? 0 : epochs.front().time.gpsWeek();
  *start_s = arguments.start_tow_s >= 0.0 ? gnss::GnssTime::fromGpsWeekSeconds(week, arguments.start_tow_s).gpsSeconds() : -1e300;
  *end_s = arguments.end_tow_s >= 0.0 ? gnss::GnssTime::fromGpsWeekSeconds(week, arguments.end_tow_s).gpsSeconds() : 1e300;
  for (gnss::ObservationEpoch& epoch : epochs) {
    const double t = epoch.time.gpsSeconds();
    if (t >= *start_s && t <= *end_s) data.epochs.push_back(std::move(epoch));
  }
  InputReport imu_report;
  data.imu_samples = imu::readImuCsv(arguments.imu_path, &imu_report);
  warnAboutInput(std::cerr, "rfgo_benchmark", imu_report, "IMU rows");
  if (!arguments.wheel_speed_path.empty()) {
    InputReport wheel_report;
    data.wheel_speed = vehicle::readWheelSpeedCsv(arguments.wheel_speed_path, &wheel_report);
    warnAboutInput(std::cerr, "rfgo_benchmark", wheel_report, "wheel-speed rows");
  }
  if (data.epochs.empty()) throw std::runtime_error("no observation epoch in the span");
  return data;
}

app::MethodProgress progressBar(const std::string& name, bool quiet) {
  const bool terminal = isatty(STDERR_FILENO) != 0;
  return [name, quiet, terminal, last = -1](std::size_t done, std::size_t total) mutable {
    if (quiet || total == 0) return;
    const int percent = static_cast<int>(100 * done / total);
    if (percent == last || (!terminal && percent % 25 != 0)) return;
    last = percent;
    std::fprintf(stderr, terminal ? "\r%-14s [%-40s] %3d%% %zu/%zu" : "%-14s [%-40s] %3d%% %zu/%zu\n", name.c_str(),
                 std::string(percent * 40 / 100, '#').c_str(), percent, done, total);
    if (terminal && done == total) std::fprintf(stderr, "\n");
  };
}

void plot(const tools::BenchmarkArguments& arguments, const std::string& mode) {
  const std::string command = "/usr/bin/python3 " + shellQuote(plotScript(arguments)) + " " + mode + " --input-dir " +
                              shellQuote(arguments.output_dir) + " --title " + shellQuote(arguments.title);
  if (std::system(command.c_str()) != 0) throw std::runtime_error("plotting failed: " + command);
}

/// grid.csv and grid_summary.txt (also on stdout) of a whole grid, then the heat map.
int writeGridResults(const tools::BenchmarkArguments& arguments, const app::GridSearchRun& grid) {
  const fs::path directory(arguments.output_dir);
  std::ofstream csv(directory / "grid.csv");
  app::writeGridCsv(csv, grid.points);
  csv.close();
  std::ostringstream summary;
  app::writeGridSummary(summary, grid);
  std::ofstream(directory / "grid_summary.txt") << summary.str();
  std::cout << summary.str();
  if (arguments.plots) plot(arguments, "grid");
  return grid.selection.found ? 0 : 1;
}

int runGrid(const tools::BenchmarkArguments& arguments, const app::BenchmarkData& data, const estimator::EstimatorOptions& options,
            const eval::Trajectory* reference, const eval::MatchOptions& match) {
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const app::GridShard shard{arguments.shard_part, arguments.shard_parts};
  // Every finished point is appended to grid_partial.csv at once (a long search can be inspected while it runs).
  const std::string partial_name = shard.whole() ? "grid_partial.csv" : "grid_partial_" + std::to_string(shard.part) + "_of_" +
                                                                            std::to_string(shard.parts) + ".csv";
  std::ofstream partial(fs::path(arguments.output_dir) / partial_name);
  partial << "alpha,scale,mean_squared_residual_m2,rmse_2d_m\n";
  const auto progress = [&](std::size_t done, std::size_t total, const app::GridPointResult& p) {
    partial << p.alpha << "," << p.scale << "," << p.mean_squared_residual_m2 << "," << p.rmse_2d_m << std::endl;
    if (arguments.quiet) return;
    std::fprintf(stderr, terminal ? "\rgrid search: %zu/%zu points" : "grid search: %zu/%zu points\n", done, total);
    if (terminal && done == total) std::fprintf(stderr, "\n");
  };
  const app::GridSearchRun grid =
      app::runGridSearch(data, options, arguments.grid, reference, match, arguments.threads, progress, shard);
  std::printf("grid search: %zu points on %d threads in %.1f s (%d failed)\n", grid.points.size(), arguments.threads,
              grid.wall_time_s, grid.selection.failed);
  std::fflush(stdout);
  if (shard.whole()) return writeGridResults(arguments, grid);
  const fs::path part_path = fs::path(arguments.output_dir) / app::gridShardFileName(shard);
  std::ofstream part(part_path);
  app::writeGridShardCsv(part, grid, shard, arguments.grid);
  std::printf("wrote part %zu/%zu: %s (merge the parts with --merge-grid)\n", shard.part, shard.parts, part_path.c_str());
  return 0;
}

/// --merge-grid: the part files (or the grid_shard_*.csv of each folder) into the whole grid's results.
int mergeGrid(const tools::BenchmarkArguments& arguments) {
  std::vector<std::string> paths;
  for (const std::string& given : arguments.merge_grid_paths) {
    if (!fs::is_directory(given)) {
      paths.push_back(given);
      continue;
    }
    std::vector<std::string> in_folder;
    for (const fs::directory_entry& entry : fs::directory_iterator(given)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("grid_shard_", 0) == 0 && entry.path().extension() == ".csv") in_folder.push_back(entry.path().string());
    }
    if (in_folder.empty()) throw std::runtime_error("--merge-grid: no grid_shard_*.csv in " + given);
    std::sort(in_folder.begin(), in_folder.end());
    paths.insert(paths.end(), in_folder.begin(), in_folder.end());
  }
  std::vector<app::GridShardFile> parts;
  for (const std::string& path : paths) parts.push_back(app::readGridShardCsv(path));
  const app::GridSearchRun grid = app::mergeGridShards(parts);
  std::printf("merged %zu parts: %zu points (%d failed)\n", parts.size(), grid.points.size(), grid.selection.failed);
  return writeGridResults(arguments, grid);
}

}  // namespace

int main(int argc, char** argv) {
  tools::BenchmarkArguments arguments;
  try {
    if (!tools::parseBenchmarkArguments(argc, argv, &arguments)) {
      std::cout << tools::kBenchmarkUsage;
      return 0;
    }
  } catch (const std::exception& error) {
    std::cerr << "rfgo_benchmark: " << error.what() << "\n\n" << tools::kBenchmarkUsage;
    return 2;
  }
  try {
    const std::string machine = machineDescription();
    fs::create_directories(arguments.output_dir);
    if (!arguments.merge_grid_paths.empty()) return mergeGrid(arguments);
    if (!arguments.scenario_path.empty()) simulateScenario(&arguments);
    app::RfgoConfiguration configuration =
        arguments.config_path.empty() ? app::RfgoConfiguration() : app::loadRfgoConfiguration(arguments.config_path);
    estimator::EstimatorOptions& options = configuration.estimator;
    if (arguments.window_size > 0) options.window_size = arguments.window_size;
    double start_s = 0.0, end_s = 0.0;
    const app::BenchmarkData data = loadData(arguments, configuration.ubx, &start_s, &end_s);
    InputReport reference_report;
    eval::Trajectory reference = eval::readTrajectory(arguments.reference, eval::TumReadOptions{}, &reference_report);
    reference.name = "reference";
    eval::MatchOptions match;
    match.time_tolerance_s = arguments.tolerance_s;
    match.reference_step_s = arguments.reference_step_s;
    match.remove_mean_offset = arguments.remove_mean_offset;
    if (start_s > -1e299) match.start_time = gnss::GnssTime::fromGpsSeconds(start_s);
    if (end_s < 1e299) match.end_time = gnss::GnssTime::fromGpsSeconds(end_s);
    std::cout << "rfgo_benchmark: " << data.epochs.size() << " epochs, " << data.imu_samples.size() << " IMU samples, reference "
              << reference.points.size() << " points\n";
    if (arguments.grid_search) return runGrid(arguments, data, options, &reference, match);

    std::vector<app::MethodEvaluation> evaluations;
    const app::MethodRun* sfgo = nullptr;
    std::vector<app::MethodRun> runs;
    runs.reserve(32);
    std::vector<app::BenchmarkMethod> methods = app::paperMethods(options, arguments.batch);
    if (!data.wheel_speed.empty()) {
      for (const app::BenchmarkMethod& method : app::vehicleMethods(options)) methods.push_back(method);
    }
    for (const app::BenchmarkMethod& method : methods) {
      const bool selected = arguments.methods.empty() || method.name == "EKF" ||
                            std::find(arguments.methods.begin(), arguments.methods.end(), method.name) != arguments.methods.end();
      if (!selected) continue;
      const app::MethodRun* initial = sfgo;
      if (method.kind == app::MethodKind::kBatch && !initial) {
        // The batch starts from the SFGO run: make it if it was not selected.
        app::BenchmarkMethod l2{"SFGO", app::MethodKind::kSlidingWindow, "l2", 2.0, options.pseudorange_loss.scale};
        runs.push_back(app::runMethod(l2, data, options, configuration.baselines, nullptr, arguments.output_dir));
        sfgo = initial = &runs.back();
      }
      runs.push_back(app::runMethod(method, data, options, configuration.baselines, initial, arguments.output_dir,
                                    progressBar(method.name, arguments.quiet)));
      if (method.name == "SFGO") sfgo = &runs.back();
      evaluations.push_back(app::evaluateRun(runs.back(), reference, match));
      if (!runs.back().note.empty()) std::cerr << method.name << ": " << runs.back().note << "\n";
    }
    std::cout << "\n";
    app::printAccuracyTable(std::cout, evaluations);
    std::cout << "\n";
    app::printConsistencyTable(std::cout, evaluations);
    std::cout << "\n";
    app::printRuntimeTable(std::cout, evaluations);

    const fs::path directory(arguments.output_dir);
    std::ofstream metrics(directory / "metrics.csv"), errors(directory / "errors.csv"), trajectories(directory / "trajectories.csv"),
        satellites(directory / "satellites.csv");
    app::writeBenchmarkMetricsCsv(metrics, evaluations);
    app::writeSatellitesCsv(satellites, evaluations);
    std::vector<std::string> names;
    std::vector<eval::MatchResult> matches;
    std::vector<const eval::Trajectory*> all{&reference};
    std::vector<std::string> all_names{"reference"};
    // With --remove-mean-offset the figures show each trajectory shifted by its removed offset, as it was scored.
    const geodesy::LocalEnuFrame figure_frame(reference.points.front().position_ecef_m);
    std::vector<eval::Trajectory> shifted;
    shifted.reserve(evaluations.size());
    for (const app::MethodEvaluation& e : evaluations) {
      names.push_back(e.run.method.name);
      matches.push_back(e.match);
      shifted.push_back(e.trajectory);
      for (eval::TrajectoryPoint& point : shifted.back().points) {
        point.position_ecef_m = figure_frame.enuToEcef(figure_frame.ecefToEnu(point.position_ecef_m) - e.metrics.removed_offset_enu_m);
      }
      all.push_back(&shifted.back());
      all_names.push_back(e.run.method.name);
    }
    eval::writeErrorsCsv(errors, names, matches);
    eval::writeTrajectoriesEnuCsv(trajectories, figure_frame.originGeodetic(), all, all_names);
    for (std::ofstream* file : {&metrics, &errors, &trajectories, &satellites}) file->close();
    app::ReportInfo info;
    info.title = arguments.title;
    info.data_description = arguments.data_description;
    info.command = arguments.command_line;
    info.machine = machine;
    if (arguments.plots) {
      plot(arguments, "report");
      for (const char* figure : {"trajectory.png", "enu_errors.png", "error_2d_time.png", "error_2d_pdf.png", "error_2d_cdf.png",
                                 "satellites.png", "alpha.png", "stanford_RFGO.png", "stanford_RFGO+TDCP.png"}) {
        if (fs::exists(directory / figure)) info.figures.push_back(figure);
      }
    }
    std::ofstream report(directory / "report.md");
    app::writeReportMarkdown(report, info, evaluations);
    std::cout << "\nwrote " << (directory / "report.md").string() << ", metrics.csv, errors.csv, trajectories.csv, satellites.csv\n";
  } catch (const std::exception& error) {
    std::cerr << "rfgo_benchmark: error: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
