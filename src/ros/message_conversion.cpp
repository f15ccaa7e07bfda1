#include "rfgo/ros/message_conversion.h"

#include "rfgo/estimator/imu_prediction.h"

#include "rfgo/gnss/ephemeris_validation.h"
#include "rfgo/ros/epoch_header.h"

#include <cmath>
#include <limits>
#include <map>

namespace rfgo::ros_adapter {
namespace {

/// A time of week that may lie in the neighbouring week of the message's week [s] (a transmission or frame
/// time before the reference time's week began, or after it ended); anything else is corrupt (and a huge value
/// would overflow the integer seconds of GnssTime).
bool withinAWeekOf(double seconds_of_week) { return seconds_of_week >= -604800.0 && seconds_of_week < 2.0 * 604800.0; }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool validConstellation(std::uint8_t value) { return value < gnss::kConstellationCount; }

gnss::TimeSystem systemOf(gnss::Constellation constellation) {
  switch (constellation) {
    case gnss::Constellation::kGalileo: return gnss::TimeSystem::kGalileo;
    case gnss::Constellation::kBeidou: return gnss::TimeSystem::kBeidou;
    case gnss::Constellation::kQzss: return gnss::TimeSystem::kQzss;
    default: return gnss::TimeSystem::kGps;
  }
}

bool validSignalCode(const std::string& code) {
  return code.size() == 2 && code[0] >= '1' && code[0] <= '9' && std::isalpha(static_cast<unsigned char>(code[1]));
}

double valueIf(bool present, double value) { return present ? value : kNaN; }

}  // namespace

ros::Time toRosTime(const gnss::GnssTime& time, const gnss::LeapSecondTable& leap_seconds) {
  const gnss::RosStamp stamp = leap_seconds.gpsToRos(time);
  return ros::Time(static_cast<std::uint32_t>(stamp.seconds), stamp.nanoseconds);
}

gnss::GnssTime fromRosTime(const ros::Time& time, const gnss::LeapSecondTable& leap_seconds) {
  return leap_seconds.rosToGps({static_cast<std::int64_t>(time.sec), time.nsec});
}

bool toObservationEpoch(const rfgo::GnssEpoch& message, const std::string& topic, gnss::ObservationEpoch* epoch,
                        InputReport* report) {
  const int leap_seconds = message.leap_seconds >= 0 ? message.leap_seconds : gnss::kCurrentGpsMinusUtcSeconds;
  if (!validateEpochHeader({message.time_system, message.week, message.time_of_week_s, leap_seconds}, topic, epoch,
                           report)) {
    return false;
  }
  epoch->epoch_flag = message.epoch_flag;
  epoch->receiver_clock_offset_s = message.receiver_clock_offset_s;
  std::map<gnss::SatelliteId, std::size_t> index_of;
  for (std::size_t i = 0; i < message.observations.size(); ++i) {
    const rfgo::RawObservation& raw = message.observations[i];
    const std::string field = "observations[" + std::to_string(i) + "]";
    if (!validConstellation(raw.constellation) || raw.prn == 0) {
      report->add({topic, 0, field + ".constellation/prn",
                   "unknown satellite " + std::to_string(raw.constellation) + "/" + std::to_string(raw.prn)});
      ++report->skipped_records;
      continue;
    }
    if (!validSignalCode(raw.signal_code)) {
      report->add({topic, 0, field + ".signal_code", "not a RINEX 3 signal code: '" + raw.signal_code + "'"});
      ++report->skipped_records;
      continue;
    }
    const bool has_pseudorange = raw.valid_fields & rfgo::RawObservation::HAS_PSEUDORANGE;
    const bool has_doppler = raw.valid_fields & rfgo::RawObservation::HAS_DOPPLER;
    if ((has_pseudorange && !(std::isfinite(raw.pseudorange_m) && raw.pseudorange_m > 0.0)) ||
        (has_doppler && !std::isfinite(raw.doppler_hz))) {
      report->add({topic, 0, field + (has_pseudorange ? ".pseudorange_m" : ".doppler_hz"),
                   has_pseudorange && !(raw.pseudorange_m > 0.0) && std::isfinite(raw.pseudorange_m)
                       ? "marked valid but not positive"
                       : "marked valid but not a finite value"});
      ++report->skipped_records;
      continue;
    }
    const gnss::SatelliteId id{static_cast<gnss::Constellation>(raw.constellation), raw.prn};
    auto found = index_of.find(id);
    if (found == index_of.end()) {
      found = index_of.emplace(id, epoch->satellites.size()).first;
      gnss::SatelliteObservation satellite;
      satellite.satellite = id;
      satellite.glonass_frequency_channel = raw.glonass_frequency_channel;
      epoch->satellites.push_back(satellite);
    }
    gnss::SignalObservation signal;
    signal.code = raw.signal_code;
    signal.pseudorange_m = valueIf(has_pseudorange, raw.pseudorange_m);
    signal.carrier_phase_cycles = valueIf(raw.valid_fields & rfgo::RawObservation::HAS_CARRIER_PHASE, raw.carrier_phase_cycles);
    signal.doppler_hz = valueIf(has_doppler, raw.doppler_hz);
    signal.cn0_dbhz = valueIf(raw.valid_fields & rfgo::RawObservation::HAS_CN0, raw.cn0_dbhz);
    signal.pseudorange_std_m = raw.pseudorange_std_m;
    signal.doppler_std_hz = raw.doppler_std_hz;
    signal.carrier_phase_std_cycles = raw.carrier_phase_std_cycles;
    signal.loss_of_lock_flags = raw.loss_of_lock_flags;
    epoch->satellites[found->second].signals.push_back(signal);
  }
  return true;
}

rfgo::GnssEpoch toGnssEpochMessage(const gnss::ObservationEpoch& epoch, const gnss::LeapSecondTable& leap_seconds) {
  rfgo::GnssEpoch message;
  message.header.stamp = toRosTime(epoch.time, leap_seconds);
  message.time_system = rfgo::GnssEpoch::TIME_SYSTEM_GPS;
  message.week = static_cast<std::uint16_t>(epoch.time.gpsWeek());
  message.time_of_week_s = epoch.time.gpsTimeOfWeek();
  message.leap_seconds = static_cast<std::int16_t>(leap_seconds.gpsMinusUtcAtGps(epoch.time));
  message.receiver_clock_offset_s = epoch.receiver_clock_offset_s;
  message.epoch_flag = static_cast<std::uint8_t>(epoch.epoch_flag);
  for (const gnss::SatelliteObservation& satellite : epoch.satellites) {
    for (const gnss::SignalObservation& signal : satellite.signals) {
      rfgo::RawObservation raw;
      raw.constellation = static_cast<std::uint8_t>(satellite.satellite.constellation);
      raw.prn = static_cast<std::uint8_t>(satellite.satellite.prn);
      raw.glonass_frequency_channel = static_cast<std::int8_t>(satellite.glonass_frequency_channel);
      raw.signal_code = signal.code;
      raw.valid_fields = (signal.hasPseudorange() ? rfgo::RawObservation::HAS_PSEUDORANGE : 0) |
                         (std::isfinite(signal.carrier_phase_cycles) ? rfgo::RawObservation::HAS_CARRIER_PHASE : 0) |
                         (signal.hasDoppler() ? rfgo::RawObservation::HAS_DOPPLER : 0) |
                         (signal.hasCn0() ? rfgo::RawObservation::HAS_CN0 : 0);
      raw.pseudorange_m = signal.pseudorange_m;
      raw.carrier_phase_cycles = signal.carrier_phase_cycles;
      raw.doppler_hz = signal.doppler_hz;
      raw.cn0_dbhz = static_cast<float>(signal.cn0_dbhz);
      raw.pseudorange_std_m = static_cast<float>(signal.pseudorange_std_m);
      raw.carrier_phase_std_cycles = static_cast<float>(signal.carrier_phase_std_cycles);
      raw.doppler_std_hz = static_cast<float>(signal.doppler_std_hz);
      raw.loss_of_lock_flags = signal.loss_of_lock_flags;
      raw.lock_time_s = std::numeric_limits<float>::quiet_NaN();
      message.observations.push_back(raw);
    }
  }
  return message;
}

// The shared ephemeris validation (ephemeris_validation.h): one issue per invalid field; false when any.
static bool reportEphemerisProblems(const std::vector<gnss::EphemerisProblem>& problems, const std::string& topic,
                             const std::string& what, InputReport* report) {
  for (const gnss::EphemerisProblem& problem : problems) report->add({topic, 0, problem.field, "invalid " + what + ": " + problem.message});
  if (problems.empty()) return true;
  ++report->skipped_records;
  return false;
}

bool toKeplerEphemeris(const rfgo::KeplerEphemeris& message, const std::string& topic, gnss::KeplerEphemeris* ephemeris,
                       InputReport* report) {
  const bool kepler_system = message.constellation == rfgo::RawObservation::CONSTELLATION_GPS ||
                             message.constellation == rfgo::RawObservation::CONSTELLATION_GALILEO ||
                             message.constellation == rfgo::RawObservation::CONSTELLATION_BEIDOU ||
                             message.constellation == rfgo::RawObservation::CONSTELLATION_QZSS;
  std::string bad_field;
  if (!kepler_system) bad_field = "constellation";
  else if (message.prn == 0) bad_field = "prn";
  else if (!(message.toe_s >= 0.0 && message.toe_s < 604800.0)) bad_field = "toe_s";
  else if (!(message.toc_s >= 0.0 && message.toc_s < 604800.0)) bad_field = "toc_s";
  else if (std::isfinite(message.transmission_time_of_week_s) && !withinAWeekOf(message.transmission_time_of_week_s)) {
    bad_field = "transmission_time_of_week_s";  // NaN: not given (the toe is used)
  }
  if (!bad_field.empty()) {
    report->add({topic, 0, bad_field, "invalid value in the ephemeris of constellation " +
                                          std::to_string(message.constellation) + " PRN " + std::to_string(message.prn)});
    ++report->skipped_records;
    return false;
  }
  gnss::KeplerEphemeris e;
  e.satellite = {static_cast<gnss::Constellation>(message.constellation), message.prn};
  const gnss::TimeSystem system = systemOf(e.satellite.constellation);
  e.week = message.week;
  e.toe_seconds_of_week = message.toe_s;
  e.toe = gnss::GnssTime::fromSystemWeekSeconds(system, message.week, message.toe_s, gnss::kCurrentGpsMinusUtcSeconds);
  // toc is given in the same week; wrap when it lies in the neighbouring week.
  double toc_s = message.toc_s;
  if (toc_s - message.toe_s > 302400.0) toc_s -= 604800.0;
  if (toc_s - message.toe_s < -302400.0) toc_s += 604800.0;
  e.toc = gnss::GnssTime::fromSystemWeekSeconds(system, message.week, toc_s, gnss::kCurrentGpsMinusUtcSeconds);
  e.transmission_time = std::isfinite(message.transmission_time_of_week_s)
                            ? gnss::GnssTime::fromSystemWeekSeconds(system, message.week, message.transmission_time_of_week_s, gnss::kCurrentGpsMinusUtcSeconds)
                            : e.toe;
  e.clock_bias_s = message.clock_bias_s;
  e.clock_drift_s_per_s = message.clock_drift_s_per_s;
  e.clock_drift_rate_s_per_s2 = message.clock_drift_rate_s_per_s2;
  e.sqrt_semi_major_axis_sqrt_m = message.sqrt_semi_major_axis_sqrt_m;
  e.eccentricity = message.eccentricity;
  e.inclination_rad = message.inclination_rad;
  e.inclination_rate_rad_per_s = message.inclination_rate_rad_per_s;
  e.right_ascension_rad = message.right_ascension_rad;
  e.right_ascension_rate_rad_per_s = message.right_ascension_rate_rad_per_s;
  e.argument_of_perigee_rad = message.argument_of_perigee_rad;
  e.mean_anomaly_rad = message.mean_anomaly_rad;
  e.mean_motion_difference_rad_per_s = message.mean_motion_difference_rad_per_s;
  e.semi_major_axis_rate_m_per_s = message.semi_major_axis_rate_m_per_s;
  e.mean_motion_difference_rate_rad_per_s2 = message.mean_motion_difference_rate_rad_per_s2;
  e.civil_navigation_message = message.civil_navigation_message;
  e.cuc_rad = message.cuc_rad;
  e.cus_rad = message.cus_rad;
  e.crc_m = message.crc_m;
  e.crs_m = message.crs_m;
  e.cic_rad = message.cic_rad;
  e.cis_rad = message.cis_rad;
  e.iode = message.iode;
  e.iodc = message.iodc;
  e.health = message.health;
  e.accuracy_m = message.accuracy_m;
  e.fit_interval_h = message.fit_interval_h;
  e.data_sources = message.data_sources;
  e.tgd1_s = message.tgd1_s;
  e.tgd2_s = message.tgd2_s;
  if (!reportEphemerisProblems(gnss::validateEphemeris(e), topic, "ephemeris of " + e.satellite.toString(), report)) {
    return false;
  }
  *ephemeris = e;
  return true;
}

rfgo::KeplerEphemeris toKeplerEphemerisMessage(const gnss::KeplerEphemeris& e) {
  rfgo::KeplerEphemeris message;
  const gnss::TimeSystem system = systemOf(e.satellite.constellation);
  message.constellation = static_cast<std::uint8_t>(e.satellite.constellation);
  message.prn = static_cast<std::uint8_t>(e.satellite.prn);
  const auto [week, toe_s] = e.toe.toSystemWeekSeconds(system, gnss::kCurrentGpsMinusUtcSeconds);
  message.week = static_cast<std::uint16_t>(week);
  message.toe_s = toe_s;
  message.toc_s = e.toc.toSystemWeekSeconds(system, gnss::kCurrentGpsMinusUtcSeconds).second;
  message.transmission_time_of_week_s = e.transmission_time.toSystemWeekSeconds(system, gnss::kCurrentGpsMinusUtcSeconds).second;
  message.clock_bias_s = e.clock_bias_s;
  message.clock_drift_s_per_s = e.clock_drift_s_per_s;
  message.clock_drift_rate_s_per_s2 = e.clock_drift_rate_s_per_s2;
  message.sqrt_semi_major_axis_sqrt_m = e.sqrt_semi_major_axis_sqrt_m;
  message.eccentricity = e.eccentricity;
  message.inclination_rad = e.inclination_rad;
  message.inclination_rate_rad_per_s = e.inclination_rate_rad_per_s;
  message.right_ascension_rad = e.right_ascension_rad;
  message.right_ascension_rate_rad_per_s = e.right_ascension_rate_rad_per_s;
  message.argument_of_perigee_rad = e.argument_of_perigee_rad;
  message.mean_anomaly_rad = e.mean_anomaly_rad;
  message.mean_motion_difference_rad_per_s = e.mean_motion_difference_rad_per_s;
  message.semi_major_axis_rate_m_per_s = e.semi_major_axis_rate_m_per_s;
  message.mean_motion_difference_rate_rad_per_s2 = e.mean_motion_difference_rate_rad_per_s2;
  message.civil_navigation_message = e.civil_navigation_message;
  message.cuc_rad = e.cuc_rad;
  message.cus_rad = e.cus_rad;
  message.crc_m = e.crc_m;
  message.crs_m = e.crs_m;
  message.cic_rad = e.cic_rad;
  message.cis_rad = e.cis_rad;
  message.iode = static_cast<std::uint16_t>(e.iode);
  message.iodc = static_cast<std::uint16_t>(e.iodc);
  message.health = static_cast<std::uint16_t>(e.health);
  message.accuracy_m = e.accuracy_m;
  message.fit_interval_h = e.fit_interval_h;
  message.data_sources = static_cast<std::uint16_t>(e.data_sources);
  message.tgd1_s = e.tgd1_s;
  message.tgd2_s = e.tgd2_s;
  return message;
}

bool toGlonassEphemeris(const rfgo::GlonassEphemeris& message, const std::string& topic,
                        gnss::GlonassEphemeris* ephemeris, InputReport* report) {
  std::string bad_field;
  if (message.slot == 0 || message.slot > 27) bad_field = "slot";
  else if (message.frequency_channel < -7 || message.frequency_channel > 6) bad_field = "frequency_channel";
  else if (!(message.gps_time_of_week_s >= 0.0 && message.gps_time_of_week_s < 604800.0)) bad_field = "gps_time_of_week_s";
  else if (std::isfinite(message.frame_time_of_week_s) && !withinAWeekOf(message.frame_time_of_week_s)) {
    bad_field = "frame_time_of_week_s";  // NaN: not given
  }
  if (!bad_field.empty()) {
    report->add({topic, 0, bad_field, "invalid value in the GLONASS ephemeris of slot " + std::to_string(message.slot)});
    ++report->skipped_records;
    return false;
  }
  gnss::GlonassEphemeris e;
  e.satellite = {gnss::Constellation::kGlonass, message.slot};
  e.frequency_channel = message.frequency_channel;
  e.reference_time = gnss::GnssTime::fromGpsWeekSeconds(message.gps_week, message.gps_time_of_week_s);
  e.frame_time = std::isfinite(message.frame_time_of_week_s)
                     ? gnss::GnssTime::fromGpsWeekSeconds(message.gps_week, message.frame_time_of_week_s)
                     : e.reference_time;
  for (int i = 0; i < 3; ++i) {
    e.position_m(i) = message.position_m[i];
    e.velocity_m_per_s(i) = message.velocity_m_per_s[i];
    e.lunisolar_acceleration_m_per_s2(i) = message.lunisolar_acceleration_m_per_s2[i];
  }
  e.clock_bias_s = message.clock_bias_s;
  e.relative_frequency_bias = message.relative_frequency_bias;
  e.group_delay_s = std::isfinite(message.group_delay_s) ? message.group_delay_s : 0.0;
  e.health = message.health;
  e.age_days = message.age_days;
  e.iode = message.iode;
  e.accuracy_m = std::isfinite(message.accuracy_m) ? message.accuracy_m : 0.0;
  if (!reportEphemerisProblems(gnss::validateEphemeris(e), topic, "GLONASS ephemeris of " + e.satellite.toString(), report)) {
    return false;
  }
  *ephemeris = e;
  return true;
}

rfgo::GlonassEphemeris toGlonassEphemerisMessage(const gnss::GlonassEphemeris& e) {
  rfgo::GlonassEphemeris message;
  message.slot = static_cast<std::uint8_t>(e.satellite.prn);
  message.frequency_channel = static_cast<std::int8_t>(e.frequency_channel);
  message.gps_week = static_cast<std::uint16_t>(e.reference_time.gpsWeek());
  message.gps_time_of_week_s = e.reference_time.gpsTimeOfWeek();
  message.frame_time_of_week_s = e.frame_time.gpsTimeOfWeek();
  for (int i = 0; i < 3; ++i) {
    message.position_m[i] = e.position_m(i);
    message.velocity_m_per_s[i] = e.velocity_m_per_s(i);
    message.lunisolar_acceleration_m_per_s2[i] = e.lunisolar_acceleration_m_per_s2(i);
  }
  message.clock_bias_s = e.clock_bias_s;
  message.relative_frequency_bias = e.relative_frequency_bias;
  message.group_delay_s = e.group_delay_s;
  message.health = static_cast<std::uint8_t>(e.health);
  message.age_days = static_cast<std::uint8_t>(e.age_days);
  message.iode = static_cast<std::uint16_t>(e.iode);
  message.accuracy_m = e.accuracy_m;
  return message;
}

gnss::IonosphereCoefficients toIonosphereCoefficients(const rfgo::IonosphereParameters& message) {
  gnss::IonosphereCoefficients coefficients;
  coefficients.gps.valid = message.has_gps_klobuchar;
  coefficients.beidou.valid = message.has_beidou_klobuchar;
  for (int i = 0; i < 4; ++i) {
    coefficients.gps.alpha[i] = message.gps_alpha[i];
    coefficients.gps.beta[i] = message.gps_beta[i];
    coefficients.beidou.alpha[i] = message.beidou_alpha[i];
    coefficients.beidou.beta[i] = message.beidou_beta[i];
  }
  coefficients.galileo_valid = message.has_galileo_nequick;
  for (int i = 0; i < 3; ++i) coefficients.galileo_nequick_ai[i] = message.galileo_ai[i];
  return coefficients;
}

rfgo::IonosphereParameters toIonosphereMessage(const gnss::IonosphereCoefficients& coefficients) {
  rfgo::IonosphereParameters message;
  message.has_gps_klobuchar = coefficients.gps.valid;
  message.has_beidou_klobuchar = coefficients.beidou.valid;
  for (int i = 0; i < 4; ++i) {
    message.gps_alpha[i] = coefficients.gps.alpha[i];
    message.gps_beta[i] = coefficients.gps.beta[i];
    message.beidou_alpha[i] = coefficients.beidou.alpha[i];
    message.beidou_beta[i] = coefficients.beidou.beta[i];
  }
  message.has_galileo_nequick = coefficients.galileo_valid;
  for (int i = 0; i < 3; ++i) message.galileo_ai[i] = coefficients.galileo_nequick_ai[i];
  return message;
}

sensor_msgs::Imu toImuMessage(const imu::ImuSample& sample, const gnss::LeapSecondTable& leap_seconds,
                              const std::string& frame_id) {
  sensor_msgs::Imu message;
  message.header.stamp = toRosTime(gnss::GnssTime::fromGpsSeconds(sample.time_s), leap_seconds);
  message.header.frame_id = frame_id;
  message.orientation_covariance[0] = -1.0;  // no orientation
  message.linear_acceleration.x = sample.specific_force_m_per_s2.x();
  message.linear_acceleration.y = sample.specific_force_m_per_s2.y();
  message.linear_acceleration.z = sample.specific_force_m_per_s2.z();
  message.angular_velocity.x = sample.angular_rate_rad_per_s.x();
  message.angular_velocity.y = sample.angular_rate_rad_per_s.y();
  message.angular_velocity.z = sample.angular_rate_rad_per_s.z();
  return message;
}

bool toImuSample(const sensor_msgs::Imu& message, const std::string& topic, const gnss::LeapSecondTable& leap_seconds,
                 imu::ImuSample* sample, InputReport* report) {
  const auto& a = message.linear_acceleration;
  const auto& w = message.angular_velocity;
  std::string bad_field;
  if (message.header.stamp.isZero()) bad_field = "header.stamp";
  else if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z))) bad_field = "linear_acceleration";
  else if (!(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z))) bad_field = "angular_velocity";
  if (!bad_field.empty()) {
    report->add({topic, 0, bad_field, bad_field == "header.stamp" ? "zero stamp" : "not finite"});
    ++report->skipped_records;
    return false;
  }
  sample->time_s = fromRosTime(message.header.stamp, leap_seconds).gpsSeconds();
  sample->specific_force_m_per_s2 = {a.x, a.y, a.z};
  sample->angular_rate_rad_per_s = {w.x, w.y, w.z};
  return true;
}

