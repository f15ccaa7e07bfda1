#include "rfgo/ros/gnss_comm_conversion.h"

#include <cmath>

#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/ros/epoch_header.h"

namespace rfgo::ros_adapter {
namespace {

struct Range {
  gnss::Constellation constellation;
  std::uint32_t first, count;
};
constexpr Range kRanges[] = {{gnss::Constellation::kGps, 1, 32},
                             {gnss::Constellation::kGlonass, 33, 27},
                             {gnss::Constellation::kGalileo, 60, 38},
                             {gnss::Constellation::kBeidou, 98, 63}};

gnss::GnssTime fromGnssCommTime(const rfgo::GnssCommTime& time) {
  return gnss::GnssTime::fromGpsWeekSeconds(static_cast<int>(time.week), time.tow);
}

rfgo::GnssCommTime toGnssCommTime(const gnss::GnssTime& time) {
  rfgo::GnssCommTime message;
  message.week = static_cast<std::uint32_t>(time.gpsWeek());
  message.tow = time.gpsTimeOfWeek();
  return message;
}

gnss::TimeSystem systemOf(gnss::Constellation constellation) {
  switch (constellation) {
    case gnss::Constellation::kGalileo: return gnss::TimeSystem::kGalileo;
    case gnss::Constellation::kBeidou: return gnss::TimeSystem::kBeidou;
    default: return gnss::TimeSystem::kGps;
  }
}

bool near(double frequency_hz, double reference_hz) { return std::abs(frequency_hz - reference_hz) < 1.0e5; }

void reject(InputReport* report, const std::string& topic, const std::string& field, const std::string& message) {
  report->add({topic, 0, field, message});
  ++report->skipped_records;
}

}  // namespace

bool fromGnssCommSatellite(std::uint32_t sat, gnss::SatelliteId* satellite) {
  for (const Range& range : kRanges) {
    if (sat >= range.first && sat < range.first + range.count) {
      *satellite = {range.constellation, static_cast<int>(sat - range.first + 1)};
      return true;
    }
  }
  return false;
}

std::uint32_t toGnssCommSatellite(const gnss::SatelliteId& satellite) {
  for (const Range& range : kRanges) {
    if (satellite.constellation == range.constellation && satellite.prn >= 1 &&
        static_cast<std::uint32_t>(satellite.prn) <= range.count) {
      return range.first + static_cast<std::uint32_t>(satellite.prn) - 1;
    }
  }
  return 0;
}

std::string signalCodeFromFrequency(gnss::Constellation constellation, double frequency_hz, int* glonass_frequency_channel) {
  using gnss::Constellation;
  switch (constellation) {
    case Constellation::kGps:
      if (near(frequency_hz, gnss::kGpsL1FrequencyHz)) return "1C";
      if (near(frequency_hz, gnss::kGpsL2FrequencyHz)) return "2L";
      if (near(frequency_hz, gnss::kGpsL5FrequencyHz)) return "5Q";
      return "";
    case Constellation::kGlonass: {
      const double g1_channel = (frequency_hz - gnss::kGlonassG1BaseFrequencyHz) / 0.5625e6;
      const double g2_channel = (frequency_hz - gnss::kGlonassG2BaseFrequencyHz) / 0.4375e6;
      if (std::abs(g1_channel - std::round(g1_channel)) < 1e-3 && std::abs(g1_channel) <= 7.5) {
        *glonass_frequency_channel = static_cast<int>(std::lround(g1_channel));
        return "1C";
      }
      if (std::abs(g2_channel - std::round(g2_channel)) < 1e-3 && std::abs(g2_channel) <= 7.5) {
        *glonass_frequency_channel = static_cast<int>(std::lround(g2_channel));
        return "2C";
      }
      return "";
    }
    case Constellation::kGalileo:
      if (near(frequency_hz, gnss::kGpsL1FrequencyHz)) return "1C";
      if (near(frequency_hz, gnss::kGpsL5FrequencyHz)) return "5Q";
      if (near(frequency_hz, gnss::kGalileoE5bFrequencyHz)) return "7Q";
      return "";
    case Constellation::kBeidou:
      if (near(frequency_hz, gnss::kBeidouB1iFrequencyHz)) return "2I";
      if (near(frequency_hz, gnss::kGalileoE5bFrequencyHz)) return "7I";
      if (near(frequency_hz, gnss::kBeidouB3FrequencyHz)) return "6I";
      if (near(frequency_hz, gnss::kGpsL1FrequencyHz)) return "1P";
      if (near(frequency_hz, gnss::kGpsL5FrequencyHz)) return "5P";
      return "";
    default: return "";
  }
}

bool fromGnssCommMeasurement(const rfgo::GnssCommMeasurement& message, const std::string& topic,
                             gnss::ObservationEpoch* epoch, InputReport* report) {
  if (message.meas.empty()) {
    reject(report, topic, "meas", "no observation in the epoch");
    return false;
  }
  EpochHeader header;  // gnss_comm epochs are in GPST, the time of the first observation
  header.week = static_cast<int>(message.meas.front().time.week);
  header.time_of_week_s = message.meas.front().time.tow;
  header.time_of_week_field = "meas[0].time.tow";
  header.quote_time_of_week = false;
  if (!validateEpochHeader(header, topic, epoch, report)) return false;
  for (std::size_t i = 0; i < message.meas.size(); ++i) {
    const rfgo::GnssCommObservation& observation = message.meas[i];
    const std::string field = "meas[" + std::to_string(i) + "]";
    gnss::SatelliteObservation satellite;
    if (!fromGnssCommSatellite(observation.sat, &satellite.satellite)) {
      reject(report, topic, field + ".sat", "unknown gnss_comm satellite number " + std::to_string(observation.sat));
      continue;
    }
    const std::size_t signals = observation.freqs.size();
    if (observation.psr.size() != signals || observation.dopp.size() != signals || observation.cp.size() != signals ||
        observation.CN0.size() != signals) {
      reject(report, topic, field + ".psr/cp/dopp/CN0", "array lengths differ from freqs");
      continue;
    }
    for (std::size_t j = 0; j < signals; ++j) {
      gnss::SignalObservation signal;
      int channel = 0;
      signal.code = signalCodeFromFrequency(satellite.satellite.constellation, observation.freqs[j], &channel);
      if (signal.code.empty()) {
        if (observation.freqs[j] != 0.0) {
          reject(report, topic, field + ".freqs[" + std::to_string(j) + "]",
                 "no rfgo signal at " + std::to_string(observation.freqs[j]) + " Hz");
        }
        continue;
      }
      if (satellite.satellite.constellation == gnss::Constellation::kGlonass) satellite.glonass_frequency_channel = channel;
      const std::uint8_t status = j < observation.status.size() ? observation.status[j] : 0;
      const bool psr_valid = (status & 1) != 0 && std::isfinite(observation.psr[j]) && observation.psr[j] > 0.0;
      const bool cp_valid = (status & 2) != 0 && std::isfinite(observation.cp[j]) && observation.cp[j] != 0.0;
      if (psr_valid) signal.pseudorange_m = observation.psr[j];
      if (cp_valid) signal.carrier_phase_cycles = observation.cp[j];
      if (std::isfinite(observation.dopp[j]) && (psr_valid || observation.dopp[j] != 0.0)) signal.doppler_hz = observation.dopp[j];
      if (std::isfinite(observation.CN0[j]) && observation.CN0[j] > 0.0) signal.cn0_dbhz = observation.CN0[j];
      if (j < observation.psr_std.size() && observation.psr_std[j] > 0.0) signal.pseudorange_std_m = observation.psr_std[j];
      if (j < observation.dopp_std.size() && observation.dopp_std[j] > 0.0) signal.doppler_std_hz = observation.dopp_std[j];
      if (j < observation.LLI.size()) signal.loss_of_lock_flags = observation.LLI[j];
      if (cp_valid && (status & 4) == 0) signal.loss_of_lock_flags |= gnss::kHalfCycleAmbiguity;
      satellite.signals.push_back(signal);
    }
    if (!satellite.signals.empty()) epoch->satellites.push_back(satellite);
  }
  return true;
}

rfgo::GnssCommMeasurement toGnssCommMeasurement(const gnss::ObservationEpoch& epoch) {
  rfgo::GnssCommMeasurement message;
  for (const gnss::SatelliteObservation& satellite : epoch.satellites) {
    rfgo::GnssCommObservation observation;
    observation.time = toGnssCommTime(epoch.time);
    observation.sat = toGnssCommSatellite(satellite.satellite);
    if (observation.sat == 0) continue;
    for (const gnss::SignalObservation& signal : satellite.signals) {
      const double frequency =
          gnss::signalFrequencyHz(satellite.satellite.constellation, signal.code, satellite.glonass_frequency_channel);
      if (frequency <= 0.0) continue;
      observation.freqs.push_back(frequency);
      observation.CN0.push_back(signal.hasCn0() ? signal.cn0_dbhz : 0.0);
      observation.LLI.push_back(signal.loss_of_lock_flags & ~gnss::kHalfCycleAmbiguity);
      observation.code.push_back(0);
      observation.psr.push_back(signal.hasPseudorange() ? signal.pseudorange_m : 0.0);
      observation.psr_std.push_back(std::isfinite(signal.pseudorange_std_m) ? signal.pseudorange_std_m : 0.0);
      const bool cp = std::isfinite(signal.carrier_phase_cycles);
      observation.cp.push_back(cp ? signal.carrier_phase_cycles : 0.0);
      observation.cp_std.push_back(0.0);
      observation.dopp.push_back(signal.hasDoppler() ? signal.doppler_hz : 0.0);
      observation.dopp_std.push_back(std::isfinite(signal.doppler_std_hz) ? signal.doppler_std_hz : 0.0);
      const bool half_cycle_resolved = !(signal.loss_of_lock_flags & gnss::kHalfCycleAmbiguity);
      observation.status.push_back(static_cast<std::uint8_t>((signal.hasPseudorange() ? 1 : 0) | (cp ? 2 : 0) |
                                                             (cp && half_cycle_resolved ? 4 : 0)));
    }
    message.meas.push_back(observation);
  }
  return message;
}

bool fromGnssCommEphemeris(const rfgo::GnssCommEphemeris& message, const std::string& topic,
                           gnss::KeplerEphemeris* ephemeris, InputReport* report) {
  gnss::SatelliteId satellite;
  const bool known = fromGnssCommSatellite(message.sat, &satellite);
  std::string bad_field;
  if (!known || satellite.constellation == gnss::Constellation::kGlonass) bad_field = "sat";
  else if (!(std::isfinite(message.A) && message.A > 1.0e6 && message.A < 1.0e8)) bad_field = "A";
  else if (!(message.e >= 0.0 && message.e < 0.5)) bad_field = "e";
  else if (!(message.toe.tow >= 0.0 && message.toe.tow < 604800.0)) bad_field = "toe.tow";
  else if (!(message.toc.tow >= 0.0 && message.toc.tow < 604800.0)) bad_field = "toc.tow";
  else if (message.ttr.week > 0 && !(message.ttr.tow >= 0.0 && message.ttr.tow < 604800.0)) bad_field = "ttr.tow";
  if (!bad_field.empty()) {
    reject(report, topic, bad_field, "invalid value in the gnss_comm ephemeris of satellite " + std::to_string(message.sat));
    return false;
  }
  gnss::KeplerEphemeris e;
  e.satellite = satellite;
  const gnss::TimeSystem system = systemOf(satellite.constellation);
  e.toe = fromGnssCommTime(message.toe);
  e.toc = fromGnssCommTime(message.toc);
  e.transmission_time = message.ttr.week > 0 ? fromGnssCommTime(message.ttr) : e.toe;
  const auto [week, toe_s] = e.toe.toSystemWeekSeconds(system, gnss::kCurrentGpsMinusUtcSeconds);
  e.week = week;
  e.toe_seconds_of_week = toe_s;
  e.clock_bias_s = message.af0;
  e.clock_drift_s_per_s = message.af1;
  e.clock_drift_rate_s_per_s2 = message.af2;
  e.sqrt_semi_major_axis_sqrt_m = std::sqrt(message.A);
  e.eccentricity = message.e;
  e.inclination_rad = message.i0;
  e.inclination_rate_rad_per_s = message.i_dot;
  e.right_ascension_rad = message.OMG0;
  e.right_ascension_rate_rad_per_s = message.OMG_dot;
  e.argument_of_perigee_rad = message.omg;
  e.mean_anomaly_rad = message.M0;
  e.mean_motion_difference_rad_per_s = message.delta_n;
  e.cuc_rad = message.cuc;
  e.cus_rad = message.cus;
  e.crc_m = message.crc;
  e.crs_m = message.crs;
  e.cic_rad = message.cic;
  e.cis_rad = message.cis;
  e.iode = static_cast<int>(message.iode);
  e.iodc = static_cast<int>(message.iodc);
  e.health = static_cast<int>(message.health);
  e.accuracy_m = message.ura;
  e.fit_interval_h = 0.0;
  e.data_sources = satellite.constellation == gnss::Constellation::kGalileo ? static_cast<int>(message.code) : 0;
  e.tgd1_s = message.tgd0;
  e.tgd2_s = message.tgd1;
  *ephemeris = e;
  return true;
}

rfgo::GnssCommEphemeris toGnssCommEphemeris(const gnss::KeplerEphemeris& e) {
  rfgo::GnssCommEphemeris message;
  message.sat = toGnssCommSatellite(e.satellite);
  message.ttr = toGnssCommTime(e.transmission_time);
  message.toe = toGnssCommTime(e.toe);
  message.toc = toGnssCommTime(e.toc);
  message.toe_tow = e.toe_seconds_of_week;
  message.week = static_cast<std::uint32_t>(e.week);
  message.iode = static_cast<std::uint32_t>(e.iode);
  message.iodc = static_cast<std::uint32_t>(e.iodc);
  message.health = static_cast<std::uint32_t>(e.health);
  message.code = static_cast<std::uint32_t>(e.data_sources);
  message.ura = e.accuracy_m;
  message.A = e.sqrt_semi_major_axis_sqrt_m * e.sqrt_semi_major_axis_sqrt_m;
  message.e = e.eccentricity;
  message.i0 = e.inclination_rad;
  message.omg = e.argument_of_perigee_rad;
  message.OMG0 = e.right_ascension_rad;
  message.M0 = e.mean_anomaly_rad;
  message.delta_n = e.mean_motion_difference_rad_per_s;
  message.OMG_dot = e.right_ascension_rate_rad_per_s;
  message.i_dot = e.inclination_rate_rad_per_s;
  message.cuc = e.cuc_rad;
  message.cus = e.cus_rad;
  message.crc = e.crc_m;
  message.crs = e.crs_m;
  message.cic = e.cic_rad;
  message.cis = e.cis_rad;
  message.af0 = e.clock_bias_s;
  message.af1 = e.clock_drift_s_per_s;
  message.af2 = e.clock_drift_rate_s_per_s2;
  message.tgd0 = e.tgd1_s;
  message.tgd1 = e.tgd2_s;
  return message;
}

bool fromGnssCommGlonassEphemeris(const rfgo::GnssCommGlonassEphemeris& message, const std::string& topic,
                                  gnss::GlonassEphemeris* ephemeris, InputReport* report) {
  gnss::SatelliteId satellite;
  const bool known = fromGnssCommSatellite(message.sat, &satellite);
  const Eigen::Vector3d position(message.pos_x, message.pos_y, message.pos_z);
  std::string bad_field;
  if (!known || satellite.constellation != gnss::Constellation::kGlonass) bad_field = "sat";
  else if (message.freqo < -7 || message.freqo > 6) bad_field = "freqo";
  else if (!(message.toe.tow >= 0.0 && message.toe.tow < 604800.0)) bad_field = "toe.tow";
  else if (message.ttr.week > 0 && !(message.ttr.tow >= 0.0 && message.ttr.tow < 604800.0)) bad_field = "ttr.tow";
  else if (!(position.allFinite() && position.norm() > 2.0e7 && position.norm() < 3.0e7)) bad_field = "pos_x/pos_y/pos_z";
  if (!bad_field.empty()) {
    reject(report, topic, bad_field, "invalid value in the gnss_comm GLONASS ephemeris of satellite " +
                                         std::to_string(message.sat));
    return false;
  }
  gnss::GlonassEphemeris e;
  e.satellite = satellite;
  e.frequency_channel = message.freqo;
  e.reference_time = fromGnssCommTime(message.toe);
  e.frame_time = message.ttr.week > 0 ? fromGnssCommTime(message.ttr) : e.reference_time;
  e.position_m = position;
  e.velocity_m_per_s = {message.vel_x, message.vel_y, message.vel_z};
  e.lunisolar_acceleration_m_per_s2 = {message.acc_x, message.acc_y, message.acc_z};
  e.clock_bias_s = -message.tau_n;
  e.relative_frequency_bias = message.gamma;
  e.group_delay_s = message.delta_tau_n;
  e.health = static_cast<int>(message.health);
  e.age_days = static_cast<int>(message.age);
  e.iode = static_cast<int>(message.iode);
  e.accuracy_m = message.ura;
  *ephemeris = e;
  return true;
}

rfgo::GnssCommGlonassEphemeris toGnssCommGlonassEphemeris(const gnss::GlonassEphemeris& e) {
  rfgo::GnssCommGlonassEphemeris message;
  message.sat = toGnssCommSatellite(e.satellite);
  message.ttr = toGnssCommTime(e.frame_time);
  message.toe = toGnssCommTime(e.reference_time);
  message.freqo = e.frequency_channel;
  message.iode = static_cast<std::uint32_t>(e.iode);
  message.health = static_cast<std::uint32_t>(e.health);
  message.age = static_cast<std::uint32_t>(e.age_days);
  message.ura = e.accuracy_m;
  message.pos_x = e.position_m.x();
  message.pos_y = e.position_m.y();
  message.pos_z = e.position_m.z();
  message.vel_x = e.velocity_m_per_s.x();
  message.vel_y = e.velocity_m_per_s.y();
  message.vel_z = e.velocity_m_per_s.z();
  message.acc_x = e.lunisolar_acceleration_m_per_s2.x();
  message.acc_y = e.lunisolar_acceleration_m_per_s2.y();
  message.acc_z = e.lunisolar_acceleration_m_per_s2.z();
  message.tau_n = -e.clock_bias_s;
  message.gamma = e.relative_frequency_bias;
  message.delta_tau_n = e.group_delay_s;
  return message;
}

bool fromGnssCommIonosphere(const rfgo::GnssCommStampedFloat64Array& message, const std::string& topic,
                            gnss::IonosphereCoefficients* coefficients, InputReport* report) {
  bool finite = message.data.size() == 8;
  for (double value : message.data) finite = finite && std::isfinite(value);
  if (!finite) {
    reject(report, topic, "data", "expected 8 finite Klobuchar coefficients, got " + std::to_string(message.data.size()));
    return false;
  }
  *coefficients = gnss::IonosphereCoefficients();
  coefficients->gps.valid = true;
  for (int i = 0; i < 4; ++i) {
    coefficients->gps.alpha[i] = message.data[i];
    coefficients->gps.beta[i] = message.data[4 + i];
  }
  return true;
}

rfgo::GnssCommStampedFloat64Array toGnssCommIonosphere(const gnss::IonosphereCoefficients& coefficients) {
  rfgo::GnssCommStampedFloat64Array message;
  for (int i = 0; i < 4; ++i) message.data.push_back(coefficients.gps.alpha[i]);
  for (int i = 0; i < 4; ++i) message.data.push_back(coefficients.gps.beta[i]);
  return message;
}

}  // namespace rfgo::ros_adapter
