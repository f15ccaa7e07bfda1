#include "rfgo/sim/gnss_simulator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "rfgo/gnss/atmosphere.h"
#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/line_of_sight.h"
#include "rfgo/gnss/observation_model.h"

namespace rfgo::sim {
namespace {

using gnss::Constellation;
constexpr double kC = gnss::kSpeedOfLightMPerS;
constexpr double kDeg = geodesy::kPi / 180.0;

/// Geometry of one satellite at one epoch (everything that does not depend on random errors).
struct SatelliteGeometry {
  gnss::SatelliteId satellite;
  std::string code;
  double frequency_hz = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< at transmission, Earth-fixed frame of transmission
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  double range_m = 0.0;             ///< direct, Sagnac included
  double range_rate_m_per_s = 0.0;  ///< direct
  double satellite_clock_m = 0.0, satellite_clock_drift_m_per_s = 0.0;
  double azimuth_rad = 0.0, elevation_rad = 0.0;
  double ionosphere_model_m = 0.0, troposphere_model_m = 0.0;
};

struct EpochGeometry {
  double true_time_s = 0.0;
  VehicleState vehicle;
  double distance_m = 0.0, heading_rad = 0.0;
  std::vector<SatelliteGeometry> satellites;
};

/// Route distance and path heading at a time, from the planned samples.
void routeAt(const Route& route, double time_s, double* distance_m, double* heading_rad) {
  const std::vector<PlannedSample>& planned = route.planned;
  if (planned.size() < 2) {
    *distance_m = planned.empty() ? 0.0 : planned.front().distance_m;
    *heading_rad = planned.empty() ? 0.0 : planned.front().heading_rad;
    return;
  }
  const double interval = planned[1].time_s - planned[0].time_s;
  const double position = std::clamp((time_s - planned.front().time_s) / interval, 0.0, planned.size() - 1.0);
  const auto index = std::min(static_cast<std::size_t>(position), planned.size() - 2);
  const double fraction = position - static_cast<double>(index);
  *distance_m = planned[index].distance_m + fraction * (planned[index + 1].distance_m - planned[index].distance_m);
  *heading_rad = planned[index].heading_rad + fraction * (planned[index + 1].heading_rad - planned[index].heading_rad);
}

double ionosphereModel(const gnss::EphemerisStore& store, const gnss::SatelliteId& satellite, double frequency_hz,
                       const geodesy::Geodetic& receiver, double azimuth, double elevation, const gnss::GnssTime& time) {
  const gnss::IonosphereCoefficients& iono = store.ionosphere();
  if (satellite.constellation == Constellation::kBeidou && iono.beidou.valid) {
    const double bdt_tow = time.toSystemWeekSeconds(gnss::TimeSystem::kBeidou, gnss::kCurrentGpsMinusUtcSeconds).second;
    const double ratio = gnss::kBeidouB1iFrequencyHz / frequency_hz;
    return gnss::klobucharBeidouDelayM(iono.beidou, receiver, azimuth, elevation, bdt_tow) * ratio * ratio;
  }
  if (!iono.gps.valid) return 0.0;
  const double ratio = gnss::kGpsL1FrequencyHz / frequency_hz;
  return gnss::klobucharGpsDelayM(iono.gps, receiver, azimuth, elevation, time.gpsTimeOfWeek()) * ratio * ratio;
}

EpochGeometry epochGeometry(const Route& route, const gnss::EphemerisStore& store,
                            const std::vector<gnss::SatelliteId>& satellites, double true_time_s, double mask_rad) {
  EpochGeometry geometry;
  geometry.true_time_s = true_time_s;
  geometry.vehicle = route.trajectory.state(true_time_s);
  routeAt(route, true_time_s, &geometry.distance_m, &geometry.heading_rad);
  const Eigen::Vector3d& receiver = geometry.vehicle.position_ecef_m;
  const gnss::GnssTime reception = gnss::GnssTime::fromGpsSeconds(true_time_s);
  for (const gnss::SatelliteId& satellite : satellites) {
    SatelliteGeometry g;
    g.satellite = satellite;
    g.code = simulatedSignalCode(satellite.constellation);
    int channel = 0;
    if (satellite.constellation == Constellation::kGlonass && !store.glonassFrequencyChannel(satellite.prn, &channel)) continue;
    g.frequency_hz = gnss::signalFrequencyHz(satellite.constellation, g.code, channel);
    if (g.frequency_hz <= 0.0) continue;
    double flight_s = 0.075;
    gnss::SatelliteEvaluation evaluation;
    for (int iteration = 0; iteration < 4; ++iteration) {
      evaluation = store.evaluate(satellite, reception - flight_s, g.code);
      if (!evaluation.valid) break;
      flight_s = gnss::signalFlightTimeS(evaluation.state.position_m, receiver);
    }
    if (!evaluation.valid) continue;
    g.position_m = evaluation.state.position_m;
    g.velocity_m_per_s = evaluation.state.velocity_m_per_s;
    const gnss::LineOfSight line = gnss::computeLineOfSight(g.position_m, receiver);
    if (line.elevation_rad < mask_rad) continue;
    g.range_m = gnss::modelledRangeM(g.position_m, receiver);
    g.azimuth_rad = line.azimuth_rad;
    g.elevation_rad = line.elevation_rad;
    g.range_rate_m_per_s = gnss::modelledRangeRateMPerS(g.position_m, g.velocity_m_per_s, receiver,
                                                        geometry.vehicle.velocity_ecef_m_per_s);
    g.satellite_clock_m = kC * (evaluation.state.clock_offset_s - evaluation.group_delay_s);
    g.satellite_clock_drift_m_per_s = kC * evaluation.state.clock_drift_s_per_s;
    g.ionosphere_model_m = ionosphereModel(store, satellite, g.frequency_hz, geometry.vehicle.geodetic, g.azimuth_rad,
                                           g.elevation_rad, reception);
    g.troposphere_model_m = gnss::saastamoinenSlantDelayM(geometry.vehicle.geodetic, g.elevation_rad);
    geometry.satellites.push_back(g);
  }
  return geometry;
}

double nominalCn0(const GnssErrorOptions& errors, double elevation_rad) {
  return errors.cn0_horizon_dbhz + (errors.cn0_zenith_dbhz - errors.cn0_horizon_dbhz) * std::sin(elevation_rad);
}

/// NLOS fraction over the drive for a building-height scale, with the nominal C/N0 (no fluctuation).
double nlosFraction(const std::vector<EpochGeometry>& epochs, UrbanCanyon* canyon, const GnssErrorOptions& errors,
                    double scale) {
  canyon->setHeightScale(scale);
  std::size_t received = 0, nlos = 0;
  for (const EpochGeometry& epoch : epochs) {
    for (const SatelliteGeometry& g : epoch.satellites) {
      const CanyonClassification c = canyon->classify(g.azimuth_rad, g.elevation_rad, epoch.heading_rad, epoch.distance_m);
      const double cn0 = nominalCn0(errors, g.elevation_rad);
      if (c.path == SignalPath::kLineOfSight && cn0 >= errors.tracking_threshold_dbhz) ++received;
      if (c.path == SignalPath::kNonLineOfSight && cn0 - errors.nlos_cn0_loss_db >= errors.tracking_threshold_dbhz) {
        ++received;
        ++nlos;
      }
    }
  }
  return received > 0 ? static_cast<double>(nlos) / received : 0.0;
}

/// The height scale whose NLOS fraction is nearest the target (log scan, then bisection where it brackets).
double calibrateHeightScale(const std::vector<EpochGeometry>& epochs, UrbanCanyon* canyon,
                            const GnssErrorOptions& errors, double target) {
  double best_scale = 1.0, best_error = 1e9;
  double previous_scale = 0.0, previous_fraction = 0.0;
  for (int i = 0; i <= 40; ++i) {
    const double scale = 0.05 * std::pow(100.0, i / 40.0);  // 0.05 .. 5
    const double fraction = nlosFraction(epochs, canyon, errors, scale);
    if (std::abs(fraction - target) < best_error) {
      best_error = std::abs(fraction - target);
      best_scale = scale;
    }
    if (i > 0 && (previous_fraction - target) * (fraction - target) < 0.0) {
      double low = previous_scale, high = scale, low_fraction = previous_fraction;
      for (int step = 0; step < 30; ++step) {
        const double middle = 0.5 * (low + high);
        const double middle_fraction = nlosFraction(epochs, canyon, errors, middle);
        if (std::abs(middle_fraction - target) < best_error) {
          best_error = std::abs(middle_fraction - target);
          best_scale = middle;
        }
        if ((low_fraction - target) * (middle_fraction - target) <= 0.0) {
          high = middle;
        } else {
          low = middle;
          low_fraction = middle_fraction;
        }
      }
      break;
    }
    previous_scale = scale;
    previous_fraction = fraction;
  }
  canyon->setHeightScale(best_scale);
  return best_scale;
}

/// Per-satellite random error state.
struct SatelliteErrors {
  double last_time_s = -1e300;
  double ephemeris_m = 0.0;
  double multipath_unit = 0.0;   ///< unit-variance Gauss-Markov state (scaled by sigma(E))
  double cn0_fluctuation_db = 0.0;
  double ionosphere_fraction = 0.0;
};

double gaussMarkovStep(double value, double dt_s, double time_constant_s, double standard_deviation, double normal) {
  const double phi = std::exp(-std::max(0.0, dt_s) / time_constant_s);
  return phi * value + standard_deviation * std::sqrt(1.0 - phi * phi) * normal;
}

}  // namespace

std::string simulatedSignalCode(gnss::Constellation constellation) {
  return constellation == Constellation::kBeidou ? "2I" : "1C";
}

std::vector<gnss::SatelliteId> satellitesOf(const gnss::NavigationData& navigation,
                                            const std::vector<gnss::Constellation>& constellations) {
  std::set<gnss::SatelliteId> found;
  auto wanted = [&](Constellation c) { return std::find(constellations.begin(), constellations.end(), c) != constellations.end(); };
  for (const gnss::KeplerEphemeris& e : navigation.kepler) {
    if (wanted(e.satellite.constellation)) found.insert(e.satellite);
  }
  for (const gnss::GlonassEphemeris& e : navigation.glonass) {
    if (wanted(e.satellite.constellation)) found.insert(e.satellite);
  }
  return {found.begin(), found.end()};
}

GnssSimulation simulateGnss(const Route& route, const gnss::EphemerisStore& store,
                            const std::vector<gnss::SatelliteId>& satellites, const GnssSimulationOptions& options) {
  const GnssErrorOptions& errors = options.errors;
  const double mask_rad = errors.elevation_mask_deg * kDeg;
  std::mt19937_64 clock_random(options.seed * 1000003u + 1u), error_random(options.seed * 1000003u + 2u);
  std::normal_distribution<double> normal(0.0, 1.0);

  // Pass 1: the receiver clock and the geometry of every epoch.
  const double interval_s = 1.0 / options.rate_hz;
  const auto epoch_count = static_cast<std::size_t>(std::floor((options.end_time_s - options.start_time_s) * options.rate_hz + 1e-6)) + 1;
  std::vector<double> clock_bias(epoch_count), clock_drift(epoch_count);
  double bias = errors.clock_initial_bias_m, drift = errors.clock_initial_drift_m_per_s;
  for (std::size_t k = 0; k < epoch_count; ++k) {
    clock_bias[k] = bias;
    clock_drift[k] = drift;
    bias += drift * interval_s + errors.clock_bias_random_walk_m_per_sqrt_s * std::sqrt(interval_s) * normal(clock_random);
    drift += errors.clock_drift_random_walk_m_per_s_per_sqrt_s * std::sqrt(interval_s) * normal(clock_random);
  }
  std::vector<EpochGeometry> geometry(epoch_count);
  std::vector<bool> outage(epoch_count, false);
  for (std::size_t k = 0; k < epoch_count; ++k) {
    const double receiver_time = options.start_time_s + static_cast<double>(k) * interval_s;
    const double true_time = receiver_time - clock_bias[k] / kC;
    for (const OutageInterval& interval : options.outages) outage[k] = outage[k] || interval.contains(true_time);
    if (outage[k]) {
      geometry[k].true_time_s = true_time;
      geometry[k].vehicle = route.trajectory.state(true_time);
      continue;
    }
    geometry[k] = epochGeometry(route, store, satellites, true_time, mask_rad);
  }

  UrbanCanyonOptions canyon_options = options.canyon;
  canyon_options.route_length_m = std::max(canyon_options.route_length_m, route.total_length_m);
  UrbanCanyon canyon(canyon_options);
  GnssSimulation simulation;
  simulation.height_scale = canyon_options.height_scale;
  if (canyon_options.enabled && options.target_nlos_fraction > 0.0 && options.target_nlos_fraction < 1.0) {
    simulation.height_scale = calibrateHeightScale(geometry, &canyon, errors, options.target_nlos_fraction);
  }

  // Pass 2: classification and errors.
  std::map<gnss::SatelliteId, SatelliteErrors> satellite_errors;
  CarrierPhaseTracker phase_tracker(options.carrier_phase, options.seed);
  const double zenith_troposphere_residual_m = errors.troposphere_zenith_residual_std_m * normal(error_random);
  std::size_t received = 0, nlos = 0;
  for (std::size_t k = 0; k < epoch_count; ++k) {
    SimulatedEpoch epoch;
    epoch.receiver_time = gnss::GnssTime::fromGpsSeconds(options.start_time_s) + static_cast<double>(k) * interval_s;
    epoch.true_time_s = geometry[k].true_time_s;
    epoch.clock_bias_m = clock_bias[k];
    epoch.clock_drift_m_per_s = clock_drift[k];
    epoch.in_outage = outage[k];
    const EpochGeometry& epoch_geometry = geometry[k];
    const VehicleState& vehicle = epoch_geometry.vehicle;
    const Eigen::Matrix3d ecef_from_enu = ecefFromEnuRotation(vehicle.geodetic);
    const Eigen::Vector3d right_enu(std::cos(epoch_geometry.heading_rad), -std::sin(epoch_geometry.heading_rad), 0.0);
    for (const SatelliteGeometry& g : epoch_geometry.satellites) {
      SatelliteErrors& state = satellite_errors[g.satellite];
      const bool first = state.last_time_s < -1e299;
      const double dt = first ? 1e9 : epoch.true_time_s - state.last_time_s;
      state.last_time_s = epoch.true_time_s;
      state.ephemeris_m = gaussMarkovStep(state.ephemeris_m, dt, errors.ephemeris_error_time_s,
                                          errors.ephemeris_range_error_std_m, normal(error_random));
      state.multipath_unit = gaussMarkovStep(state.multipath_unit, dt, errors.multipath_time_s, 1.0, normal(error_random));
      state.cn0_fluctuation_db = gaussMarkovStep(state.cn0_fluctuation_db, dt, errors.cn0_fluctuation_time_s,
                                                 errors.cn0_fluctuation_std_dbhz, normal(error_random));
      if (first) state.ionosphere_fraction = errors.ionosphere_residual_fraction_std * normal(error_random);
      const double noise_unit = normal(error_random), doppler_unit = normal(error_random);

      const CanyonClassification c =
          canyon.classify(g.azimuth_rad, g.elevation_rad, epoch_geometry.heading_rad, epoch_geometry.distance_m);
      if (c.path == SignalPath::kBlocked) {
        ++epoch.blocked_count;
        continue;
      }
      SimulatedObservation o;
      o.satellite = g.satellite;
      o.signal_code = g.code;
      o.frequency_hz = g.frequency_hz;
      o.path = c.path;
      o.azimuth_rad = g.azimuth_rad;
      o.elevation_rad = g.elevation_rad;
      o.cn0_dbhz = nominalCn0(errors, g.elevation_rad) + state.cn0_fluctuation_db -
                   (c.path == SignalPath::kNonLineOfSight ? errors.nlos_cn0_loss_db : 0.0);
      if (o.cn0_dbhz < errors.tracking_threshold_dbhz) continue;
      o.geometric_range_m = g.range_m;
      o.range_rate_m_per_s = g.range_rate_m_per_s;
      if (c.path == SignalPath::kNonLineOfSight) {
        // The mirror-image antenna across the reflecting wall sees the satellite directly.
        const Eigen::Vector3d towards_wall = (c.reflection_on_right ? 1.0 : -1.0) * (ecef_from_enu * right_enu);
        const Eigen::Vector3d mirror = vehicle.position_ecef_m + 2.0 * c.reflecting_wall_distance_m * towards_wall;
        const Eigen::Vector3d velocity = vehicle.velocity_ecef_m_per_s;
        const Eigen::Vector3d mirror_velocity = velocity - 2.0 * velocity.dot(towards_wall) * towards_wall;
        o.nlos_delay_m = gnss::modelledRangeM(g.position_m, mirror) - g.range_m;
        o.range_rate_m_per_s = gnss::modelledRangeRateMPerS(g.position_m, g.velocity_m_per_s, mirror, mirror_velocity);
      }
      o.satellite_clock_m = g.satellite_clock_m;
      o.ionosphere_model_m = g.ionosphere_model_m;
      o.ionosphere_m = g.ionosphere_model_m * (1.0 + state.ionosphere_fraction);
      o.troposphere_model_m = g.troposphere_model_m;
      o.troposphere_m = g.troposphere_model_m + zenith_troposphere_residual_m / std::sin(g.elevation_rad);
      o.ephemeris_error_m = state.ephemeris_m;
      o.multipath_m = errors.multipath_std_m * std::exp(-g.elevation_rad / (errors.multipath_elevation_scale_deg * kDeg)) *
                      state.multipath_unit;
      const double noise_scale = std::pow(10.0, (errors.cn0_reference_dbhz - o.cn0_dbhz) / 20.0);
      o.noise_m = errors.pseudorange_noise_std_m * noise_scale * noise_unit;
      o.doppler_noise_hz = errors.doppler_noise_std_hz * noise_scale * doppler_unit;
      o.pseudorange_m = o.geometric_range_m + o.nlos_delay_m + epoch.clock_bias_m - o.satellite_clock_m + o.ionosphere_m +
                        o.troposphere_m + o.ephemeris_error_m + o.multipath_m + o.noise_m;
      const double measured_rate =
          o.range_rate_m_per_s + epoch.clock_drift_m_per_s - g.satellite_clock_drift_m_per_s;
      o.doppler_hz = gnss::dopplerFromRangeRateHz(measured_rate, g.frequency_hz) + o.doppler_noise_hz;
      if (options.carrier_phase.enabled) {
        const double phase_range_m = o.geometric_range_m + o.nlos_delay_m + epoch.clock_bias_m - o.satellite_clock_m -
                                     o.ionosphere_m + o.troposphere_m + o.ephemeris_error_m;
        o.carrier_phase = phase_tracker.observe(g.satellite, epoch.true_time_s, interval_s, o.path, phase_range_m,
                                                g.frequency_hz, noise_scale);
        o.has_carrier_phase = true;
      }
      ++received;
      if (o.path == SignalPath::kNonLineOfSight) ++nlos;
      epoch.observations.push_back(o);
    }
    simulation.epochs.push_back(std::move(epoch));
  }
  simulation.nlos_fraction = received > 0 ? static_cast<double>(nlos) / received : 0.0;
  return simulation;
}

gnss::ObservationEpoch toObservationEpoch(const SimulatedEpoch& epoch) {
  gnss::ObservationEpoch out;
  out.time = epoch.receiver_time;
  for (const SimulatedObservation& o : epoch.observations) {
    gnss::SatelliteObservation satellite;
    satellite.satellite = o.satellite;
    gnss::SignalObservation signal;
    signal.code = o.signal_code;
    signal.pseudorange_m = o.pseudorange_m;
    signal.doppler_hz = o.doppler_hz;
    signal.cn0_dbhz = o.cn0_dbhz;
    if (o.has_carrier_phase) {
      signal.carrier_phase_cycles = o.carrier_phase.phase_cycles;
      signal.loss_of_lock_flags = o.carrier_phase.loss_of_lock_flags;
    }
    satellite.signals.push_back(signal);
    out.satellites.push_back(satellite);
  }
  return out;
}

}  // namespace rfgo::sim
