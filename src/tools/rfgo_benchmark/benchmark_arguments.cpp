#include "benchmark_arguments.h"

#include "rfgo/common/command_line.h"

#include <sstream>
#include <stdexcept>

namespace rfgo::tools {

const char* kBenchmarkUsage = R"(usage: rfgo_benchmark (--obs OBS --nav NAV [--nav NAV2] --imu IMU.csv | --ubx LOG.ubx [--nav NAV] --imu IMU.csv |
                       --scenario SIM.yaml) --reference [FORMAT:]FILE --output-dir DIR [options]
       rfgo_benchmark --merge-grid PART [--merge-grid PART ...] --output-dir DIR [--no-plots] [--title TEXT]

Runs the paper's methods on one dataset (WLS, RTKLIB SPP when rnx2rtkp is installed, TC EKF and robust EKF,
LC FGO/RFGO, SFGO, FGO-Huber/Cauchy/Tukey, RFGO fixed and adaptive, N=10 variants, batch SFGO/RFGO) and
writes metrics.csv, errors.csv, trajectories.csv, satellites.csv, the PNG figures and report.md.
With --scenario, rfgo_sim makes the data (and the reference, its ground truth) into DIR/sim. With --ubx, the
observations and ephemerides (CNAV included) come from a u-blox log, decoded with the configuration's `ubx`
section; RTKLIB SPP then needs RINEX and is left out (rfgo_ubx2rinex converts a log).

options:
  --wheel-speed FILE     the vehicle's wheel-speed CSV: adds the rows RFGO+NHC and RFGO+wheel+NHC (with --scenario:
                         the simulator's wheel_speed.csv); the odometer's place is the configuration's vehicle section
  --config FILE          the dataset's rfgo YAML (models, masks, noise, loss scale, window); default built-ins
  --start-tow S --end-tow S   GPS time of week span of the run and of the evaluation [s]
  --tolerance S          time-matching tolerance [s] (default 0.05)
  --reference-step S     score only reference epochs on this GPST grid [s]
  --remove-mean-offset   subtract each method's mean ENU error (references with a datum offset)
  --methods A,B,...      only these rows (names as printed; "EKF" is always added as the runtime baseline)
  --no-batch             leave out the batch rows
  --no-plots             no figures
  --title TEXT, --data-description TEXT   for report.md
  --plot-script PATH     default: $RFGO_BENCHMARK_PLOT_SCRIPT or the source tree's scripts/rfgo_benchmark_plots.py
  --grid-search          instead: the §V-B grid search of the Barron (alpha, c), grid.csv + grid_search.png
  --grid-alpha MIN:MAX:STEP (default -4:4:0.5)   --grid-scale MIN:MAX:STEP (default 0.1:2:0.1)
  --shard K/N            with --grid-search: only the K-th of N parts of the grid (1 <= K <= N), written to
                         DIR/grid_shard_K_of_N.csv; one part per machine (a Slurm array, a Kubernetes Job)
  --merge-grid PART      a part file, or a folder of them (repeat for each); writes grid.csv, grid_summary.txt
                         and grid_search.png of the whole grid into --output-dir, as one unsharded search does
  --threads N            grid-search worker threads (default 2)
  --window N             keyframes of the sliding window (overrides the configuration's window_size)
  --quiet                no progress
)";

namespace {

std::vector<std::string> splitList(const std::string& text, char separator) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, separator);) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

void parseRange(const std::string& option, const std::string& text, double* min, double* max, double* step) {
  const std::vector<std::string> parts = splitList(text, ':');
  if (parts.size() != 3) throw std::runtime_error(option + " needs MIN:MAX:STEP, got " + text);
  *min = schema::flagNumber(option, parts[0]);
  *max = schema::flagNumber(option, parts[1]);
  *step = schema::flagNumber(option, parts[2], schema::Range::positive());
  if (*max < *min) throw std::runtime_error(option + ": MAX is below MIN in " + text);
}

void parseShard(const std::string& option, const std::string& text, std::size_t* part, std::size_t* parts) {
  const std::vector<std::string> numbers = splitList(text, '/');
  if (numbers.size() != 2 || text.find('/') != text.rfind('/')) throw std::runtime_error(option + " needs K/N, got " + text);
  *parts = static_cast<std::size_t>(schema::flagInteger(option, numbers[1], schema::Range::between(1, 100000)));
  *part = static_cast<std::size_t>(schema::flagInteger(option, numbers[0], schema::Range::between(1, 100000)));
  if (*part > *parts) throw std::runtime_error(option + ": K must be at most N, got " + text);
}

