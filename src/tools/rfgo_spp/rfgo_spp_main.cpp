// rfgo_spp: single-point positioning of a RINEX observation file with broadcast ephemerides, written as an
// RTKLIB .pos file.
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rfgo/common/command_line.h"
#include "rfgo/common/geodesy.h"
#include "rfgo/app/configuration_loader.h"
#include "rfgo/eval/rtklib_pos.h"
#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/gnss_options_schema.h"
#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/gnss/spp.h"
#include "rfgo/gnss/ubx/ubx_log_reader.h"

namespace {

void printUsage() {
  std::cerr << "usage: rfgo_spp OBS NAV [NAV...] -o OUT.pos [options]\n"
               "       rfgo_spp --ubx LOG.ubx [NAV...] -o OUT.pos [options]\n"
               "  --ubx FILE         u-blox UBX log: observations (RXM-RAWX) and navigation data (RXM-SFRBX) from it;\n"
               "                     NAV files given as well are merged with its ephemerides\n"
               "  -o FILE            output RTKLIB .pos file (required)\n"
               "  --config FILE      rfgo YAML configuration (the estimator's; its gnss section sets signals,\n"
               "                     masks, corrections, variances and RAIM); the flags below override it\n"
               "  -m, --elevation-mask DEG   elevation mask, 0..90 [10, or the file's]\n"
               "  -s, --systems LIST constellations to use, letters of G R E C J (e.g. GC, GE) [GREJC, or the file's]\n"
               "  --raim             robust fix: RAIM fault detection and exclusion [default]\n"
               "  --plain            plain weighted least squares, no fault exclusion (the paper's baseline)\n"
               "  --irls KERNEL      iteratively reweighted least squares with huber, cauchy or none\n"
               "  --irls-threshold A kernel scale in whitened residuals, > 0\n"
               "  --signal-fallback  use other bands (L2, L5, ...) when a satellite has no L1-band pseudorange\n"
               "  --rtklib-compatible  RTKLIB 2.4.3 settings (plain WLS, GPS Klobuchar for all, no C/N0 weighting,\n"
               "                     RTKLIB's Sagnac range-rate sign); not with --config\n"
               "  --no-iono / --no-tropo   disable the Klobuchar / Saastamoinen corrections\n"
               "  -q, --quiet        no progress indicator\n";
}


}  // namespace

