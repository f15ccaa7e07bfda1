#include "rfgo/ros/precomputed_conversion.h"

#include <cmath>
#include <limits>
#include <map>

#include "rfgo/GnssEpoch.h"
#include "rfgo/ros/epoch_header.h"
#include "rfgo/ros/message_conversion.h"

namespace rfgo::ros_adapter {
namespace {

bool validSignalCode(const std::string& code) {
  return code.size() == 2 && code[0] >= '1' && code[0] <= '9' && std::isalpha(static_cast<unsigned char>(code[1]));
}

Eigen::Vector3d toVector(const boost::array<double, 3>& values) { return {values[0], values[1], values[2]}; }

}  // namespace

bool toPrecomputedObservationEpoch(const rfgo::PrecomputedEpoch& message, const std::string& topic,
                                   gnss::ObservationEpoch* epoch, InputReport* report) {
  if (!validateEpochHeader({message.time_system, message.week, message.time_of_week_s}, topic, epoch, report)) {
    return false;
  }
  std::map<gnss::SatelliteId, std::size_t> index_of;
  for (std::size_t i = 0; i < message.satellites.size(); ++i) {
    const rfgo::PrecomputedSatellite& given = message.satellites[i];
    const std::string field = "satellites[" + std::to_string(i) + "]";
    std::string bad_field, reason;
    const Eigen::Vector3d position = toVector(given.satellite_position_m);
    if (given.constellation >= gnss::kConstellationCount || given.prn == 0) {
      bad_field = ".constellation/prn";
      reason = "unknown satellite " + std::to_string(given.constellation) + "/" + std::to_string(given.prn);
    } else if (!validSignalCode(given.signal_code)) {
      bad_field = ".signal_code";
      reason = "not a RINEX 3 signal code: '" + given.signal_code + "'";
    } else if (!(std::isfinite(given.pseudorange_m) && given.pseudorange_m > 0.0)) {
      bad_field = ".pseudorange_m";
      reason = "not a finite positive value";
    } else if (!position.allFinite() || position.norm() < 1.0e7 || position.norm() > 5.0e7) {
      bad_field = ".satellite_position_m";
      reason = "not a satellite position (|r| outside 10000..50000 km)";
    } else if (!(given.corrections_applied & rfgo::PrecomputedSatellite::APPLIED_SATELLITE_CLOCK) &&
               !std::isfinite(given.satellite_clock_bias_m)) {
      bad_field = ".satellite_clock_bias_m";
      reason = "not finite while APPLIED_SATELLITE_CLOCK is clear";
    }
    if (!bad_field.empty()) {
      report->add({topic, 0, field + bad_field, reason});
      ++report->skipped_records;
      continue;
    }
    const gnss::SatelliteId id{static_cast<gnss::Constellation>(given.constellation), given.prn};
    auto found = index_of.find(id);
    if (found == index_of.end()) {
      found = index_of.emplace(id, epoch->satellites.size()).first;
      gnss::SatelliteObservation satellite;
      satellite.satellite = id;
      gnss::PrecomputedSatelliteState state;
      state.position_ecef_m = position;
      state.velocity_ecef_m_per_s = toVector(given.satellite_velocity_m_per_s);
      state.clock_bias_m = given.satellite_clock_bias_m;
      state.clock_drift_m_per_s = given.satellite_clock_drift_m_per_s;
      state.carrier_wavelength_m = given.carrier_wavelength_m;
      state.corrections_applied = given.corrections_applied;
      state.ionosphere_delay_m = given.ionosphere_delay_m;
      state.troposphere_delay_m = given.troposphere_delay_m;
      state.pseudorange_std_m = given.pseudorange_std_m;
      satellite.precomputed = state;
      epoch->satellites.push_back(satellite);
    }
    gnss::SignalObservation signal;
    signal.code = given.signal_code;
    signal.pseudorange_m = given.pseudorange_m;
    signal.doppler_hz = given.doppler_hz;
    signal.cn0_dbhz = given.cn0_dbhz;
    epoch->satellites[found->second].signals.push_back(signal);
  }
  return true;
}

rfgo::PrecomputedEpoch toPrecomputedEpochMessage(const gnss::ObservationEpoch& epoch,
                                                 const gnss::LeapSecondTable& leap_seconds) {
  rfgo::PrecomputedEpoch message;
  message.header.stamp = toRosTime(epoch.time, leap_seconds);
  message.time_system = rfgo::GnssEpoch::TIME_SYSTEM_GPS;
  message.week = static_cast<std::uint16_t>(epoch.time.gpsWeek());
  message.time_of_week_s = epoch.time.gpsTimeOfWeek();
  for (const gnss::SatelliteObservation& satellite : epoch.satellites) {
    if (!satellite.precomputed) continue;
    const gnss::PrecomputedSatelliteState& state = *satellite.precomputed;
    for (const gnss::SignalObservation& signal : satellite.signals) {
      rfgo::PrecomputedSatellite given;
      given.constellation = static_cast<std::uint8_t>(satellite.satellite.constellation);
      given.prn = static_cast<std::uint8_t>(satellite.satellite.prn);
      given.signal_code = signal.code;
      given.pseudorange_m = signal.pseudorange_m;
      given.doppler_hz = signal.doppler_hz;
      given.carrier_wavelength_m = state.carrier_wavelength_m;
      given.cn0_dbhz = static_cast<float>(signal.cn0_dbhz);
      given.pseudorange_std_m = static_cast<float>(state.pseudorange_std_m);
      for (int i = 0; i < 3; ++i) {
        given.satellite_position_m[i] = state.position_ecef_m(i);
        given.satellite_velocity_m_per_s[i] = state.velocity_ecef_m_per_s(i);
      }
      given.satellite_clock_bias_m = state.clock_bias_m;
      given.satellite_clock_drift_m_per_s = state.clock_drift_m_per_s;
      given.corrections_applied = state.corrections_applied;
      given.ionosphere_delay_m = state.ionosphere_delay_m;
      given.troposphere_delay_m = state.troposphere_delay_m;
      message.satellites.push_back(given);
    }
  }
  return message;
}

}  // namespace rfgo::ros_adapter
