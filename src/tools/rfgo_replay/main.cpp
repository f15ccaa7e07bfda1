// rfgo_replay: runs the tightly coupled estimator offline on RINEX obs + nav + an IMU CSV with the same
// configuration file as rfgo_node, and writes the trajectory (rfgo CSV, RTKLIB .pos, TUM) and a
// per-epoch status CSV.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include "rfgo/app/offline_replay.h"
#include "rfgo/common/input_report_warnings.h"
#include "rfgo/app/replay_outputs.h"
#include "rfgo/common/command_line.h"
#include "rfgo/app/configuration_loader.h"
#include "rfgo/app/rfgo_configuration_schema.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/gnss/ubx/ubx_log_reader.h"

namespace {

void printUsage() {
  std::cerr <<
      "usage: rfgo_replay --obs OBS --nav NAV [--nav NAV2 ...] --imu IMU.csv -o OUT_PREFIX [options]\n"
      "       rfgo_replay --ubx LOG.ubx [--nav NAV ...] --imu IMU.csv -o OUT_PREFIX [options]\n"
      "  --ubx FILE           u-blox UBX log: observations and ephemerides from it (no RINEX needed)\n"
      "  --wheel-speed FILE   wheel-speed CSV (docs/formats.md); turns vehicle.wheel_speed.enabled on\n"
      "  --config FILE        rfgo YAML configuration (config/rfgo.yaml format; default: built-in defaults)\n"
      "  --loss NAME          pseudorange loss: l2, huber, cauchy, tukey, geman_mcclure, welsch, barron\n"
      "  --alpha A --scale C  loss parameters (Barron alpha; scale in whitened units)\n"
      "  --adaptive           adapt the pseudorange loss online (robust.adaptive; its method from the config)\n"
      "  --window N           keyframes in the window\n"
      "  --linear-solver NAME sparse_normal_cholesky, dense_schur, sparse_schur, dense_qr\n"
      "  --no-doppler         no Doppler factors\n"
      "  --start S --end S    GPST seconds of week range (same week as the first epoch)\n"
      "  --imu-offset S       seconds added to the IMU time tags (overrides imu.time_offset_s of the config)\n"
      "  --wall-time-budget   apply solver.max_solver_time_s as the node does (solver.wall_time_budget_offline;\n"
      "                       default: iteration limit only, so that the output does not depend on the load)\n"
      "  --residuals          also write OUT_PREFIX_residuals.csv (every satellite of every epoch)\n"
      "  --quiet              no progress bar\n"
      "writes OUT_PREFIX.csv (rfgo trajectory), OUT_PREFIX.pos (RTKLIB), OUT_PREFIX.tum, OUT_PREFIX_status.csv\n";
}

struct Arguments {
  rfgo::app::ReplayInputs inputs;
  std::string config_path, output_prefix;
  /// Flags that set an option: (flag, dotted schema key, text), applied in order over the configuration.
  std::vector<std::array<std::string, 3>> option_flags;
  double start_tow = NAN, end_tow = NAN;
  bool adaptive = false, no_doppler = false, quiet = false, residuals = false, wall_time_budget = false;
};

bool parseArguments(int argc, char** argv, Arguments* args) {
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(key + " needs a value");
      return argv[++i];
    };
    if (key == "--obs") args->inputs.observation_path = value();
    else if (key == "--nav") args->inputs.navigation_paths.push_back(value());
    else if (key == "--ubx") args->inputs.ubx_path = value();
    else if (key == "--imu") args->inputs.imu_path = value();
    else if (key == "--wheel-speed") args->inputs.wheel_speed_path = value();
    else if (key == "--config") args->config_path = value();
    else if (key == "-o" || key == "--output") args->output_prefix = value();
    else if (key == "--loss") args->option_flags.push_back({key, "robust.pseudorange.loss", value()});
    else if (key == "--alpha") args->option_flags.push_back({key, "robust.pseudorange.alpha", value()});
    else if (key == "--scale") args->option_flags.push_back({key, "robust.pseudorange.scale", value()});
    else if (key == "--window") args->option_flags.push_back({key, "window_size", value()});
    else if (key == "--linear-solver") args->option_flags.push_back({key, "solver.linear_solver", value()});
    else if (key == "--start") args->start_tow = rfgo::schema::flagNumber(key, value(), rfgo::schema::Range::between(0, 604800));
    else if (key == "--end") args->end_tow = rfgo::schema::flagNumber(key, value(), rfgo::schema::Range::between(0, 604800));
    else if (key == "--imu-offset") args->option_flags.push_back({key, "imu.time_offset_s", value()});
    else if (key == "--wall-time-budget") args->wall_time_budget = true;
    else if (key == "--adaptive") args->adaptive = true;
    else if (key == "--no-doppler") args->no_doppler = true;
    else if (key == "--quiet") args->quiet = true;
    else if (key == "--residuals") args->residuals = true;
    else if (key == "-h" || key == "--help") return false;
    else throw std::invalid_argument("unknown option " + key);
  }
  const bool from_ubx = !args->inputs.ubx_path.empty();
  if ((!from_ubx && (args->inputs.observation_path.empty() || args->inputs.navigation_paths.empty())) ||
      args->inputs.imu_path.empty() || args->output_prefix.empty()) {
    throw std::invalid_argument("--obs and --nav (or --ubx), --imu and -o are required");
  }
  if (from_ubx && !args->inputs.observation_path.empty()) throw std::invalid_argument("--ubx and --obs exclude each other");
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  try {
    if (!parseArguments(argc, argv, &args)) {
      printUsage();
      return 0;
    }
  } catch (const std::exception& error) {
    std::cerr << "rfgo_replay: " << error.what() << "\n";
    printUsage();
    return 2;
  }
  try {
    rfgo::app::RfgoConfiguration configuration =
        args.config_path.empty() ? rfgo::app::RfgoConfiguration() : rfgo::app::loadRfgoConfiguration(args.config_path);
    // Flags that set options go through the options schema: the same types and ranges as the YAML file.
    for (const auto& [flag, key, text] : args.option_flags) {
      try {
        rfgo::schema::overrideOption(configuration, key, text, flag);
      } catch (const rfgo::InputError& error) {
        std::cerr << "rfgo_replay: " << error.what() << "\n";
        return 2;
      }
    }
    rfgo::estimator::EstimatorOptions& options = configuration.estimator;
    args.inputs.ubx_decoder = configuration.ubx;
    if (args.adaptive) options.adaptive_shape.enabled = true;
    if (args.no_doppler) options.use_doppler = false;
    if (args.wall_time_budget) options.solver.wall_time_budget_offline = true;
    if (!args.inputs.wheel_speed_path.empty()) options.vehicle.wheel_speed.enabled = true;

    // Read the observation header's week to turn the time-of-week range into GPST seconds.
    if (std::isfinite(args.start_tow) || std::isfinite(args.end_tow)) {
      // The first epoch only (a RINEX file is streamed later: memory does not grow with its length).
      int week = 0;
      if (args.inputs.ubx_path.empty()) {
        rfgo::gnss::RinexObservationReader peek(args.inputs.observation_path);
        rfgo::gnss::ObservationEpoch first;
        week = peek.next(&first) ? first.time.gpsWeek() : 0;
      } else {
        rfgo::gnss::ubx::UbxLogReadOptions ubx_options;
        ubx_options.decoder = configuration.ubx;
        const std::vector<rfgo::gnss::ObservationEpoch> epochs = rfgo::gnss::ubx::readUbxLog(args.inputs.ubx_path, ubx_options).epochs;
        week = epochs.empty() ? 0 : epochs.front().time.gpsWeek();
      }
      if (std::isfinite(args.start_tow)) args.inputs.start_time_s = rfgo::gnss::GnssTime::fromGpsWeekSeconds(week, args.start_tow).gpsSeconds();
      if (std::isfinite(args.end_tow)) args.inputs.end_time_s = rfgo::gnss::GnssTime::fromGpsWeekSeconds(week, args.end_tow).gpsSeconds();
    }

    // A redrawn bar on a terminal; a line every 10 % in a log.
    const bool terminal = isatty(STDERR_FILENO) != 0;
    int last_percent = -1;
    const auto progress = [&](std::size_t done, std::size_t total) {
      if (args.quiet || total == 0) return;
      const int percent = static_cast<int>(100 * done / total);
      if (percent == last_percent || (!terminal && percent % 10 != 0)) return;
      last_percent = percent;
      const int bar = percent / 2;
      std::fprintf(stderr, terminal ? "\r[%-50s] %3d%% %zu/%zu epochs" : "[%-50s] %3d%% %zu/%zu epochs\n",
                   std::string(bar, '#').c_str(), percent, done, total);
      if (terminal && done == total) std::fprintf(stderr, "\n");
    };
    rfgo::app::ReplayOutputWriter writer(args.output_prefix, rfgo::robust::kernelName(options.pseudorange_loss.type),
                                         args.residuals);
    const rfgo::app::ReplayResult result = rfgo::app::streamReplay(
        args.inputs, options, [&writer](rfgo::estimator::EpochSolution&& solution) { writer.write(solution); }, progress);
    const rfgo::app::ReplaySummary summary = writer.finish();
    // Every skipped input record is counted, and the first ones are named (file:line: field: message).
    rfgo::warnAboutInput(std::cerr, "rfgo_replay", result.observation_report, "observation epochs");
    rfgo::warnAboutInput(std::cerr, "rfgo_replay", result.navigation_report, "navigation records");
    rfgo::warnAboutInput(std::cerr, "rfgo_replay", result.imu_report, "IMU rows");
    rfgo::warnAboutInput(std::cerr, "rfgo_replay", result.wheel_speed_report, "wheel-speed rows");
    char solve_time[96] = "no fused solve (GNSS-only or not initialized)";
    if (std::isfinite(summary.solve_time_median_s)) {
      std::snprintf(solve_time, sizeof(solve_time), "median %.2f ms, p99 %.2f ms", 1e3 * summary.solve_time_median_s,
                    1e3 * summary.solve_time_p99_s);
    }
    std::fprintf(stderr,
                 "rfgo_replay: %zu outputs (%zu epochs, %zu gap predictions), %zu with a solution (%.1f %%), %zu IMU "
                 "samples read (%zu rows skipped); solve time %s\n",
                 summary.outputs, result.epochs_processed, result.gap_predictions, summary.valid,
                 summary.outputs == 0 ? 0.0 : 100.0 * summary.valid / summary.outputs,
                 result.imu_samples, result.imu_report.skipped_records, solve_time);
    std::fprintf(stderr, "rfgo_replay: IMU-GNSS time offset %.4f s (sigma %s)%s%s\n", summary.imu_time_offset_s,
                 std::isfinite(summary.imu_time_offset_std_s) ? (std::to_string(summary.imu_time_offset_std_s) + " s").c_str() : "-",
                 options.time_offset_estimation.enabled ? ", estimated online" : "",
                 summary.time_offset_acquisition.empty() ? "" : ("; start-up acquisition: " + summary.time_offset_acquisition).c_str());
    if (!summary.imu_mounting.empty()) std::fprintf(stderr, "rfgo_replay: IMU mounting %s\n", summary.imu_mounting.c_str());
    if (options.carrier_phase.enabled) {
      std::fprintf(stderr, "rfgo_replay: carrier phase: %zu TDCP factors (%.1f per output), %zu cycle slips detected%s\n",
                   summary.carrier_phases_used,
                   summary.outputs == 0 ? 0.0 : static_cast<double>(summary.carrier_phases_used) / summary.outputs,
                   summary.cycle_slips_detected,
                   options.time_offset_estimation.enabled ? " (none: not used with imu.time_offset_estimation)" : "");
    }
    if (options.vehicle.any()) {
      std::fprintf(stderr, "rfgo_replay: vehicle constraints: %zu wheel-speed samples read, %zu outputs with a wheel-speed "
                   "factor, %zu with the non-holonomic constraint, %zu keyframes in GNSS outages; odometer scale %.4f\n",
                   result.wheel_speed_samples, summary.wheel_speed_used, summary.non_holonomic_used,
                   summary.vehicle_constrained_outage_keyframes, summary.final_odometer_scale);
    }
    if (result.dropped_wheel_speed_samples > 0) {
      std::fprintf(stderr, "rfgo_replay: warning: %zu wheel-speed samples dropped by the sequencer (not after the previous "
                   "one after vehicle.wheel_speed.time_offset_s)\n", result.dropped_wheel_speed_samples);
    }
    // A few bad IMU rows are warnings; more than 1 % of the rows (and more than 10) means a broken file.
    const std::size_t imu_rows = result.imu_samples + result.imu_report.skipped_records;
    if (result.imu_report.skipped_records > 10 && result.imu_report.skipped_records * 100 > imu_rows) {
      std::fprintf(stderr, "rfgo_replay: error: %s: %zu of %zu IMU rows skipped (more than 1 %%; first: %s); the outputs "
                   "were written but are not trustworthy\n", args.inputs.imu_path.c_str(),
                   result.imu_report.skipped_records, imu_rows,
                   result.imu_report.issues.empty() ? "?" : result.imu_report.issues.front().toString().c_str());
      return 1;
    }
    if (result.dropped_imu_samples > 0) {
      std::fprintf(stderr, "rfgo_replay: warning: %zu IMU samples dropped by the sequencer (at or before an already "
                   "used sample after imu.time_offset_s)\n", result.dropped_imu_samples);
    }
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "rfgo_replay: error: " << error.what() << "\n";
    return 1;
  }
}
