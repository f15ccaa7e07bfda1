#include "scenario_yaml.h"

#include <filesystem>

#include "rfgo/common/yaml_section.h"
#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/imu/imu_sample.h"

namespace rfgo::sim_tool {
namespace {

constexpr double kDeg = geodesy::kPi / 180.0;

/// A file named in the scenario, relative to it; it must be a regular file (not a directory, FIFO or device).
std::string resolve(yaml::Section& section, const YAML::Node& node, const std::string& key, const std::string& scenario_path,
                    const std::string& relative) {
  const std::filesystem::path candidate(relative);
  const std::string path =
      candidate.is_absolute() ? relative : (std::filesystem::path(scenario_path).parent_path() / candidate).string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) section.fail(node, key, "not a readable file: " + path);
  return path;
}

using schema::Range;

/// Reads `key` into `value` when given.
template <typename T>
void optional(yaml::Section& section, const std::string& key, T* value) {
  section.read(key, value);
}

/// Reads a number `key` into `value` when given; outside `range` is an error naming the file, line and key.
void optional(yaml::Section& section, const std::string& key, double* value, const Range& range) {
  section.readNumber(key, value, range);
}

// Physically possible values (a scenario is a road vehicle on the Earth's surface).
const Range kSpeedKmh = Range{0.0, 400.0, true, false, false};      // (0, 400] km/h
const Range kLengthM = Range{0.0, 1e7, true, false, false};          // (0, 10000 km]
const Range kDurationS = Range{0.0, 30.0 * 86400.0, true, false, false};
const Range kPositive = Range::positive();
const Range kNonNegative = Range::nonNegative();
const Range kCn0Dbhz = Range::between(0.0, 100.0);
const Range kRateHz = Range{0.0, 10000.0, true, false, false};
const Range kSeed = Range::between(0.0, 4294967295.0);

sim::RouteSegment readSegment(const yaml::Section& segments, const YAML::Node& node, const std::string& path) {
  yaml::Section item(node, segments.source(), path);
  sim::RouteSegment segment;
  if (item.has("stop")) {
    segment.type = sim::RouteSegment::Type::kStop;
    if (item.get("stop").IsMap()) {
      yaml::Section stop = item.child("stop");
      segment.stop_duration_s = stop.requiredNumber("duration_s", kDurationS);
      stop.finish();
    } else {
      segment.stop_duration_s = item.requiredNumber("stop", kDurationS);
    }
  } else if (item.has("straight")) {
    yaml::Section body = item.child("straight");
    segment.type = sim::RouteSegment::Type::kStraight;
    segment.length_m = body.requiredNumber("length_m", kLengthM);
    segment.speed_m_per_s = body.requiredNumber("speed_kmh", kSpeedKmh) / 3.6;
    double grade_percent = 0.0;
    optional(body, "grade_percent", &grade_percent, Range::between(-40.0, 40.0));
    segment.grade = grade_percent / 100.0;
    body.finish();
  } else if (item.has("turn")) {
    yaml::Section body = item.child("turn");
    segment.type = sim::RouteSegment::Type::kTurn;
    segment.turn_angle_rad = body.requiredNumber("angle_deg", Range::between(-3600.0, 3600.0)) * kDeg;
    segment.radius_m = body.requiredNumber("radius_m", Range{0.0, 1e5, true, false, false});
    segment.speed_m_per_s = body.requiredNumber("speed_kmh", kSpeedKmh) / 3.6;
    body.finish();
  } else {
    item.fail(node, "", "a segment is one of stop, straight, turn");
  }
  item.finish();  // a segment holds exactly one of them
  return segment;
}

gnss::Constellation constellationFromName(const yaml::Section& section, const YAML::Node& node) {
  const std::string name = section.as<std::string>(node, "constellations");
  if (name == "GPS" || name == "G") return gnss::Constellation::kGps;
  if (name == "Galileo" || name == "E") return gnss::Constellation::kGalileo;
  if (name == "BeiDou" || name == "C") return gnss::Constellation::kBeidou;
  if (name == "GLONASS" || name == "R") return gnss::Constellation::kGlonass;
  if (name == "QZSS" || name == "J") return gnss::Constellation::kQzss;
  section.fail(node, "constellations", "unknown constellation " + name + " (GPS, Galileo, BeiDou, GLONASS, QZSS)");
}

void readErrors(yaml::Section s, sim::GnssErrorOptions* e) {
  optional(s, "elevation_mask_deg", &e->elevation_mask_deg, Range::between(0.0, 90.0));
  optional(s, "cn0_zenith_dbhz", &e->cn0_zenith_dbhz, kCn0Dbhz);
  optional(s, "cn0_horizon_dbhz", &e->cn0_horizon_dbhz, kCn0Dbhz);
  optional(s, "cn0_fluctuation_std_dbhz", &e->cn0_fluctuation_std_dbhz, kNonNegative);
  optional(s, "cn0_fluctuation_time_s", &e->cn0_fluctuation_time_s, kPositive);
  optional(s, "tracking_threshold_dbhz", &e->tracking_threshold_dbhz, kCn0Dbhz);
  optional(s, "nlos_cn0_loss_db", &e->nlos_cn0_loss_db, kNonNegative);
  optional(s, "cn0_reference_dbhz", &e->cn0_reference_dbhz, kCn0Dbhz);
  optional(s, "pseudorange_noise_std_m", &e->pseudorange_noise_std_m, kNonNegative);
  optional(s, "doppler_noise_std_hz", &e->doppler_noise_std_hz, kNonNegative);
  optional(s, "multipath_std_m", &e->multipath_std_m, kNonNegative);
  optional(s, "multipath_elevation_scale_deg", &e->multipath_elevation_scale_deg, kPositive);
  optional(s, "multipath_time_s", &e->multipath_time_s, kPositive);
  optional(s, "ionosphere_residual_fraction_std", &e->ionosphere_residual_fraction_std, kNonNegative);
  optional(s, "troposphere_zenith_residual_std_m", &e->troposphere_zenith_residual_std_m, kNonNegative);
  optional(s, "ephemeris_range_error_std_m", &e->ephemeris_range_error_std_m, kNonNegative);
  optional(s, "ephemeris_error_time_s", &e->ephemeris_error_time_s, kPositive);
  optional(s, "clock_initial_bias_m", &e->clock_initial_bias_m, Range::between(-3e5, 3e5));
  optional(s, "clock_initial_drift_m_per_s", &e->clock_initial_drift_m_per_s, Range::between(-3e3, 3e3));
  optional(s, "clock_bias_random_walk_m_per_sqrt_s", &e->clock_bias_random_walk_m_per_sqrt_s, kNonNegative);
  optional(s, "clock_drift_random_walk_m_per_s_per_sqrt_s", &e->clock_drift_random_walk_m_per_s_per_sqrt_s, kNonNegative);
  s.finish();
}

void readCarrierPhase(yaml::Section s, sim::CarrierPhaseSimulationOptions* p) {
  if (!s.present()) return;
  optional(s, "enabled", &p->enabled);
  optional(s, "noise_std_m", &p->noise_std_m, kNonNegative);
  optional(s, "multipath_std_m", &p->multipath_std_m, kNonNegative);
  optional(s, "multipath_time_s", &p->multipath_time_s, kPositive);
  optional(s, "cycle_slip_rate_per_s", &p->cycle_slip_rate_per_s, kNonNegative);
  optional(s, "nlos_entry_slip_probability", &p->nlos_entry_slip_probability, Range::between(0.0, 1.0));
  optional(s, "unflagged_slip_fraction", &p->unflagged_slip_fraction, Range::between(0.0, 1.0));
  double maximum_slip_cycles = p->maximum_slip_cycles;
  s.readWholeNumber("maximum_slip_cycles", &maximum_slip_cycles, Range::between(1.0, 1e6));
  p->maximum_slip_cycles = static_cast<int>(maximum_slip_cycles);
  optional(s, "half_cycle_probability", &p->half_cycle_probability, Range::between(0.0, 1.0));
  optional(s, "half_cycle_resolution_s", &p->half_cycle_resolution_s, kNonNegative);
  s.finish();
}

void readCanyon(yaml::Section s, sim::UrbanCanyonOptions* c) {
  if (!s.present()) return;
  c->enabled = true;
  optional(s, "enabled", &c->enabled);
  optional(s, "street_width_m", &c->street_width_m, kPositive);
  optional(s, "lateral_offset_m", &c->lateral_offset_m, Range::finite());
  optional(s, "antenna_height_m", &c->antenna_height_m, Range::between(0.0, 100.0));
  optional(s, "block_length_m", &c->block_length_m, kPositive);
  optional(s, "gap_probability", &c->gap_probability, Range::between(0.0, 1.0));
  optional(s, "height_min_m", &c->height_min_m, kNonNegative);
  optional(s, "height_max_m", &c->height_max_m, kNonNegative);
  optional(s, "height_scale", &c->height_scale, kNonNegative);
  optional(s, "max_ray_distance_m", &c->max_ray_distance_m, kPositive);
  double seed = static_cast<double>(c->seed);
  s.readWholeNumber("seed", &seed, kSeed);
  c->seed = static_cast<std::uint64_t>(seed);
  if (c->height_min_m > c->height_max_m) s.failHere("height_max_m", "must not be below height_min_m");
  s.finish();
}

// The `wheel_speed` section: rate, scale error, noise, quantization and the odometer's place in the body.
void readWheelSpeed(yaml::Section s, sim::WheelSpeedSynthesisOptions* w) {
  optional(s, "rate_hz", &w->rate_hz, kRateHz);
  optional(s, "scale_error", &w->scale_error, Range::between(-0.5, 0.5));
  optional(s, "noise_std_m_per_s", &w->noise_std_m_per_s, kNonNegative);
  optional(s, "resolution_m_per_s", &w->resolution_m_per_s, kNonNegative);
  const YAML::Node lever_arm = s.get("odometer_lever_arm_body_m");
  if (lever_arm.IsDefined()) {
    if (!lever_arm.IsSequence() || lever_arm.size() != 3) s.fail(lever_arm, "odometer_lever_arm_body_m", "must be a list of 3 numbers [m]");
    for (std::size_t i = 0; i < 3; ++i) {
      w->odometer_lever_arm_body_m[static_cast<Eigen::Index>(i)] = s.as<double>(lever_arm[i], "odometer_lever_arm_body_m");
    }
  }
  s.finish();
}

YAML::Node requiredList(yaml::Section& section, const std::string& key) {
  const YAML::Node list = section.get(key);
  if (list.IsDefined() && !list.IsSequence()) section.fail(list, key, "must be a list");
  return list;
}

/// The scenario of the file `path` (see loadScenarioYaml).
sim::Scenario readScenario(const std::string& path) {
  yaml::Section root(yaml::loadFile(path, "scenario file"), path, "");
  sim::Scenario scenario;
  scenario.name = std::filesystem::path(path).stem().string();
  optional(root, "name", &scenario.name);
  double seed_value = 1.0;
  root.readWholeNumber("seed", &seed_value, kSeed);
  const auto seed = static_cast<std::uint64_t>(seed_value);
  if (!root.has("start")) root.fail(root.node(), "start", "missing (gps_week, gps_tow_s)");
  yaml::Section start = root.child("start");
  scenario.route.start_time_s =
      gnss::GnssTime::fromGpsWeekSeconds(static_cast<int>(start.requiredNumber("gps_week", Range::between(0.0, 9999.0))),
                                         start.requiredNumber("gps_tow_s", Range{0.0, 604800.0, false, true, false}))
          .gpsSeconds();
  start.finish();
  if (!root.has("origin")) root.fail(root.node(), "origin", "missing (lat_deg, lon_deg, height_m)");
  yaml::Section origin = root.child("origin");
  scenario.route.origin = {origin.requiredNumber("lat_deg", Range::between(-90.0, 90.0)) * kDeg,
                           origin.requiredNumber("lon_deg", Range::between(-180.0, 360.0)) * kDeg,
                           origin.requiredNumber("height_m", Range::between(-1000.0, 10000.0))};
  origin.finish();
  double initial_heading_deg = 0.0;
  optional(root, "initial_heading_deg", &initial_heading_deg, Range::between(-3600.0, 3600.0));
  scenario.route.initial_heading_rad = initial_heading_deg * kDeg;

  yaml::Section route = root.child("route");
  const YAML::Node segments = requiredList(route, "segments");
  if (!segments.IsDefined()) root.failHere("route", "missing list route.segments");
  optional(route, "max_acceleration_m_per_s2", &scenario.route.max_acceleration_m_per_s2, Range{0.0, 20.0, true, false, false});
  optional(route, "max_deceleration_m_per_s2", &scenario.route.max_deceleration_m_per_s2, Range{0.0, 20.0, true, false, false});
  optional(route, "max_lateral_acceleration_m_per_s2", &scenario.route.max_lateral_acceleration_m_per_s2, Range{0.0, 20.0, true, false, false});
  optional(route, "transition_length_m", &scenario.route.transition_length_m, kNonNegative);
  optional(route, "antenna_height_m", &scenario.route.antenna_height_m, Range::between(0.0, 100.0));
  double side_slip_deg_per_m_per_s2 = scenario.route.trajectory.side_slip_rad_per_m_per_s2 / kDeg;
  optional(route, "side_slip_deg_per_m_per_s2", &side_slip_deg_per_m_per_s2, Range::between(0.0, 10.0));
  scenario.route.trajectory.side_slip_rad_per_m_per_s2 = side_slip_deg_per_m_per_s2 * kDeg;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    scenario.route.segments.push_back(readSegment(route, segments[i], route.qualified("segments[" + std::to_string(i) + "]")));
  }
  route.finish();

