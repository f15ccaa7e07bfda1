// The sensor vertical of the start-up calibration (steady_sensor_vertical.h) and the terms of the time-offset
// search (time_offset_acquisition.h) against the truth of the simulated open-sky drive (IMU and GNSS
// synchronised): the vertical from the steady intervals stays within a degree of the true one where the
// plain mean specific force over the same window tilts towards the acceleration, and the search finds a zero
// correction within 10 ms from each of its two terms alone and from both, with the true and with the
// single-point velocities. (The plain mean put the acceleration term's minimum 0.13 ... 0.18 s off.)
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

#include "rfgo/app/configuration_loader.h"
#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/steady_sensor_vertical.h"
#include "rfgo/estimator/time_offset_acquisition.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/spp.h"
#include "simulated_drive.h"
#include "simulated_replay.h"

namespace rfgo::estimator {
namespace {

EstimatorOptions driveOptions() { return test::simulatedDriveOptions(); }
const test::SimulatedDrive& openSky() { return test::openSkyDrive(); }

/// The drive's IMU and, at each epoch, its true velocity (`true_velocities`) or its single-point velocity;
/// with `gyro_lead_samples`, each sample carries the angular rate of that many samples later.
CalibrationRecord record(bool true_velocities, std::size_t gyro_lead_samples = 0) {
  const EstimatorOptions options = driveOptions();
  gnss::EphemerisStore ephemerides(options.ephemeris);
  ephemerides.add(openSky().navigation);
  CalibrationRecord result;
  const std::vector<imu::ImuSample>& imu = openSky().imu;
  for (std::size_t i = 0; i + gyro_lead_samples < imu.size(); ++i) {
    result.addImu(imu[i].time_s, imu[i + gyro_lead_samples].angular_rate_rad_per_s, imu[i].specific_force_m_per_s2);
  }
  for (const gnss::ObservationEpoch& epoch : openSky().epochs) {
    const eval::TrajectoryPoint* truth = openSky().truthAt(epoch.time);
    if (true_velocities) {
      if (truth && truth->velocity_enu_m_per_s) result.addVelocity({epoch.time.gpsSeconds(), *truth->velocity_enu_m_per_s, 0.05});
      continue;
    }
    const gnss::SppSolution fix = gnss::solveSpp(epoch, ephemerides, options.spp, nullptr);
    if (!fix.valid || !fix.velocity_valid) continue;
    const geodesy::Geodetic where = geodesy::ecefToGeodetic(fix.position_ecef_m);
    const Eigen::Matrix3d to_enu = geodesy::ecefToEnuRotation(where.latitude_rad, where.longitude_rad);
    const Eigen::Matrix3d covariance = to_enu * fix.velocity_covariance_ecef_m2_per_s2 * to_enu.transpose();
    result.addVelocity({epoch.time.gpsSeconds(), to_enu * fix.velocity_ecef_m_per_s, std::sqrt(std::max(covariance(0, 0), covariance(1, 1)))});
  }
  return result;
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return geodesy::radToDeg(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
}

TEST(SteadySensorVertical, IsTheTrueVerticalWhereThePlainMeanTilts) {
  ASSERT_FALSE(openSky().epochs.empty());
  const TimeOffsetAcquisitionOptions options = driveOptions().time_offset_acquisition;
  const CalibrationRecord truth_record = record(true);
  const std::vector<GnssMotionInterval> intervals = truth_record.intervals(options.interval_s);
  const SteadySensorVertical steady(truth_record, intervals, options.steady_acceleration_m_per_s2, options.search_range_s, 0.0);
  const SteadySensorVertical plain(truth_record, intervals, 1e9, 0.0, 0.0);  // every interval is "steady"
  double worst_steady_deg = 0.0, worst_plain_deg = 0.0;
  int compared = 0;
  for (const GnssMotionInterval& interval : intervals) {
    const eval::TrajectoryPoint* truth = openSky().truthAt(gnss::GnssTime::fromGpsSeconds(interval.start_s));
    if (!truth || !truth->attitude_enu_body) continue;
    const Eigen::Vector3d true_up = truth->attitude_enu_body->conjugate() * Eigen::Vector3d::UnitZ();
    const double centre_s = 0.5 * (interval.start_s + interval.end_s);
    Eigen::Vector3d up_steady, up_plain;
    int steady_count = 0, plain_count = 0;
    if (!steady.up(centre_s - options.gravity_half_window_s, centre_s + options.gravity_half_window_s, &up_steady, &steady_count) ||
        steady_count == 0 ||
        !plain.up(centre_s - options.gravity_half_window_s, centre_s + options.gravity_half_window_s, &up_plain, &plain_count)) {
      continue;
    }
    worst_steady_deg = std::max(worst_steady_deg, angleDeg(up_steady, true_up));
    worst_plain_deg = std::max(worst_plain_deg, angleDeg(up_plain, true_up));
    ++compared;
  }
  std::printf("%d intervals: worst vertical error %.2f deg from the steady intervals, %.2f deg from all\n", compared,
              worst_steady_deg, worst_plain_deg);
  EXPECT_GT(compared, 100);
  EXPECT_LT(worst_steady_deg, 1.0);
  EXPECT_GT(worst_plain_deg, 2.0);
}

/// The simulated car slips in turns (slip angle 0.25 deg per m/s^2 of lateral acceleration, the simulator's
/// route default): its GNSS course leads its heading by about that gradient times the speed. The lead the
/// course rate alone should find: the gradient times the mean speed of the turning intervals (weighted by the
/// squared course rate, as the cost weighs them) [s].
double courseLeadOfTheSlip(const CalibrationRecord& record, double interval_s) {
  const double gradient_rad_per_m_per_s2 = 0.25 * M_PI / 180.0;
  double weighted_speed = 0.0, weight = 0.0;
  for (const GnssMotionInterval& interval : record.intervals(interval_s)) {
    if (interval.minimumHorizontalSpeed() < 0.5) continue;
    const double rate_squared = interval.courseRate() * interval.courseRate();
    weighted_speed += rate_squared * interval.minimumHorizontalSpeed();
    weight += rate_squared;
  }
  return weight > 0.0 ? gradient_rad_per_m_per_s2 * weighted_speed / weight : std::nan("");
}

TimeOffsetSearchResult searchWith(const CalibrationRecord& record, const std::string& terms, bool slip_term) {
  TimeOffsetAcquisitionOptions options = driveOptions().time_offset_acquisition;
  // A term is switched off by a sigma floor so large that its residuals weigh nothing.
  if (terms == "acceleration") options.course_rate_std_floor_rad_per_s = 1e3;
  if (terms == "course rate") options.acceleration_std_floor_m_per_s2 = 1e3;
  if (!slip_term) options.side_slip_gradient_std_rad_per_m_per_s2 = 0.0;
  return searchTimeOffset(record, options);
}

TEST(TimeOffsetSearchTerms, EachTermFindsZeroOnSynchronisedDataButTheCourseRateAloneTheSlip) {
  ASSERT_FALSE(openSky().epochs.empty());
  for (const bool true_velocities : {true, false}) {
    const CalibrationRecord synchronised = record(true_velocities);
    const double lead_s = courseLeadOfTheSlip(synchronised, driveOptions().time_offset_acquisition.interval_s);
    for (const char* terms : {"both", "acceleration", "course rate"}) {
      const TimeOffsetSearchResult result = searchWith(synchronised, terms, true);
      std::printf("%s velocities, %s: correction %+.4f s +- %.4f s (slip lead %.4f s)\n",
                  true_velocities ? "true" : "single-point", terms, result.correction_s, result.std_s, lead_s);
      // Alone, the course rate cannot tell the slip's lead from an offset (at a steady speed both are a shift).
      const double expected_s = std::string(terms) == "course rate" ? lead_s : 0.0;
      EXPECT_NEAR(result.correction_s, expected_s, 0.010) << terms << (true_velocities ? ", true velocities" : "");
    }
  }
}

// With the acceleration term to fix the offset, the slip term takes the slip's lead out of the course rate.
TEST(TimeOffsetSearchTerms, TheSlipTermTakesTheSlipOutOfTheCombinedSearch) {
  ASSERT_FALSE(openSky().epochs.empty());
  for (const bool true_velocities : {true, false}) {
    const CalibrationRecord synchronised = record(true_velocities);
    const TimeOffsetSearchResult with_slip = searchWith(synchronised, "both", true);
    const TimeOffsetSearchResult without_slip = searchWith(synchronised, "both", false);
    std::printf("%s velocities, both terms: %+.4f s with the slip term, %+.4f s without\n",
                true_velocities ? "true" : "single-point", with_slip.correction_s, without_slip.correction_s);
    EXPECT_LT(std::abs(with_slip.correction_s), 0.005);
    EXPECT_LT(std::abs(with_slip.correction_s), 0.6 * std::abs(without_slip.correction_s));
  }
}


// An IMU whose gyro channel is stamped 0.5 s before its accelerometer (each sample's rate from 50 samples
// later, 100 Hz): the course rate alone finds the gyro's offset, the acceleration alone the accelerometer's,
// and no single offset fits both.
TEST(TimeOffsetSearchTerms, AGyroStampedApartFromTheAccelerometerIsInconsistent) {
  ASSERT_FALSE(openSky().epochs.empty());
  const CalibrationRecord split = record(true, 50);
  const TimeOffsetSearchResult result = searchTimeOffset(split, driveOptions().time_offset_acquisition);
  std::printf("gyro 0.5 s before the accelerometer: %s; gyro alone %+.3f s +- %.3f s, accelerometer alone %+.3f s +- %.3f s\n",
              timeOffsetSearchVerdictName(result.verdict), result.course_rate_correction_s, result.course_rate_std_s,
              result.acceleration_correction_s, result.acceleration_std_s);
  EXPECT_EQ(result.verdict, TimeOffsetSearchVerdict::kInconsistent);
  EXPECT_NEAR(result.course_rate_correction_s, 0.5 + 0.033, 0.03);  // with the slip's lead (above)
  EXPECT_NEAR(result.acceleration_correction_s, 0.0, 0.02);
}

}  // namespace
}  // namespace rfgo::estimator
