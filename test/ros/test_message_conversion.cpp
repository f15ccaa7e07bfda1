// ROS message <-> core conversions: lossless round trips, time conversion, and rejected input that names
// the topic and the field.
#include <gtest/gtest.h>

#include <limits>

#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/gnss/satellite_orbit.h"
#include "rfgo/ros/gnss_comm_conversion.h"
#include "rfgo/ros/message_conversion.h"
#include "rfgo/ros/navsatfix_input.h"
#include "rfgo/ros/precomputed_conversion.h"
#include "test_support.h"

namespace rfgo::ros_adapter {
namespace {

const gnss::LeapSecondTable kLeapSeconds;

TEST(MessageConversion, GnssTimeToRosTimeAndBack) {
  const gnss::GnssTime time = gnss::GnssTime::fromGpsWeekSeconds(2051, 45874.25);
  const ros::Time stamp = toRosTime(time, kLeapSeconds);
  EXPECT_EQ(stamp.sec, 1556455456u);  // ROS = GPST - 18 s + 315964800 s
  EXPECT_EQ(stamp.nsec, 250000000u);
  EXPECT_NEAR(fromRosTime(stamp, kLeapSeconds) - time, 0.0, 1e-9);
}

TEST(MessageConversion, ObservationEpochRoundTripsThroughTheMessage) {
  gnss::ObservationEpoch epoch;
  epoch.time = gnss::GnssTime::fromGpsWeekSeconds(2051, 46701.003);
  epoch.epoch_flag = 0;
  for (int prn : {3, 7}) {
    gnss::SatelliteObservation satellite;
    satellite.satellite = {gnss::Constellation::kGps, prn};
    gnss::SignalObservation signal;
    signal.code = "1C";
    signal.pseudorange_m = 2.1e7 + prn;
    signal.doppler_hz = -1234.5 + prn;
    signal.cn0_dbhz = 40.0;
    signal.carrier_phase_cycles = 1.1e8 + 0.125 * prn;
    signal.carrier_phase_std_cycles = 0.004 * prn;
    signal.loss_of_lock_flags = prn == 3 ? gnss::kLossOfLock : gnss::kHalfCycleAmbiguity;
    satellite.signals.push_back(signal);
    epoch.satellites.push_back(satellite);
  }
  gnss::SatelliteObservation beidou;
  beidou.satellite = {gnss::Constellation::kBeidou, 14};
  gnss::SignalObservation b1;
  b1.code = "2I";
  b1.pseudorange_m = 2.3e7;
  beidou.signals.push_back(b1);  // no Doppler, no C/N0
  epoch.satellites.push_back(beidou);

  const rfgo::GnssEpoch message = toGnssEpochMessage(epoch, kLeapSeconds);
  ASSERT_EQ(message.observations.size(), 3u);
  EXPECT_EQ(message.header.stamp, toRosTime(epoch.time, kLeapSeconds));
  EXPECT_EQ(message.observations[2].valid_fields, rfgo::RawObservation::HAS_PSEUDORANGE);
  gnss::ObservationEpoch back;
  InputReport report;
  ASSERT_TRUE(toObservationEpoch(message, "/gnss/epoch", &back, &report));
  EXPECT_TRUE(report.clean());
  EXPECT_NEAR(back.time - epoch.time, 0.0, 1e-9);
  ASSERT_EQ(back.satellites.size(), 3u);
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_EQ(back.satellites[s].satellite, epoch.satellites[s].satellite);
    const gnss::SignalObservation& a = epoch.satellites[s].signals[0];
    const gnss::SignalObservation& b = back.satellites[s].signals[0];
    EXPECT_EQ(a.code, b.code);
    EXPECT_DOUBLE_EQ(a.pseudorange_m, b.pseudorange_m);
    EXPECT_EQ(std::isfinite(a.doppler_hz), std::isfinite(b.doppler_hz));
    if (std::isfinite(a.doppler_hz)) {
      EXPECT_DOUBLE_EQ(a.doppler_hz, b.doppler_hz);
    }
    EXPECT_EQ(a.loss_of_lock_flags, b.loss_of_lock_flags);
    // The carrier phase, its standard deviation and the loss-of-lock bits reach the estimator's slip checks.
    EXPECT_EQ(a.hasCarrierPhase(), b.hasCarrierPhase());
    if (a.hasCarrierPhase()) {
      EXPECT_DOUBLE_EQ(a.carrier_phase_cycles, b.carrier_phase_cycles);
      EXPECT_NEAR(a.carrier_phase_std_cycles, b.carrier_phase_std_cycles, 1e-7);  // float32 in the message
    }
  }
}

TEST(MessageConversion, BadObservationsAreLeftOutAndNamed) {
  rfgo::GnssEpoch message;
  message.time_system = rfgo::GnssEpoch::TIME_SYSTEM_GPS;
  message.week = 2051;
  message.time_of_week_s = 46701.0;
  message.leap_seconds = 18;
  rfgo::RawObservation good;
  good.constellation = rfgo::RawObservation::CONSTELLATION_GPS;
  good.prn = 5;
  good.signal_code = "1C";
  good.valid_fields = rfgo::RawObservation::HAS_PSEUDORANGE;
  good.pseudorange_m = 2.2e7;
  rfgo::RawObservation bad_code = good, bad_value = good, bad_satellite = good;
  bad_code.signal_code = "C1";
  bad_value.prn = 6;
  bad_value.pseudorange_m = std::numeric_limits<double>::quiet_NaN();
  bad_satellite.constellation = 42;
  message.observations = {good, bad_code, bad_value, bad_satellite};
  gnss::ObservationEpoch epoch;
  InputReport report;
  ASSERT_TRUE(toObservationEpoch(message, "/gnss/epoch", &epoch, &report));
  ASSERT_EQ(epoch.satellites.size(), 1u);
  EXPECT_EQ(report.skipped_records, 3u);
  ASSERT_EQ(report.issues.size(), 3u);
  EXPECT_EQ(report.issues[0].source, "/gnss/epoch");
  EXPECT_EQ(report.issues[0].field, "observations[1].signal_code");
  EXPECT_EQ(report.issues[1].field, "observations[2].pseudorange_m");
  EXPECT_EQ(report.issues[2].field, "observations[3].constellation/prn");
  message.time_of_week_s = 700000.0;
  EXPECT_FALSE(toObservationEpoch(message, "/gnss/epoch", &epoch, &report));
  EXPECT_EQ(report.issues.back().field, "time_of_week_s");
}

TEST(MessageConversion, EpochTimeFieldsAreCheckedAlikeInTheThreeEpochMessages) {
  // A BeiDou-time epoch: BDT week 695 is GPS week 695 + 1356, and BDT is GPST - 14 s.
  rfgo::GnssEpoch raw;
  raw.time_system = rfgo::GnssEpoch::TIME_SYSTEM_BEIDOU;
  raw.week = 695;
  raw.time_of_week_s = 86400.5;
  rfgo::PrecomputedEpoch precomputed;
  precomputed.time_system = raw.time_system;
  precomputed.week = raw.week;
  precomputed.time_of_week_s = raw.time_of_week_s;
  const gnss::GnssTime expected = gnss::GnssTime::fromGpsWeekSeconds(695 + 1356, 86400.5 + 14.0);
  gnss::ObservationEpoch epoch;
  InputReport report;
  ASSERT_TRUE(toObservationEpoch(raw, "/gnss/epoch", &epoch, &report));
  EXPECT_NEAR(epoch.time - expected, 0.0, 1e-9);
  EXPECT_EQ(epoch.receiver_time_system, gnss::TimeSystem::kBeidou);
  ASSERT_TRUE(toPrecomputedObservationEpoch(precomputed, "/gnss/precomputed_epoch", &epoch, &report));
  EXPECT_NEAR(epoch.time - expected, 0.0, 1e-9);
  EXPECT_EQ(epoch.receiver_time_system, gnss::TimeSystem::kBeidou);
  EXPECT_TRUE(report.issues.empty());

  // Rejected epochs are reported with the same texts by both rfgo messages, and leave the epoch alone.
  raw.time_system = precomputed.time_system = 9;
  EXPECT_FALSE(toObservationEpoch(raw, "/gnss/epoch", &epoch, &report));
  EXPECT_FALSE(toPrecomputedObservationEpoch(precomputed, "/gnss/precomputed_epoch", &epoch, &report));
  raw.time_system = precomputed.time_system = rfgo::GnssEpoch::TIME_SYSTEM_GPS;
  raw.time_of_week_s = precomputed.time_of_week_s = 700000.0;
  EXPECT_FALSE(toObservationEpoch(raw, "/gnss/epoch", &epoch, &report));
  EXPECT_FALSE(toPrecomputedObservationEpoch(precomputed, "/gnss/precomputed_epoch", &epoch, &report));
  raw.time_of_week_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(toObservationEpoch(raw, "/gnss/epoch", &epoch, &report));
  EXPECT_NEAR(epoch.time - expected, 0.0, 1e-9);
  ASSERT_EQ(report.issues.size(), 5u);
  EXPECT_EQ(report.skipped_records, 5u);
  for (int i : {0, 1}) {
    EXPECT_EQ(report.issues[i].field, "time_system");
    EXPECT_EQ(report.issues[i].message, "unknown time system 9");
  }
  for (int i : {2, 3}) {
    EXPECT_EQ(report.issues[i].field, "time_of_week_s");
    EXPECT_EQ(report.issues[i].message, "not in [0, 604800): 700000.000000");
  }
  EXPECT_EQ(report.issues[1].source, "/gnss/precomputed_epoch");
  EXPECT_EQ(report.issues[4].message, "not in [0, 604800): nan");

  // gnss_comm epochs carry GPST in their first observation, whose bad time of week is named without its value.
  rfgo::GnssCommMeasurement measurement;
  EXPECT_FALSE(fromGnssCommMeasurement(measurement, "range_meas", &epoch, &report));
  measurement.meas.resize(1);
  measurement.meas[0].time.week = 2051;
  measurement.meas[0].time.tow = -1.0;
  EXPECT_FALSE(fromGnssCommMeasurement(measurement, "range_meas", &epoch, &report));
  ASSERT_EQ(report.issues.size(), 7u);
  EXPECT_EQ(report.issues[5].field, "meas");
  EXPECT_EQ(report.issues[5].message, "no observation in the epoch");
  EXPECT_EQ(report.issues[6].field, "meas[0].time.tow");
  EXPECT_EQ(report.issues[6].message, "not in [0, 604800)");
  measurement.meas[0].time.tow = 46701.0;
  EXPECT_TRUE(fromGnssCommMeasurement(measurement, "range_meas", &epoch, &report));
  EXPECT_NEAR(epoch.time - gnss::GnssTime::fromGpsWeekSeconds(2051, 46701.0), 0.0, 1e-9);
  EXPECT_EQ(epoch.receiver_time_system, gnss::TimeSystem::kGps);
}

TEST(MessageConversion, RealEphemeridesRoundTripToTheSameOrbits) {
  RFGO_REQUIRE_SHARED_DATA(gps, "urbannav_hk_20190428_tst/hksc1180.19n");
  RFGO_REQUIRE_SHARED_DATA(beidou, "urbannav_hk_20190428_tst/hksc1180.19b");
  std::size_t compared = 0;
  for (const auto& path : {gps, beidou}) {
    const gnss::RinexNavigationReadResult navigation = gnss::readRinexNavigation(path.string());
    for (const gnss::KeplerEphemeris& original : navigation.data.kepler) {
      gnss::KeplerEphemeris back;
      InputReport report;
      ASSERT_TRUE(toKeplerEphemeris(toKeplerEphemerisMessage(original), "/gnss/ephemeris", &back, &report))
          << report.issues.back().toString();
      EXPECT_NEAR(back.toe - original.toe, 0.0, 1e-6);
      EXPECT_NEAR(back.toc - original.toc, 0.0, 1e-6);
      const gnss::GnssTime t = original.toe + 1234.0;
      const gnss::SatelliteState a = gnss::keplerSatelliteState(original, t), b = gnss::keplerSatelliteState(back, t);
      ASSERT_LT((a.position_m - b.position_m).norm(), 1e-6) << original.satellite.toString();
      ASSERT_NEAR(a.clock_offset_s, b.clock_offset_s, 1e-15);
      ++compared;
    }
  }
  EXPECT_GT(compared, 500u);
}

// A CNAV ephemeris (GPS L2C/L5) carries A-dot and delta-n-dot: the message must keep them, or the orbit
// drifts by metres within an hour.
TEST(MessageConversion, CnavRatesSurviveTheMessage) {
  RFGO_REQUIRE_SHARED_DATA(gps, "urbannav_hk_20190428_tst/hksc1180.19n");
  const gnss::RinexNavigationReadResult navigation = gnss::readRinexNavigation(gps.string());
  ASSERT_FALSE(navigation.data.kepler.empty());
  gnss::KeplerEphemeris cnav = navigation.data.kepler.front();
  cnav.semi_major_axis_rate_m_per_s = 0.02;
  cnav.mean_motion_difference_rate_rad_per_s2 = -3.0e-12;
  cnav.civil_navigation_message = true;
  gnss::KeplerEphemeris back;
  InputReport report;
  ASSERT_TRUE(toKeplerEphemeris(toKeplerEphemerisMessage(cnav), "/gnss/ephemeris", &back, &report))
      << report.issues.back().toString();
  EXPECT_EQ(back.semi_major_axis_rate_m_per_s, cnav.semi_major_axis_rate_m_per_s);
  EXPECT_EQ(back.mean_motion_difference_rate_rad_per_s2, cnav.mean_motion_difference_rate_rad_per_s2);
  EXPECT_TRUE(back.civil_navigation_message);
  const gnss::GnssTime t = cnav.toe + 3600.0;
  const gnss::SatelliteState a = gnss::keplerSatelliteState(cnav, t), b = gnss::keplerSatelliteState(back, t);
  EXPECT_LT((a.position_m - b.position_m).norm(), 1e-6);
  // The rates matter at this time: the same orbit without them is more than 10 m away.
  gnss::KeplerEphemeris without_rates = cnav;
  without_rates.semi_major_axis_rate_m_per_s = 0.0;
  without_rates.mean_motion_difference_rate_rad_per_s2 = 0.0;
  EXPECT_GT((gnss::keplerSatelliteState(without_rates, t).position_m - a.position_m).norm(), 10.0);
}

// Fuzz finding (fuzz_ros_message_conversion, crash-4d9fdf3c): a finite but huge transmission or frame time of
// week (here DBL_MAX) overflowed GnssTime's integer seconds (UBSan: "outside the range of representable values
// of type 'long'"). It is now refused and named, for the rfgo messages and the gnss_comm ones; NaN still means
// "not given". The ephemerides are made up (plausible orbits, no broadcast values).
TEST(MessageConversion, HugeTransmissionTimesAreRefusedNotOverflowed) {
  gnss::KeplerEphemeris kepler;
  kepler.satellite = {gnss::Constellation::kGps, 7};
  kepler.week = 2100;
  kepler.toe_seconds_of_week = 3600.0;
  kepler.toe = gnss::GnssTime::fromGpsWeekSeconds(2100, 3600.0);
  kepler.toc = kepler.toe;
  kepler.transmission_time = kepler.toe - 60.0;
  kepler.sqrt_semi_major_axis_sqrt_m = 5150.0;
  kepler.eccentricity = 0.01;
  kepler.inclination_rad = 0.95;
  for (const double bad : {std::numeric_limits<double>::max(), -1e300, 1e9}) {
    rfgo::KeplerEphemeris message = toKeplerEphemerisMessage(kepler);
    message.transmission_time_of_week_s = bad;
    gnss::KeplerEphemeris back;
    InputReport report;
    EXPECT_FALSE(toKeplerEphemeris(message, "/gnss/kepler_ephemeris", &back, &report)) << bad;
    ASSERT_EQ(report.issues.size(), 1u);
    EXPECT_EQ(report.issues[0].field, "transmission_time_of_week_s");
    EXPECT_EQ(report.issues[0].source, "/gnss/kepler_ephemeris");

    rfgo::GnssCommEphemeris comm = toGnssCommEphemeris(kepler);
    comm.ttr.week = 2100;
    comm.ttr.tow = bad;
    InputReport comm_report;
    EXPECT_FALSE(fromGnssCommEphemeris(comm, "/ublox_driver/ephem", &back, &comm_report)) << bad;
    ASSERT_EQ(comm_report.issues.size(), 1u);
    EXPECT_EQ(comm_report.issues[0].field, "ttr.tow");
  }
  rfgo::KeplerEphemeris not_given = toKeplerEphemerisMessage(kepler);
  not_given.transmission_time_of_week_s = std::numeric_limits<double>::quiet_NaN();
  gnss::KeplerEphemeris back;
  InputReport report;
  ASSERT_TRUE(toKeplerEphemeris(not_given, "/gnss/kepler_ephemeris", &back, &report));
  EXPECT_EQ(back.transmission_time - back.toe, 0.0);

  gnss::GlonassEphemeris glonass;
  glonass.satellite = {gnss::Constellation::kGlonass, 3};
  glonass.frequency_channel = 2;
  glonass.reference_time = gnss::GnssTime::fromGpsWeekSeconds(2100, 4500.0);
  glonass.frame_time = glonass.reference_time - 30.0;
  glonass.position_m = Eigen::Vector3d(1.2e7, -1.5e7, 1.6e7);
  rfgo::GlonassEphemeris glonass_message = toGlonassEphemerisMessage(glonass);
  glonass_message.frame_time_of_week_s = std::numeric_limits<double>::max();
  gnss::GlonassEphemeris glonass_back;
  InputReport glonass_report;
  EXPECT_FALSE(toGlonassEphemeris(glonass_message, "/gnss/glonass_ephemeris", &glonass_back, &glonass_report));
  ASSERT_EQ(glonass_report.issues.size(), 1u);
  EXPECT_EQ(glonass_report.issues[0].field, "frame_time_of_week_s");
}

TEST(MessageConversion, ImuSamplesAndRejectedImuMessages) {
  sensor_msgs::Imu message;
  message.header.stamp = toRosTime(gnss::GnssTime::fromGpsWeekSeconds(2051, 46701.5), kLeapSeconds);
  message.linear_acceleration.z = 9.8;
  message.angular_velocity.x = 0.01;
  imu::ImuSample sample;
  InputReport report;
  ASSERT_TRUE(toImuSample(message, "/imu", kLeapSeconds, &sample, &report));
  EXPECT_NEAR(sample.time_s, gnss::GnssTime::fromGpsWeekSeconds(2051, 46701.5).gpsSeconds(), 1e-6);
  EXPECT_DOUBLE_EQ(sample.specific_force_m_per_s2.z(), 9.8);
  message.angular_velocity.y = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(toImuSample(message, "/imu", kLeapSeconds, &sample, &report));
  EXPECT_EQ(report.issues.back().toString(), "/imu: angular_velocity: not finite");
  message.header.stamp = ros::Time();
  EXPECT_FALSE(toImuSample(message, "/imu", kLeapSeconds, &sample, &report));
  EXPECT_EQ(report.issues.back().field, "header.stamp");
}

TEST(MessageConversion, FusionStatusCarriesTheSolve) {
  estimator::EpochSolution solution;
  solution.time = gnss::GnssTime::fromGpsWeekSeconds(2051, 46800.0);
  solution.state = estimator::EstimatorState::kDegraded;
  solution.state_reason = "GNSS outage";
  solution.iterations = 7;
  solution.satellites_used = 11;
  solution.carrier_phases_used = 9;
  solution.cycle_slips_detected = 2;
  solution.robust_alpha = -0.75;
  solution.loss_name = "scale_mixture";
  solution.robust_scale = 0.6;
  solution.robust_inlier_share = 0.7;
  solution.robust_outlier_scale = 6.5;
  estimator::SatelliteResidualReport residual;
  residual.satellite = {gnss::Constellation::kBeidou, 14};
  residual.elevation_rad = geodesy::degToRad(30.0);
  residual.robust_weight = 0.2;
  residual.carrier_phase_continuity = "doppler_mismatch";
  residual.carrier_phase_residual_m = 0.004;
  solution.residuals.push_back(residual);
  const rfgo::FusionStatus message = toFusionStatusMessage(solution, kLeapSeconds, "enu");
  EXPECT_EQ(message.state, rfgo::FusionStatus::STATE_DEGRADED);
  EXPECT_EQ(message.header.frame_id, "enu");
  EXPECT_EQ(message.iterations, 7);
  EXPECT_EQ(message.satellites_used, 11);
  EXPECT_DOUBLE_EQ(message.robust_alpha, -0.75);
  EXPECT_EQ(message.loss_name, "scale_mixture");
  EXPECT_DOUBLE_EQ(message.robust_scale, 0.6);
  EXPECT_DOUBLE_EQ(message.robust_inlier_share, 0.7);
  EXPECT_DOUBLE_EQ(message.robust_outlier_scale, 6.5);
  ASSERT_EQ(message.residuals.size(), 1u);
  EXPECT_EQ(message.residuals[0].constellation, rfgo::RawObservation::CONSTELLATION_BEIDOU);
  EXPECT_NEAR(message.residuals[0].elevation_deg, 30.0, 1e-4);
  EXPECT_DOUBLE_EQ(message.residuals[0].robust_weight, 0.2);
  EXPECT_EQ(message.carrier_phases_used, 9);
  EXPECT_EQ(message.cycle_slips_detected, 2);
  EXPECT_EQ(message.residuals[0].carrier_phase_continuity, "doppler_mismatch");
  EXPECT_DOUBLE_EQ(message.residuals[0].carrier_phase_residual_m, 0.004);
  EXPECT_TRUE(std::isnan(message.residuals[0].carrier_phase_sigma_m));
}

sensor_msgs::NavSatFix goodNavSatFix() {
  sensor_msgs::NavSatFix message;
  message.header.stamp = ros::Time(1700000000, 0);
  message.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  message.latitude = 22.3;
  message.longitude = 114.17;
  message.altitude = 12.0;
  message.position_covariance = {4.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 9.0};
  message.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
  return message;
}

/// The field of the one issue a refused NavSatFix gives (empty when it is accepted).
std::string refusedNavSatFixField(const sensor_msgs::NavSatFix& message) {
  InputReport report;
  estimator::PositionFix fix;
  if (toPositionFix(message, "/gnss/navsatfix", kLeapSeconds, estimator::PositionFixOptions(), &fix, &report)) return "";
  EXPECT_EQ(report.issues.size(), 1u);
  EXPECT_EQ(report.skipped_records, 1u);
  return report.issues.empty() ? "?" : report.issues.front().field;
}

TEST(MessageConversion, NavSatFixBecomesAPositionFix) {
  InputReport report;
  estimator::PositionFix fix;
  ASSERT_TRUE(toPositionFix(goodNavSatFix(), "/gnss/navsatfix", kLeapSeconds, estimator::PositionFixOptions(), &fix, &report));
  EXPECT_EQ(fix.time, fromRosTime(ros::Time(1700000000, 0), kLeapSeconds));
  const geodesy::Geodetic geodetic = geodesy::ecefToGeodetic(fix.position_ecef_m);
  EXPECT_NEAR(geodesy::radToDeg(geodetic.latitude_rad), 22.3, 1e-9);
  EXPECT_NEAR(geodetic.height_m, 12.0, 1e-6);
  EXPECT_DOUBLE_EQ(fix.covariance_enu_m2(2, 2), 9.0);
  sensor_msgs::NavSatFix unknown = goodNavSatFix();
  unknown.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
  unknown.position_covariance.fill(0.0);  // what drivers without a covariance send
  estimator::PositionFixOptions options;
  options.default_horizontal_std_m = 6.0;
  ASSERT_TRUE(toPositionFix(unknown, "/gnss/navsatfix", kLeapSeconds, options, &fix, &report));
  EXPECT_TRUE(fix.covariance_from_default);
  EXPECT_DOUBLE_EQ(fix.covariance_enu_m2(0, 0), 36.0);
}

TEST(MessageConversion, BadNavSatFixIsRefusedByField) {
  sensor_msgs::NavSatFix message = goodNavSatFix();
  message.latitude = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusedNavSatFixField(message), "latitude");
  message = goodNavSatFix();
  message.status.status = sensor_msgs::NavSatStatus::STATUS_NO_FIX;
  EXPECT_EQ(refusedNavSatFixField(message), "status");
  message = goodNavSatFix();
  message.position_covariance[4] = -2.0;
  EXPECT_EQ(refusedNavSatFixField(message), "position_covariance[4]");
  message = goodNavSatFix();
  message.position_covariance[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusedNavSatFixField(message), "position_covariance[0]");
  message = goodNavSatFix();
  message.header.stamp = ros::Time();
  EXPECT_EQ(refusedNavSatFixField(message), "header.stamp");
  message = goodNavSatFix();
  message.status.status = sensor_msgs::NavSatStatus::STATUS_SBAS_FIX;  // any fix status is a fix
  EXPECT_EQ(refusedNavSatFixField(message), "");
}

}  // namespace
}  // namespace rfgo::ros_adapter
