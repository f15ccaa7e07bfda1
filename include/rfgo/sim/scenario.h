#pragma once
/// @file scenario.h
/// A complete simulation scenario (route, IMU, GNSS) and the dataset it produces, as rfgo_sim runs it.
/// The named scenarios live in config/sim/*.yaml (parsed by the rfgo_sim tool); docs/formats.md
/// describes the files written by writeDataset().

#include <optional>
#include <string>
#include <vector>

#include "rfgo/gnss/ephemeris.h"
#include "rfgo/sim/gnss_simulator.h"
#include "rfgo/sim/imu_synthesis.h"
#include "rfgo/sim/nominal_constellation.h"
#include "rfgo/sim/route.h"
#include "rfgo/sim/wheel_speed_synthesis.h"

namespace rfgo::sim {

struct Scenario {
  std::string name = "scenario";
  RouteOptions route;                       ///< includes the origin and start time
  ImuSynthesisOptions imu;
  WheelSpeedSynthesisOptions wheel_speed;   ///< wheel_speed.csv
  GnssSimulationOptions gnss;               ///< start/end are filled from the route when left at 0
  /// Real broadcast navigation (e.g. read from RINEX); when absent the nominal constellation is used.
  std::optional<gnss::NavigationData> navigation;
  NominalConstellationOptions nominal;
  double ground_truth_rate_hz = 10.0;       ///< rate of ground_truth.csv, on a grid from the start time
};

struct Dataset {
  Route route;
  SynthesizedImu imu;
  std::vector<vehicle::WheelSpeedSample> wheel_speed;
  gnss::NavigationData navigation;
  GnssSimulation gnss;
};

/// Runs the whole scenario (deterministic for a given scenario, seeds included).
Dataset runScenario(const Scenario& scenario);

/// Writes <dir>/<name>.obs (RINEX 3.04), <name>.nav (RINEX 3.04), imu.csv, wheel_speed.csv, ground_truth.csv,
/// gnss_truth.csv and summary.yaml. Throws std::runtime_error when a file cannot be written.
void writeDataset(const Scenario& scenario, const Dataset& dataset, const std::string& directory);

}  // namespace rfgo::sim