int main(int argc, char** argv) {
  using namespace rfgo;
  using namespace rfgo::gnss;
  std::vector<std::string> inputs;
  std::string output_path, config_path, ubx_path;
  // Flags that set an option: (flag, key of the gnss section of the schema, text), applied after --config.
  std::vector<std::array<std::string, 3>> option_flags;
  std::optional<std::string> systems;
  std::optional<bool> raim;
  std::optional<SppRobustKernel> irls_kernel;
  bool rtklib = false, quiet = false, no_iono = false, no_tropo = false, signal_fallback = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "rfgo_spp: " << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "-o") output_path = value();
    else if (arg == "--config") config_path = value();
    else if (arg == "--ubx") ubx_path = value();
    else if (arg == "-m" || arg == "--elevation-mask") option_flags.push_back({arg, "elevation_mask_deg", value()});
    else if (arg == "-s" || arg == "--systems") systems = value();
    else if (arg == "--raim") raim = true;
    else if (arg == "--plain") {
      raim = false;
      irls_kernel = SppRobustKernel::kNone;
    }
    else if (arg == "--irls") {
      const std::string text = value();
      if (text == "huber") irls_kernel = SppRobustKernel::kHuber;
      else if (text == "cauchy") irls_kernel = SppRobustKernel::kCauchy;
      else if (text == "none") irls_kernel = SppRobustKernel::kNone;
      else {
        std::cerr << "rfgo_spp: --irls '" << text << "' is not huber, cauchy or none\n";
        return 2;
      }
    }
    else if (arg == "--irls-threshold") option_flags.push_back({arg, "irls_threshold", value()});
    else if (arg == "--signal-fallback") signal_fallback = true;
    else if (arg == "--rtklib-compatible") rtklib = true;
    else if (arg == "--no-iono") no_iono = true;
    else if (arg == "--no-tropo") no_tropo = true;
    else if (arg == "-q" || arg == "--quiet") quiet = true;
    else if (arg == "-h" || arg == "--help") { printUsage(); return 0; }
    else if (!arg.empty() && arg[0] == '-') { std::cerr << "rfgo_spp: unknown option " << arg << "\n"; printUsage(); return 2; }
    else inputs.push_back(arg);
  }
  if ((ubx_path.empty() ? inputs.size() < 2 : false) || output_path.empty()) {
    printUsage();
    return 2;
  }
  if (rtklib && !config_path.empty()) {
    std::cerr << "rfgo_spp: --rtklib-compatible and --config exclude each other (the RTKLIB settings replace the "
                 "model options)\n";
    return 2;
  }

  SppOptions options = rtklib ? SppOptions::rtklibCompatible() : SppOptions();
  ubx::UbxLogReadOptions ubx_options;  // the `ubx` section of --config
  if (!config_path.empty()) {
    try {
      const app::RfgoConfiguration loaded = app::loadRfgoConfiguration(config_path);
      options = loaded.estimator.spp;
      ubx_options.decoder = loaded.ubx;
    } catch (const std::exception& error) {
      std::cerr << "rfgo_spp: " << error.what() << "\n";
      return 1;
    }
  }
  if (raim) options.enable_raim_fde = *raim;
  if (irls_kernel) options.irls_kernel = *irls_kernel;
  // Without broadcast coefficients in the nav files, fall back to RTKLIB's default Klobuchar set.
  if (!options.measurement.fallback_gps_klobuchar.valid) {
    options.measurement.fallback_gps_klobuchar = broadcastKlobucharFallback();
  }
  // The same types and ranges as the configuration file's gnss section (the options schema).
  for (const auto& [flag, key, text] : option_flags) {
    try {
      schema::overrideOption(options, key, text, flag);
    } catch (const InputError& error) {
      std::cerr << "rfgo_spp: " << error.what() << "\n";
      return 2;
    }
  }
  if (no_iono) options.measurement.apply_ionosphere = false;
  if (no_tropo) options.measurement.apply_troposphere = false;
  if (signal_fallback) options.measurement.allow_signal_fallback = true;
  if (!systems && config_path.empty()) systems = "GREJC";
  if (systems) {
    if (systems->empty()) {
      std::cerr << "rfgo_spp: --systems needs at least one letter\n";
      return 2;
    }
    options.measurement.enabled_constellations.fill(false);
    for (char letter : *systems) {
      const auto constellation = constellationFromLetter(letter);
      if (!constellation || letter == ' ') {
        std::cerr << "rfgo_spp: unknown system letter '" << letter << "'\n";
        return 2;
      }
      options.measurement.enabled_constellations[static_cast<std::size_t>(*constellation)] = true;
    }
  }
  std::string system_letters;
  for (int c = 0; c < kConstellationCount; ++c) {
    if (options.measurement.enabled_constellations[c]) system_letters += constellationLetter(static_cast<Constellation>(c));
  }
  const double used_mask_deg = geodesy::radToDeg(options.measurement.elevation_mask_rad);

  EphemerisStore store;
  // With --ubx, the log gives the observations and navigation data; the positional files are NAV files.
  ubx::UbxLogContent ubx_log;
  if (!ubx_path.empty()) {
    try {
      ubx_log = ubx::readUbxLog(ubx_path, ubx_options);
    } catch (const InputError& error) {
      std::cerr << "rfgo_spp: " << error.what() << "\n";
      return 1;
    }
    store.add(ubx_log.navigation);
    std::cerr << "rfgo_spp: " << ubx_path << ": " << ubx::summarizeUbxLog(ubx_log);
    for (std::size_t k = 0; k < ubx_log.report.issues.size() && k < 5; ++k) std::cerr << "  " << ubx_log.report.issues[k].toString() << "\n";
    inputs.insert(inputs.begin(), ubx_path);
  }
  try {
    for (std::size_t i = 1; i < inputs.size(); ++i) {
      const RinexNavigationReadResult nav = readRinexNavigation(inputs[i]);
      store.add(nav.data);
      std::cerr << "rfgo_spp: " << inputs[i] << ": " << nav.data.kepler.size() << " Kepler + " << nav.data.glonass.size()
                << " GLONASS ephemerides";
      if (nav.report.skipped_records > 0) std::cerr << ", " << nav.report.skipped_records << " records skipped";
      std::cerr << "\n";
      for (std::size_t k = 0; k < nav.report.issues.size() && k < 5; ++k) std::cerr << "  " << nav.report.issues[k].toString() << "\n";
    }
  } catch (const InputError& error) {
    std::cerr << "rfgo_spp: " << error.what() << "\n";
    return 1;
  }

  std::ofstream out(output_path);
  if (!out) {
    std::cerr << "rfgo_spp: cannot write " << output_path << "\n";
    return 1;
  }
  std::size_t epochs = 0, solved = 0, used_sum = 0;
  try {
    std::unique_ptr<RinexObservationReader> rinex_reader;
    if (ubx_path.empty()) rinex_reader = std::make_unique<RinexObservationReader>(inputs[0]);
    std::size_t ubx_epoch_index = 0;
    const auto nextEpoch = [&](ObservationEpoch* next) {
      if (rinex_reader) return rinex_reader->next(next);
      if (ubx_epoch_index >= ubx_log.epochs.size()) return false;
      *next = ubx_log.epochs[ubx_epoch_index++];
      return true;
    };
    std::vector<std::string> comments = {"program   : rfgo_spp", "inp file  : " + inputs[0]};
    for (std::size_t i = 1; i < inputs.size(); ++i) comments.push_back("inp file  : " + inputs[i]);
    comments.push_back(std::string("options   : elevation mask ") + std::to_string(used_mask_deg) + " deg, systems " +
                       system_letters + (options.enable_raim_fde ? ", RAIM FDE" : "") +
                       (options.irls_kernel == SppRobustKernel::kHuber    ? ", IRLS Huber " + std::to_string(options.irls_threshold)
                        : options.irls_kernel == SppRobustKernel::kCauchy ? ", IRLS Cauchy " + std::to_string(options.irls_threshold)
                                                                          : "") +
                       (!options.enable_raim_fde && options.irls_kernel == SppRobustKernel::kNone ? ", plain WLS" : "") +
                       (options.measurement.allow_signal_fallback ? ", signal fallback" : "") +
                       (rtklib ? ", RTKLIB-compatible" : "") + (config_path.empty() ? "" : ", config " + config_path));
    comments.push_back("(lat/lon/height=WGS84/ellipsoidal,Q=5:single,ns=# of satellites used)");
    eval::writeRtklibPosHeader(out, comments);
    ObservationEpoch epoch;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    bool have_previous = false;
    while (nextEpoch(&epoch)) {
      ++epochs;
      SppSolution solution = solveSpp(epoch, store, options, have_previous ? &previous : nullptr);
      if (!solution.valid && have_previous) solution = solveSpp(epoch, store, options, nullptr);
      if (solution.valid) {
        ++solved;
        used_sum += static_cast<std::size_t>(solution.satellites_used);
        previous = solution.position_ecef_m;
        have_previous = true;
        const geodesy::Geodetic geodetic = geodesy::ecefToGeodetic(solution.position_ecef_m);
        // Like rnx2rtkp, tag the fix with true GPST: the receiver time tag minus the receiver clock.
        double clock_m = solution.receiver_clock_m[static_cast<std::size_t>(Constellation::kGps)];
        if (!std::isfinite(clock_m)) {
          clock_m = solution.receiver_clock_m[static_cast<std::size_t>(solution.clock_constellations.front())];
        }
        const GnssTime solution_time = epoch.time + (-clock_m / kSpeedOfLightMPerS);
        eval::writeRtklibPosRecord(
            out, eval::makeRtklibPosRecord(solution_time, geodesy::radToDeg(geodetic.latitude_rad),
                                           geodesy::radToDeg(geodetic.longitude_rad), geodetic.height_m,
                                           eval::kQualitySingle, solution.satellites_used,
                                           solution.position_covariance_enu_m2));
      }
      if (!quiet && (epochs % 50 == 0)) {
        std::fprintf(stderr, "\rrfgo_spp: %s  epochs %zu  solved %zu", epoch.time.toString().c_str(), epochs, solved);
        std::fflush(stderr);
      }
    }
    if (!quiet) std::fprintf(stderr, "\n");
    // Every skipped record is counted and the first ones are named (file:line: field: message).
    const InputReport& report = rinex_reader ? rinex_reader->report() : ubx_log.report;
    for (std::size_t k = 0; k < report.issues.size() && k < 5; ++k) {
      std::cerr << "rfgo_spp: warning: " << report.issues[k].toString() << "\n";
    }
    if (report.issues.size() + report.dropped_issue_count > 5) {
      std::cerr << "rfgo_spp: warning: ... " << report.issues.size() + report.dropped_issue_count - 5 << " more issues\n";
    }
    if (report.skipped_records > 0) {
      std::cerr << "rfgo_spp: warning: " << (ubx_path.empty() ? inputs[0] : ubx_path) << ": " << report.skipped_records
                << " observation epochs skipped as malformed\n";
    }
  } catch (const InputError& error) {
    std::cerr << "rfgo_spp: " << error.what() << "\n";
    return 1;
  }
  std::fprintf(stderr, "rfgo_spp: summary: epochs %zu, epochs solved %zu (%.1f %%), mean satellites used %.2f\n", epochs,
               solved, epochs ? 100.0 * solved / epochs : 0.0, solved ? static_cast<double>(used_sum) / solved : 0.0);
  return 0;
}
