#include "rfgo/sim/scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include "rfgo/eval/trajectory_io.h"
#include "rfgo/gnss/rinex_nav_writer.h"
#include "rfgo/gnss/rinex_obs_writer.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/vehicle/wheel_speed_csv.h"

namespace rfgo::sim {
namespace {

const char* pathName(SignalPath path) {
  switch (path) {
    case SignalPath::kLineOfSight: return "LOS";
    case SignalPath::kNonLineOfSight: return "NLOS";
    case SignalPath::kBlocked: return "BLOCKED";
  }
  return "?";
}

/// Ground truth at the given times: the trajectory plus true IMU biases and receiver clock.
eval::Trajectory groundTruth(const Dataset& dataset, const std::vector<double>& times_s, double imu_start_s, double imu_rate_hz) {
  eval::Trajectory truth;
  truth.name = "ground_truth";
  truth.enu_origin = dataset.route.trajectory.frame().originGeodetic();
  truth.extra_columns = {"acc_bias_x_m_per_s2", "acc_bias_y_m_per_s2", "acc_bias_z_m_per_s2", "gyro_bias_x_rad_per_s",
                         "gyro_bias_y_rad_per_s", "gyro_bias_z_rad_per_s", "clock_bias_m", "clock_drift_m_per_s",
                         "gnss_outage"};
  const auto& epochs = dataset.gnss.epochs;
  std::size_t next_epoch = 0;
  for (const double t : times_s) {
    const VehicleState state = dataset.route.trajectory.state(t);
    eval::TrajectoryPoint point;
    point.time = gnss::GnssTime::fromGpsSeconds(t);
    point.position_ecef_m = state.position_ecef_m;
    point.velocity_enu_m_per_s = state.velocity_enu_m_per_s;
    point.attitude_enu_body = Eigen::Quaterniond(state.rotation_enu_body).normalized();
    Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero(), gyro_bias = Eigen::Vector3d::Zero();
    if (!dataset.imu.samples.empty()) {
      const long index = std::clamp(static_cast<long>(std::llround((t - imu_start_s) * imu_rate_hz)), 0L,
                                    static_cast<long>(dataset.imu.samples.size()) - 1);
      accel_bias = dataset.imu.accel_bias_m_per_s2[static_cast<std::size_t>(index)];
      gyro_bias = dataset.imu.gyro_bias_rad_per_s[static_cast<std::size_t>(index)];
    }
    // Receiver clock: linear between the surrounding epochs (true times).
    while (next_epoch + 1 < epochs.size() && epochs[next_epoch + 1].true_time_s <= t) ++next_epoch;
    double clock_bias = std::nan(""), clock_drift = std::nan(""), outage = 0.0;
    if (!epochs.empty()) {
      const SimulatedEpoch& a = epochs[next_epoch];
      const SimulatedEpoch& b = epochs[std::min(next_epoch + 1, epochs.size() - 1)];
      const double span = b.true_time_s - a.true_time_s;
      const double fraction = span > 0.0 ? std::clamp((t - a.true_time_s) / span, 0.0, 1.0) : 0.0;
      clock_bias = a.clock_bias_m + fraction * (b.clock_bias_m - a.clock_bias_m);
      clock_drift = a.clock_drift_m_per_s + fraction * (b.clock_drift_m_per_s - a.clock_drift_m_per_s);
      outage = (a.in_outage || (fraction > 0.0 && b.in_outage)) ? 1.0 : 0.0;
    }
    point.extra_values = {accel_bias.x(), accel_bias.y(), accel_bias.z(), gyro_bias.x(), gyro_bias.y(), gyro_bias.z(),
                          clock_bias, clock_drift, outage};
    truth.points.push_back(point);
  }
  return truth;
}

}  // namespace

Dataset runScenario(const Scenario& scenario) {
  Dataset dataset;
  dataset.route = planRoute(scenario.route);
  const double start = scenario.route.start_time_s;
  const double end = start + dataset.route.duration_s;
  dataset.imu = synthesizeImu(dataset.route.trajectory, start, end, scenario.imu);
  dataset.wheel_speed = synthesizeWheelSpeed(dataset.route.trajectory, start, end, scenario.wheel_speed);
  const gnss::GnssTime start_time = gnss::GnssTime::fromGpsSeconds(start);
  const gnss::GnssTime end_time = gnss::GnssTime::fromGpsSeconds(end);
  dataset.navigation = scenario.navigation ? *scenario.navigation : nominalConstellation(start_time, end_time, scenario.nominal);
  gnss::EphemerisStore store;
  store.add(dataset.navigation);
  GnssSimulationOptions gnss_options = scenario.gnss;
  if (gnss_options.start_time_s == 0.0) gnss_options.start_time_s = std::ceil(start);
  if (gnss_options.end_time_s == 0.0) gnss_options.end_time_s = std::floor(end - 0.01);
  gnss_options.canyon.route_length_m = dataset.route.total_length_m;
  dataset.gnss = simulateGnss(dataset.route, store, satellitesOf(dataset.navigation, gnss_options.constellations), gnss_options);
  return dataset;
}

void writeDataset(const Scenario& scenario, const Dataset& dataset, const std::string& directory) {
  namespace fs = std::filesystem;
  fs::create_directories(directory);
  const fs::path base(directory);
  // RINEX observations and navigation.
  std::vector<gnss::ObservationEpoch> epochs;
  for (const SimulatedEpoch& epoch : dataset.gnss.epochs) {
    if (!epoch.in_outage) epochs.push_back(toObservationEpoch(epoch));
  }
  gnss::RinexObservationHeader header;
  header.marker_name = "RFGO_" + scenario.name;
  header.observer = "rfgo_sim";
  header.agency = "rfgo";
  header.receiver_type = "RFGO SIMULATED";
  header.antenna_type = "RFGO SIMULATED";
  header.approximate_position_m = dataset.route.trajectory.state(scenario.route.start_time_s).position_ecef_m;
  header.interval_s = 1.0 / scenario.gnss.rate_hz;
  header.leap_seconds = gnss::kCurrentGpsMinusUtcSeconds;
  header.comments = {"SIMULATED by rfgo_sim, scenario " + scenario.name, "truth: ground_truth.csv, gnss_truth.csv"};
  for (const gnss::Constellation c : scenario.gnss.constellations) {
    const std::string code = simulatedSignalCode(c);
    header.observation_types[c] = scenario.gnss.carrier_phase.enabled
                                      ? std::vector<std::string>{"C" + code, "L" + code, "D" + code, "S" + code}
                                      : std::vector<std::string>{"C" + code, "D" + code, "S" + code};
  }
  gnss::writeRinexObservationFile((base / (scenario.name + ".obs")).string(), header, epochs);
  gnss::RinexNavigationWriteOptions nav_options;
  nav_options.program = "rfgo_sim";
  gnss::writeRinexNavigationFile((base / (scenario.name + ".nav")).string(), dataset.navigation, nav_options);

  imu::writeImuCsv((base / "imu.csv").string(), dataset.imu.samples);
  vehicle::writeWheelSpeedCsv((base / "wheel_speed.csv").string(), dataset.wheel_speed);

  // Ground truth on the ground-truth-rate grid from the start (which holds the whole GNSS epoch seconds).
  std::vector<double> times;
  const double start = scenario.route.start_time_s;
  const double end = start + dataset.route.duration_s;
  if (scenario.ground_truth_rate_hz > 0.0) {
    const auto count = static_cast<long>(std::floor((end - start) * scenario.ground_truth_rate_hz + 1e-6));
    for (long k = 0; k <= count; ++k) times.push_back(start + static_cast<double>(k) / scenario.ground_truth_rate_hz);
  }
  const eval::Trajectory truth = groundTruth(dataset, times, start, scenario.imu.rate_hz);
  eval::RfgoCsvWriteOptions write_options;
  write_options.enu_origin = truth.enu_origin;
  eval::writeRfgoTrajectoryCsv((base / "ground_truth.csv").string(), truth, write_options);

  // Per-observation truth.
  std::ofstream gnss_truth(base / "gnss_truth.csv");
  if (!gnss_truth) throw std::runtime_error("cannot write " + (base / "gnss_truth.csv").string());
  gnss_truth << "# rfgo_sim per-observation truth (docs/formats.md); pseudorange = geometric_range + nlos_delay + "
                "receiver_clock - satellite_clock + ionosphere + troposphere + ephemeris_error + multipath + noise\n"
             << "gps_week,gps_tow_s,true_tow_s,satellite,signal,path,azimuth_deg,elevation_deg,cn0_dbhz,geometric_range_m,"
                "receiver_clock_m,receiver_clock_drift_m_per_s,satellite_clock_m,ionosphere_model_m,ionosphere_m,"
                "troposphere_model_m,troposphere_m,ephemeris_error_m,multipath_m,nlos_delay_m,noise_m,pseudorange_m,"
                "range_rate_m_per_s,doppler_hz,doppler_noise_hz,carrier_phase_cycles,phase_multipath_m,phase_noise_m,"
                "loss_of_lock_flags,new_lock,slip_cycles\n"
             << std::fixed;
  for (const SimulatedEpoch& epoch : dataset.gnss.epochs) {
    for (const SimulatedObservation& o : epoch.observations) {
      gnss_truth << epoch.receiver_time.gpsWeek() << "," << std::setprecision(3) << epoch.receiver_time.gpsTimeOfWeek()
                 << "," << std::setprecision(9) << gnss::GnssTime::fromGpsSeconds(epoch.true_time_s).gpsTimeOfWeek() << ","
                 << o.satellite.toString() << "," << o.signal_code << "," << pathName(o.path) << std::setprecision(4) << ","
                 << geodesy::radToDeg(o.azimuth_rad) << "," << geodesy::radToDeg(o.elevation_rad) << "," << o.cn0_dbhz
                 << "," << o.geometric_range_m << "," << epoch.clock_bias_m << "," << epoch.clock_drift_m_per_s << ","
                 << o.satellite_clock_m << "," << o.ionosphere_model_m << "," << o.ionosphere_m << ","
                 << o.troposphere_model_m << "," << o.troposphere_m << "," << o.ephemeris_error_m << "," << o.multipath_m
                 << "," << o.nlos_delay_m << "," << o.noise_m << "," << o.pseudorange_m << "," << o.range_rate_m_per_s
                 << "," << o.doppler_hz << "," << o.doppler_noise_hz << ",";
      if (o.has_carrier_phase) {
        gnss_truth << o.carrier_phase.phase_cycles << "," << o.carrier_phase.multipath_m << "," << o.carrier_phase.noise_m
                   << "," << static_cast<int>(o.carrier_phase.loss_of_lock_flags) << "," << (o.carrier_phase.new_lock ? 1 : 0)
                   << "," << o.carrier_phase.slip_cycles << "\n";
      } else {
        gnss_truth << ",,,,,\n";
      }
    }
  }
  // Summary.
  std::size_t observations = 0, nlos = 0, epochs_with_data = 0;
  for (const SimulatedEpoch& epoch : dataset.gnss.epochs) {
    observations += epoch.observations.size();
    if (!epoch.in_outage) ++epochs_with_data;
    for (const SimulatedObservation& o : epoch.observations) nlos += o.path == SignalPath::kNonLineOfSight ? 1 : 0;
  }
  std::ofstream summary(base / "summary.yaml");
  summary << "# rfgo_sim summary. THE DATA ARE SIMULATED.\n"
          << "scenario: " << scenario.name << "\n"
          << "seed_imu: " << scenario.imu.seed << "\nseed_gnss: " << scenario.gnss.seed << "\n"
          << std::setprecision(3) << std::fixed << "start_gps_week: " << gnss::GnssTime::fromGpsSeconds(start).gpsWeek()
          << "\nstart_gps_tow_s: " << gnss::GnssTime::fromGpsSeconds(start).gpsTimeOfWeek() << "\nduration_s: "
          << dataset.route.duration_s << "\nroute_length_m: " << dataset.route.total_length_m
          << "\nimu_samples: " << dataset.imu.samples.size() << "\nimu_rate_hz: " << scenario.imu.rate_hz
          << "\nwheel_speed_samples: " << dataset.wheel_speed.size() << "\nodometer_scale_error: " << std::setprecision(4)
          << scenario.wheel_speed.scale_error << std::setprecision(3)
          << "\ngnss_epochs: " << dataset.gnss.epochs.size() << "\ngnss_epochs_with_observations: " << epochs_with_data
          << "\nobservations: " << observations << "\nnlos_observations: " << nlos << "\nnlos_fraction: "
          << std::setprecision(4) << dataset.gnss.nlos_fraction << "\nbuilding_height_scale: " << dataset.gnss.height_scale
          << "\nnavigation: " << (scenario.navigation ? "given" : "nominal GPS+Galileo+BeiDou MEO constellation") << "\n";
}

}  // namespace rfgo::sim
