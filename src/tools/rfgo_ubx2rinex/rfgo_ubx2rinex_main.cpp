// rfgo_ubx2rinex: decodes a u-blox UBX log (RXM-RAWX, RXM-SFRBX) and writes RINEX 3.04 observation and
// navigation files with rfgo's RINEX writers, for RTKLIB and other RINEX users.
#include <algorithm>
#include <iostream>
#include <string>

#include "rfgo/app/configuration_loader.h"
#include "rfgo/gnss/rinex_nav_writer.h"
#include "rfgo/gnss/rinex_obs_writer.h"
#include "rfgo/gnss/ubx/ubx_log_reader.h"

namespace {

void printUsage() {
  std::cerr << "usage: rfgo_ubx2rinex LOG.ubx -o OUT.obs -n OUT.nav [--marker NAME] [--config FILE]\n"
               "  -o FILE        RINEX 3.04 observation file to write\n"
               "  -n FILE        RINEX 3.04 mixed navigation file to write (ephemerides, ionosphere, leap seconds)\n"
               "  --marker NAME  MARKER NAME of the observation header\n"
               "  --config FILE  rfgo YAML configuration; its `ubx` section sets the decoder options\n"
               "prints the decoded satellites per constellation and the frame counters\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rfgo;
  using namespace rfgo::gnss;
  std::string input, obs_path, nav_path, marker, config_path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "rfgo_ubx2rinex: " << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "-o") obs_path = value();
    else if (arg == "-n") nav_path = value();
    else if (arg == "--marker") marker = value();
    else if (arg == "--config") config_path = value();
    else if (arg == "-h" || arg == "--help") {
      printUsage();
      return 0;
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "rfgo_ubx2rinex: unknown option " << arg << "\n";
      printUsage();
      return 2;
    } else if (input.empty()) {
      input = arg;
    } else {
      std::cerr << "rfgo_ubx2rinex: more than one input log (" << input << ", " << arg << ")\n";
      return 2;
    }
  }
  if (input.empty() || (obs_path.empty() && nav_path.empty())) {
    printUsage();
    return 2;
  }
  try {
    ubx::UbxLogReadOptions read_options;
    if (!config_path.empty()) read_options.decoder = app::loadRfgoConfiguration(config_path).ubx;  // `ubx` section
    const ubx::UbxLogContent log = ubx::readUbxLog(input, read_options);
    std::cerr << "rfgo_ubx2rinex: " << input << ": " << ubx::summarizeUbxLog(log);
    for (std::size_t k = 0; k < log.report.issues.size() && k < 10; ++k) {
      std::cerr << "rfgo_ubx2rinex: warning: " << log.report.issues[k].toString() << "\n";
    }
    if (!obs_path.empty()) {
      RinexObservationHeader header;
      header.program = "rfgo_ubx2rinex";
      header.marker_name = marker;
      header.comments.push_back("converted from u-blox UBX: " + input);
      if (log.navigation.gps_minus_utc_leap_seconds >= 0) header.leap_seconds = log.navigation.gps_minus_utc_leap_seconds;
      for (const ObservationEpoch& epoch : log.epochs) {
        for (const SatelliteObservation& satellite : epoch.satellites) {
          if (satellite.satellite.constellation == Constellation::kGlonass) {
            header.glonass_frequency_channels[satellite.satellite.prn] = satellite.glonass_frequency_channel;
          }
        }
      }
      writeRinexObservationFile(obs_path, header, log.epochs);
      std::cerr << "rfgo_ubx2rinex: wrote " << log.epochs.size() << " epochs to " << obs_path << "\n";
    }
    if (!nav_path.empty()) {
      RinexNavigationWriteOptions options;
      options.program = "rfgo_ubx2rinex";
      // RINEX 3 has no CNAV record: a CNAV ephemeris written as LNAV would lose A_dot and Delta n0-dot.
      NavigationData navigation = log.navigation;
      const std::size_t before = navigation.kepler.size();
      navigation.kepler.erase(std::remove_if(navigation.kepler.begin(), navigation.kepler.end(),
                                             [](const KeplerEphemeris& eph) { return eph.civil_navigation_message; }),
                              navigation.kepler.end());
      if (navigation.kepler.size() != before) {
        std::cerr << "rfgo_ubx2rinex: " << before - navigation.kepler.size()
                  << " GPS/QZSS CNAV ephemerides not written (RINEX 3 has no CNAV record)\n";
      }
      writeRinexNavigationFile(nav_path, navigation, options);
      std::cerr << "rfgo_ubx2rinex: wrote " << navigation.kepler.size() << " Kepler and " << navigation.glonass.size()
                << " GLONASS ephemerides to " << nav_path << "\n";
    }
  } catch (const std::exception& error) {
    std::cerr << "rfgo_ubx2rinex: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