rfgo::FusionStatus toFusionStatusMessage(const estimator::EpochSolution& solution,
                                         const gnss::LeapSecondTable& leap_seconds, const std::string& frame_id) {
  rfgo::FusionStatus message;
  message.header.stamp = toRosTime(solution.time, leap_seconds);
  message.header.frame_id = frame_id;
  message.state = static_cast<std::uint8_t>(solution.state);
  message.state_reason = solution.state_reason;
  message.solve_time_s = solution.solve_time_s;
  message.covariance_time_s = solution.covariance_time_s;
  message.iterations = static_cast<std::uint16_t>(std::max(solution.iterations, 0));
  message.initial_cost = solution.initial_cost;
  message.final_cost = solution.final_cost;
  message.converged = solution.converged;
  message.window_keyframes = static_cast<std::uint16_t>(solution.window_keyframes);
  message.window_span_s = solution.window_span_s;
  message.satellites_received = static_cast<std::uint16_t>(solution.satellites_received);
  message.satellites_used = static_cast<std::uint16_t>(solution.satellites_used);
  message.satellites_downweighted = static_cast<std::uint16_t>(solution.satellites_downweighted);
  message.carrier_phases_used = static_cast<std::uint16_t>(solution.carrier_phases_used);
  message.cycle_slips_detected = static_cast<std::uint16_t>(solution.cycle_slips_detected);
  message.loss_name = solution.loss_name;
  message.robust_alpha = solution.robust_alpha;
  message.robust_scale = solution.robust_scale;
  message.robust_inlier_share = solution.robust_inlier_share;
  message.robust_outlier_scale = solution.robust_outlier_scale;
  for (int i = 0; i < 3; ++i) message.position_std_enu_m[i] = solution.position_std_enu_m(i);
  message.covariance_valid = solution.covariance_valid;
  message.pseudorange_variance_factor = solution.pseudorange_variance_factor;
  message.horizontal_protection_level_m = solution.horizontal_protection_level_m;
  message.vertical_protection_level_m = solution.vertical_protection_level_m;
  message.wheel_speed_used = solution.wheel_speed_used;
  message.non_holonomic_used = solution.non_holonomic_used;
  message.odometer_scale = solution.odometer_scale;
  message.wheel_speed_residual_m_per_s = solution.wheel_speed_residual_m_per_s;
  message.lateral_velocity_m_per_s = solution.lateral_velocity_m_per_s;
  message.protection_level_alert = solution.protection_level_alert;
  message.horizontal_protection_level_fault_free_m = solution.horizontal_protection_level_fault_free_m;
  message.protection_level_satellites = estimator::satelliteSetName(solution.protection_level_satellites);
  message.protection_level_satellite_bias_m = solution.protection_level_satellite_bias_m;
  message.imu_time_offset_s = solution.imu_time_offset_s;
  message.imu_time_offset_estimated = solution.imu_time_offset_estimated;
  message.imu_time_offset_std_s = solution.imu_time_offset_std_s;
  message.time_offset_acquisition_state = static_cast<std::uint8_t>(solution.time_offset_acquisition_state);
  message.time_offset_acquisition = solution.time_offset_acquisition;
  message.imu_mounting = solution.imu_mounting;
  message.imu_only = solution.valid && estimator::isPrediction(solution);
  message.latency_s = std::numeric_limits<double>::quiet_NaN();
  for (const estimator::SatelliteResidualReport& report : solution.residuals) {
    rfgo::SatelliteResidual residual;
    residual.constellation = static_cast<std::uint8_t>(report.satellite.constellation);
    residual.prn = static_cast<std::uint8_t>(report.satellite.prn);
    residual.signal_code = report.signal_code;
    residual.elevation_deg = static_cast<float>(geodesy::radToDeg(report.elevation_rad));
    residual.azimuth_deg = static_cast<float>(geodesy::radToDeg(report.azimuth_rad));
    residual.cn0_dbhz = static_cast<float>(report.cn0_dbhz);
    residual.usage = static_cast<std::uint8_t>(report.usage);
    residual.pseudorange_residual_m = report.pseudorange_residual_m;
    residual.pseudorange_sigma_m = report.pseudorange_sigma_m;
    residual.whitened_residual = report.whitened_residual;
    residual.robust_weight = report.robust_weight;
    residual.doppler_residual_m_per_s = report.doppler_residual_m_per_s;
    residual.carrier_phase_continuity = report.carrier_phase_continuity;
    residual.carrier_phase_residual_m = report.carrier_phase_residual_m;
    residual.carrier_phase_sigma_m = report.carrier_phase_sigma_m;
    residual.carrier_phase_robust_weight = report.carrier_phase_robust_weight;
    message.residuals.push_back(residual);
  }
  return message;
}

}  // namespace rfgo::ros_adapter