  yaml::Section imu = root.child("imu");
  scenario.imu.seed = seed * 7919u + 3u;
  if (imu.present()) {
    optional(imu, "rate_hz", &scenario.imu.rate_hz, kRateHz);
    std::string noise_yaml;
    if (imu.read("noise_yaml", &noise_yaml)) {
      scenario.imu.noise = imu::loadImuNoiseYaml(resolve(imu, imu.get("noise_yaml"), "noise_yaml", path, noise_yaml));
    }
    scenario.imu.add_noise = true;
    optional(imu, "add_noise", &scenario.imu.add_noise);
    double gyro_bias_std_deg_per_s = 0.0, accel_bias_std_m_per_s2 = 0.0;
    optional(imu, "initial_gyro_bias_std_deg_per_s", &gyro_bias_std_deg_per_s, kNonNegative);
    optional(imu, "initial_accel_bias_std_m_per_s2", &accel_bias_std_m_per_s2, kNonNegative);
    scenario.imu.initial_gyro_bias_std_rad_per_s = gyro_bias_std_deg_per_s * kDeg;
    scenario.imu.initial_accel_bias_std_m_per_s2 = accel_bias_std_m_per_s2;
  }
  imu.finish();
  scenario.wheel_speed.seed = seed * 6700417u + 11u;
  readWheelSpeed(root.child("wheel_speed"), &scenario.wheel_speed);