void checkInputs(const BenchmarkArguments* a) {
  if (!a->merge_grid_paths.empty()) {
    if (a->grid_search) throw std::runtime_error("give --grid-search or --merge-grid, not both");
    return;
  }
  if (a->shard_parts > 1 && !a->grid_search) throw std::runtime_error("--shard needs --grid-search");
  if (!a->ubx_path.empty() && !a->observation_path.empty()) throw std::runtime_error("give --obs or --ubx, not both");
  const bool rinex = !a->observation_path.empty() && !a->navigation_paths.empty();
  const bool files = (rinex || !a->ubx_path.empty()) && !a->imu_path.empty();
  if (files == !a->scenario_path.empty()) {
    throw std::runtime_error("give either --obs/--nav/--imu, --ubx/--imu or --scenario");
  }
  if (a->scenario_path.empty() && a->reference.empty()) throw std::runtime_error("--reference is required with --obs or --ubx");
}

}  // namespace

bool parseBenchmarkArguments(int argc, char** argv, BenchmarkArguments* a) {
  for (int i = 0; i < argc; ++i) {
    const std::string word = argv[i];
    const bool quote = word.find_first_of(" ;()'") != std::string::npos;
    a->command_line += (i ? " " : "") + (quote ? "\"" + word + "\"" : word);
  }
  for (int i = 1; i < argc; ++i) {
    const std::string option = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error("missing value after " + option);
      return argv[++i];
    };
    if (option == "-h" || option == "--help") return false;
    else if (option == "--obs") a->observation_path = value();
    else if (option == "--nav") a->navigation_paths.push_back(value());
    else if (option == "--ubx") a->ubx_path = value();
    else if (option == "--imu") a->imu_path = value();
    else if (option == "--wheel-speed") a->wheel_speed_path = value();
    else if (option == "--scenario") a->scenario_path = value();
    else if (option == "--reference") a->reference = value();
    else if (option == "--config") a->config_path = value();
    else if (option == "--output-dir") a->output_dir = value();
    else if (option == "--start-tow") a->start_tow_s = schema::flagNumber(option, value(), schema::Range::between(0.0, 604800.0));
    else if (option == "--end-tow") a->end_tow_s = schema::flagNumber(option, value(), schema::Range::between(0.0, 604800.0));
    else if (option == "--tolerance") a->tolerance_s = schema::flagNumber(option, value(), schema::Range::positive());
    else if (option == "--reference-step") a->reference_step_s = schema::flagNumber(option, value(), schema::Range::positive());
    else if (option == "--remove-mean-offset") a->remove_mean_offset = true;
    else if (option == "--methods") a->methods = splitList(value(), ',');
    else if (option == "--no-batch") a->batch = false;
    else if (option == "--no-plots") a->plots = false;
    else if (option == "--title") a->title = value();
    else if (option == "--data-description") a->data_description = value();
    else if (option == "--plot-script") a->plot_script = value();
    else if (option == "--grid-search") a->grid_search = true;
    else if (option == "--grid-alpha") parseRange(option, value(), &a->grid.alpha_min, &a->grid.alpha_max, &a->grid.alpha_step);
    else if (option == "--grid-scale") parseRange(option, value(), &a->grid.scale_min, &a->grid.scale_max, &a->grid.scale_step);
    else if (option == "--shard") parseShard(option, value(), &a->shard_part, &a->shard_parts);
    else if (option == "--merge-grid") a->merge_grid_paths.push_back(value());
    else if (option == "--threads") a->threads = static_cast<int>(schema::flagInteger(option, value(), schema::Range::between(1, 256)));
    else if (option == "--window") a->window_size = static_cast<int>(schema::flagInteger(option, value(), schema::Range::between(2, 500)));
    else if (option == "--quiet") a->quiet = true;
    else throw std::runtime_error("unknown option " + option);
  }
  checkInputs(a);
  if (a->threads < 1) throw std::runtime_error("--threads must be at least 1");
  return true;
}

}  // namespace rfgo::tools
