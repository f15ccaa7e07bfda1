#pragma once
// Test helper: hand-constructed broadcast ephemerides and exactly simulated observations, so that the
// measurement model and SPP can be checked against a known truth. The simulation does not call the
// observation model it is meant to check: the range is the exact light-time solution in the rotating frame
// (the satellite rotated by Omega_e tau), and the Doppler the central difference of that range over time.
#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

#include "rfgo/common/geodesy.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/line_of_sight.h"
#include "rfgo/gnss/observation.h"

namespace rfgo::gnss::test {

inline KeplerEphemeris makeKepler(Constellation constellation, int prn, const GnssTime& toe, double node_rad,
                                  double mean_anomaly_rad, double inclination_rad, double sqrt_a) {
  KeplerEphemeris eph;
  eph.satellite = {constellation, prn};
  eph.toe = eph.toc = eph.transmission_time = toe;
  eph.transmission_time = toe + (-3600.0);
  eph.sqrt_semi_major_axis_sqrt_m = sqrt_a;
  eph.eccentricity = 0.005 + 0.001 * (prn % 5);
  eph.inclination_rad = inclination_rad;
  eph.right_ascension_rad = node_rad;
  eph.right_ascension_rate_rad_per_s = -8e-9;
  eph.argument_of_perigee_rad = 0.3 * prn;
  eph.mean_anomaly_rad = mean_anomaly_rad;
  eph.mean_motion_difference_rad_per_s = 4e-9;
  eph.cuc_rad = 1e-6, eph.cus_rad = 5e-6, eph.crc_m = 200.0, eph.crs_m = 20.0, eph.cic_rad = 1e-7, eph.cis_rad = -1e-7;
  eph.clock_bias_s = 1e-4 * std::sin(prn);
  eph.clock_drift_s_per_s = 1e-11 * std::cos(prn);
  eph.iode = eph.iodc = 10 + prn;
  eph.accuracy_m = 2.0;
  eph.tgd1_s = -5e-9;
  eph.tgd2_s = 2e-9;
  eph.data_sources = constellation == Constellation::kGalileo ? 517 : 0;
  return eph;
}

/// 24 GPS (6 planes) and 12 BeiDou MEO (3 planes) ephemerides with toe at `toe`.
inline std::vector<KeplerEphemeris> makeConstellation(const GnssTime& toe) {
  std::vector<KeplerEphemeris> all;
  for (int prn = 1; prn <= 24; ++prn) {
    const int plane = (prn - 1) / 4, slot = (prn - 1) % 4;
    all.push_back(makeKepler(Constellation::kGps, prn, toe, plane * geodesy::kPi / 3.0,
                             slot * geodesy::kPi / 2.0 + plane * 0.4, 55.0 * geodesy::kPi / 180.0, 5153.7));
  }
  for (int i = 0; i < 12; ++i) {
    const int plane = i / 4, slot = i % 4;
    all.push_back(makeKepler(Constellation::kBeidou, 19 + i, toe, plane * 2.0 * geodesy::kPi / 3.0 + 0.2,
                             slot * geodesy::kPi / 2.0 + plane * 0.7, 55.0 * geodesy::kPi / 180.0, 5282.6));
  }
  return all;
}

/// Truth of a simulated receiver.
struct ReceiverTruth {
  Eigen::Vector3d position_m;
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  GnssTime true_time;
  double gps_clock_s = 1e-4;         ///< receiver clock - GPST
  double beidou_bias_s = 2e-8;       ///< BeiDou clock - GPS clock
  double glonass_bias_s = -5e-8;     ///< GLONASS clock - GPS clock
  double clock_drift_s_per_s = 1e-7;
};

inline std::string simulatedCode(Constellation constellation) {
  return constellation == Constellation::kBeidou ? "2I" : "1C";
}

/// A satellite position of the Earth-fixed frame at transmission, seen in the frame at reception: rotated by
/// Omega_e tau about z (the exact form of the Sagnac effect).
inline Eigen::Vector3d rotatedIntoReceptionFrame(const Eigen::Vector3d& position_m, double flight_time_s) {
  const double angle = 7.2921151467e-5 * flight_time_s;
  return Eigen::Vector3d(std::cos(angle) * position_m.x() + std::sin(angle) * position_m.y(),
                         -std::sin(angle) * position_m.x() + std::cos(angle) * position_m.y(), position_m.z());
}

/// Exact range [m] in the reception frame with the light-time iteration, receiver at `receiver_m` at `time`.
inline double exactRangeM(const EphemerisStore& store, const SatelliteId& id, const std::string& code,
                          const GnssTime& time, const Eigen::Vector3d& receiver_m, double* flight_time_s,
                          SatelliteEvaluation* evaluation) {
  double tau = 0.07;
  for (int i = 0; i < 10; ++i) {
    *evaluation = store.evaluate(id, time + (-tau), code);
    tau = (rotatedIntoReceptionFrame(evaluation->state.position_m, tau) - receiver_m).norm() / 299792458.0;
  }
  *flight_time_s = tau;
  return tau * 299792458.0;
}

/// Range rate [m/s] as the central difference over time of the exact range: at t +- h the satellite position
/// propagated along its orbit (to t +- h - tau, the flight time held at its value at the epoch: the range-rate
/// model neglects the light-time rate, see observation_model.h), the receiver moved at its velocity, and the
/// satellite rotated by Omega_e times the flight time of that geometry.
inline double differencedRangeRateMPerS(const EphemerisStore& store, const SatelliteId& id, const std::string& code,
                                        const ReceiverTruth& truth, double flight_time_s) {
  constexpr double kStepS = 0.05;
  double range[2];
  for (int side = 0; side < 2; ++side) {
    const double dt = side == 0 ? -kStepS : kStepS;
    const SatelliteEvaluation evaluation = store.evaluate(id, truth.true_time + (dt - flight_time_s), code);
    const Eigen::Vector3d receiver = truth.position_m + dt * truth.velocity_m_per_s;
    double tau = flight_time_s;
    for (int i = 0; i < 5; ++i) {
      tau = (rotatedIntoReceptionFrame(evaluation.state.position_m, tau) - receiver).norm() / 299792458.0;
    }
    range[side] = tau * 299792458.0;
  }
  return (range[1] - range[0]) / (2.0 * kStepS);
}

/// Exact pseudorange and Doppler of every listed satellite above `min_elevation_rad`, no atmosphere.
/// Returns the epoch time-tagged by the receiver clock.
inline ObservationEpoch simulateEpoch(const EphemerisStore& store, const std::vector<SatelliteId>& satellites,
                                      const ReceiverTruth& truth, double min_elevation_rad) {
  ObservationEpoch epoch;
  epoch.time = truth.true_time + truth.gps_clock_s;
  for (const SatelliteId& id : satellites) {
    const std::string code = simulatedCode(id.constellation);
    double tau = 0.0;
    SatelliteEvaluation evaluation;
    exactRangeM(store, id, code, truth.true_time, truth.position_m, &tau, &evaluation);
    if (!evaluation.valid) continue;
    const LineOfSight los = computeLineOfSight(evaluation.state.position_m, truth.position_m);
    if (los.elevation_rad < min_elevation_rad) continue;
    const double bias_s = id.constellation == Constellation::kBeidou   ? truth.beidou_bias_s
                          : id.constellation == Constellation::kGlonass ? truth.glonass_bias_s
                                                                        : 0.0;
    const double receiver_clock_s = truth.gps_clock_s + bias_s;
    const double satellite_clock_s = evaluation.state.clock_offset_s - evaluation.group_delay_s;
    SatelliteObservation observed;
    observed.satellite = id;
    SignalObservation signal;
    signal.code = code;
    signal.pseudorange_m = kSpeedOfLightMPerS * (tau + receiver_clock_s - satellite_clock_s);
    const double frequency = signalFrequencyHz(id.constellation, code, evaluation.glonass_frequency_channel);
    const double range_rate = differencedRangeRateMPerS(store, id, code, truth, tau);
    signal.doppler_hz = -(range_rate + kSpeedOfLightMPerS * (truth.clock_drift_s_per_s -
                                                              evaluation.state.clock_drift_s_per_s)) *
                        frequency / kSpeedOfLightMPerS;
    signal.cn0_dbhz = 45.0;
    observed.signals.push_back(signal);
    epoch.satellites.push_back(observed);
  }
  return epoch;
}

inline ObservationEpoch simulateEpoch(const EphemerisStore& store, const std::vector<KeplerEphemeris>& ephemerides,
                                      const ReceiverTruth& truth, double min_elevation_rad) {
  std::vector<SatelliteId> satellites;
  for (const KeplerEphemeris& eph : ephemerides) satellites.push_back(eph.satellite);
  return simulateEpoch(store, satellites, truth, min_elevation_rad);
}

}  // namespace rfgo::gnss::test