  yaml::Section gnss_section = root.child("gnss");
  scenario.gnss.seed = seed * 104729u + 5u;
  scenario.nominal.seed = seed * 1299709u + 7u;
  if (gnss_section.present()) {
    scenario.gnss.rate_hz = 1.0;
    optional(gnss_section, "rate_hz", &scenario.gnss.rate_hz, kRateHz);
    const YAML::Node constellations = requiredList(gnss_section, "constellations");
    if (constellations.IsDefined()) {
      scenario.gnss.constellations.clear();
      for (const YAML::Node& name : constellations) {
        scenario.gnss.constellations.push_back(constellationFromName(gnss_section, name));
      }
    }
    readErrors(gnss_section.child("errors"), &scenario.gnss.errors);
    readCanyon(gnss_section.child("canyon"), &scenario.gnss.canyon);
    readCarrierPhase(gnss_section.child("carrier_phase"), &scenario.gnss.carrier_phase);
    scenario.gnss.canyon.seed = seed * 15485863u + scenario.gnss.canyon.seed;
    scenario.gnss.target_nlos_fraction = -1.0;
    optional(gnss_section, "target_nlos_fraction", &scenario.gnss.target_nlos_fraction, Range::between(0.0, 1.0));
    const YAML::Node outages = requiredList(gnss_section, "outages");
    for (std::size_t i = 0; outages.IsDefined() && i < outages.size(); ++i) {
      yaml::Section outage(outages[i], path, gnss_section.qualified("outages[" + std::to_string(i) + "]"));
      const double begin = scenario.route.start_time_s + outage.requiredNumber("start_s", kNonNegative);
      scenario.gnss.outages.push_back({begin, begin + outage.requiredNumber("duration_s", kDurationS)});
      outage.finish();
    }
    const YAML::Node navigation_files = requiredList(gnss_section, "navigation");
    if (navigation_files.IsDefined()) {
      gnss::NavigationData navigation;
      for (const YAML::Node& file : navigation_files) {
        const std::string name = gnss_section.as<std::string>(file, "navigation");
        navigation.merge(gnss::readRinexNavigation(resolve(gnss_section, file, "navigation", path, name)).data);
      }
      scenario.navigation = navigation;
    }
  }
  gnss_section.finish();
  optional(root, "ground_truth_rate_hz", &scenario.ground_truth_rate_hz, kRateHz);
  root.finish();
  return scenario;
}

}  // namespace

sim::Scenario loadScenarioYaml(const std::string& path) {
  // Every yaml-cpp exception that the reading does not turn into a named error is still one about `path`.
  return yaml::guarded(path, "", [&] { return readScenario(path); });
}

}  // namespace rfgo::sim_tool
