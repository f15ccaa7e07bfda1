#pragma once
/// A small, exact synthetic drive for the estimator tests: a vehicle on a flat circle at constant speed
/// (closed-form specific force and angular rate, no noise unless asked), a nominal GPS+Galileo constellation
/// of Kepler ephemerides, and pseudoranges/Dopplers computed with the GNSS engine's own satellite model
/// (no atmosphere; the test disables the corrections). Independent of rfgo_sim so that the estimator is
/// checked against closed forms.
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "rfgo/common/geodesy.h"
#include "rfgo/gnss/ephemeris.h"
#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/gnss/satellite_orbit.h"
#include "rfgo/imu/imu_sample.h"

namespace rfgo::test {

struct SyntheticDrive {
  // Configuration.
  geodesy::Geodetic origin{geodesy::degToRad(22.30), geodesy::degToRad(114.18), 10.0};
  gnss::GnssTime start = gnss::GnssTime::fromGpsWeekSeconds(2051, 46700.0);
  double duration_s = 60.0;
  double radius_m = 80.0;
  double speed_m_per_s = 8.0;
  double imu_rate_hz = 200.0;
  double gravity_m_per_s2 = 9.79;
  double receiver_clock_m = 3000.0;          ///< at start
  double receiver_clock_drift_m_per_s = 0.8;
  double pseudorange_noise_m = 0.0;
  double doppler_noise_hz = 0.0;
  /// Satellites whose pseudorange carries an extra positive delay (NLOS-like) [m].
  std::set<int> biased_gps_prns;
  double bias_m = 0.0;
  /// A receiver clock step (u-blox style millisecond jump) from this time on [s after start]; < 0: none.
  double clock_step_at_s = -1.0;
  double clock_step_m = 0.0;
  /// GNSS antenna in the body frame (forward-left-up, x along the velocity) [m]: the observations are made
  /// at the antenna, which moves with v + R (omega x l) on the circle.
  Eigen::Vector3d antenna_lever_arm_body_m = Eigen::Vector3d::Zero();
  unsigned seed = 1;

  std::vector<gnss::KeplerEphemeris> ephemerides;
  std::vector<gnss::ObservationEpoch> epochs;
  std::vector<imu::ImuSample> imu;
  std::vector<Eigen::Vector3d> true_positions_enu;  ///< at each epoch (true time)

  double yawRate() const { return speed_m_per_s / radius_m; }
  Eigen::Vector3d positionEnu(double t) const {
    const double w = yawRate();
    return {radius_m * std::sin(w * t), radius_m * (1.0 - std::cos(w * t)), 0.0};
  }
  Eigen::Vector3d velocityEnu(double t) const {
    const double w = yawRate();
    return {speed_m_per_s * std::cos(w * t), speed_m_per_s * std::sin(w * t), 0.0};
  }
  /// Body to ENU: a yaw of w t about the vertical.
  Eigen::Matrix3d orientation(double t) const { return Eigen::AngleAxisd(yawRate() * t, Eigen::Vector3d::UnitZ()).matrix(); }
  Eigen::Vector3d antennaPositionEnu(double t) const { return positionEnu(t) + orientation(t) * antenna_lever_arm_body_m; }
  Eigen::Vector3d antennaVelocityEnu(double t) const {
    return velocityEnu(t) + orientation(t) * Eigen::Vector3d(0.0, 0.0, yawRate()).cross(antenna_lever_arm_body_m);
  }

  void generate() {
    const geodesy::LocalEnuFrame frame(origin);
    makeConstellation();
    std::mt19937 generator(seed);
    std::normal_distribution<double> normal;
    // IMU: body forward-left-up, x along the velocity, no Earth rotation (the estimator neglects it too).
    const double w = yawRate();
    for (double t = -2.0; t <= duration_s + 1.0; t += 1.0 / imu_rate_hz) {
      imu::ImuSample sample;
      sample.time_s = start.gpsSeconds() + t;
      sample.specific_force_m_per_s2 = {0.0, speed_m_per_s * w, gravity_m_per_s2};
      sample.angular_rate_rad_per_s = {0.0, 0.0, w};
      imu.push_back(sample);
    }
    for (double t = 0.0; t <= duration_s + 1e-9; t += 1.0) {
      const gnss::GnssTime true_time = start + t;
      const double clock_m = receiver_clock_m + receiver_clock_drift_m_per_s * t +
                             (clock_step_at_s >= 0.0 && t >= clock_step_at_s ? clock_step_m : 0.0);
      const Eigen::Vector3d receiver = frame.enuToEcef(antennaPositionEnu(t));
      const Eigen::Vector3d receiver_velocity = frame.rotateEnuToEcef(antennaVelocityEnu(t));
      gnss::ObservationEpoch epoch;
      epoch.time = true_time + clock_m / gnss::kSpeedOfLightMPerS;  // receiver clock reading
      for (const gnss::KeplerEphemeris& ephemeris : ephemerides) {
        // Transmit time and the Sagnac-corrected range, iterated.
        double range = 2.2e7;
        gnss::SatelliteState state;
        for (int iteration = 0; iteration < 6; ++iteration) {
          state = gnss::keplerSatelliteState(ephemeris, true_time - range / gnss::kSpeedOfLightMPerS);
          const double omega_over_c = geodesy::Wgs84::kEarthRotationRateRadPerS / gnss::kSpeedOfLightMPerS;
          range = (state.position_m - receiver).norm() +
                  omega_over_c * (state.position_m.x() * receiver.y() - state.position_m.y() * receiver.x());
        }
        const Eigen::Vector3d line_of_sight = (state.position_m - receiver).normalized();
        const Eigen::Vector3d up = frame.rotateEnuToEcef(Eigen::Vector3d::UnitZ());
        if (line_of_sight.dot(up) < std::sin(geodesy::degToRad(15.0))) continue;
        const double omega_over_c = geodesy::Wgs84::kEarthRotationRateRadPerS / gnss::kSpeedOfLightMPerS;
        const Eigen::Vector3d& s = state.position_m;
        const Eigen::Vector3d& sv = state.velocity_m_per_s;
        const double range_rate = line_of_sight.dot(sv - receiver_velocity) +
                                  omega_over_c * (sv.x() * receiver.y() + s.x() * receiver_velocity.y() -
                                                  sv.y() * receiver.x() - s.y() * receiver_velocity.x());
        gnss::SatelliteObservation satellite;
        satellite.satellite = ephemeris.satellite;
        gnss::SignalObservation signal;
        signal.code = "1C";
        const bool biased = ephemeris.satellite.constellation == gnss::Constellation::kGps &&
                            biased_gps_prns.count(ephemeris.satellite.prn) > 0;
        signal.pseudorange_m = range + clock_m - gnss::kSpeedOfLightMPerS * state.clock_offset_s +
                               pseudorange_noise_m * normal(generator) + (biased ? bias_m : 0.0);
        const double frequency = gnss::signalFrequencyHz(ephemeris.satellite.constellation, "1C", 0);
        const double measured_rate = range_rate + receiver_clock_drift_m_per_s -
                                     gnss::kSpeedOfLightMPerS * state.clock_drift_s_per_s;
        signal.doppler_hz = -measured_rate * frequency / gnss::kSpeedOfLightMPerS + doppler_noise_hz * normal(generator);
        signal.cn0_dbhz = 45.0;
        satellite.signals.push_back(signal);
        epoch.satellites.push_back(satellite);
      }
      epochs.push_back(epoch);
      true_positions_enu.push_back(positionEnu(t));
    }
  }

 private:
  void makeConstellation() {
    const gnss::GnssTime toe = start + 600.0;
    int prn = 1;
    for (gnss::Constellation constellation : {gnss::Constellation::kGps, gnss::Constellation::kGalileo}) {
      const bool gps = constellation == gnss::Constellation::kGps;
      const int planes = gps ? 6 : 3, per_plane = gps ? 4 : 6;
      for (int plane = 0; plane < planes; ++plane) {
        for (int slot = 0; slot < per_plane; ++slot) {
          gnss::KeplerEphemeris ephemeris;
          ephemeris.satellite = {constellation, gps ? prn : prn - 24};
          ++prn;
          ephemeris.toe = toe;
          ephemeris.toc = toe;
          ephemeris.transmission_time = toe - 3600.0;
          ephemeris.week = gps ? toe.gpsWeek() : toe.gpsWeek() - 1024;
          ephemeris.toe_seconds_of_week = toe.gpsTimeOfWeek();
          ephemeris.sqrt_semi_major_axis_sqrt_m = gps ? 5153.7 : 5440.6;
          ephemeris.eccentricity = 0.005 + 0.001 * slot;
          ephemeris.inclination_rad = geodesy::degToRad(gps ? 55.0 : 56.0);
          ephemeris.right_ascension_rad = geodesy::degToRad(60.0 * plane * (gps ? 1.0 : 2.0) + 17.0);
          ephemeris.right_ascension_rate_rad_per_s = -8e-9;
          ephemeris.argument_of_perigee_rad = 0.3;
          ephemeris.mean_anomaly_rad = 2.0 * geodesy::kPi * slot / per_plane + 0.4 * plane;
          ephemeris.clock_bias_s = 1e-5 * (slot - 2);
          ephemeris.clock_drift_s_per_s = 1e-12;
          ephemeris.iode = ephemeris.iodc = 7;
          ephemeris.accuracy_m = 2.0;
          ephemeris.fit_interval_h = 4.0;
          ephemeris.data_sources = gps ? 0 : 517;  // Galileo I/NAV E1-B
          ephemerides.push_back(ephemeris);
        }
      }
    }
  }
};

}  // namespace rfgo::test
