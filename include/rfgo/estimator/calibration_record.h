#pragma once
/// @file calibration_record.h
/// What the start-up calibration (startup_calibration.h) collects: the IMU readings in the sensor frame, as
/// running integrals so that the mean over any interval is two look-ups, and the GNSS single-point velocities
/// of the epochs. The time-offset search (time_offset_acquisition.h) and the mounting detection
/// (mounting_detection.h) read it.

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace rfgo::estimator {

/// A GNSS single-point velocity (ENU) at an epoch.
struct GnssVelocitySample {
  double time_s = 0.0;                           ///< GNSS time [s]
  Eigen::Vector3d velocity_enu_m_per_s = Eigen::Vector3d::Zero();
  double horizontal_std_m_per_s = 0.0;           ///< 1-sigma of one horizontal component [m/s]
};

/// Two GNSS velocities at least `interval_s` apart: the course rate and acceleration over the interval.
struct GnssMotionInterval {
  double start_s = 0.0, end_s = 0.0;             ///< GNSS time [s]
  Eigen::Vector3d start_velocity_enu_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_velocity_enu_m_per_s = Eigen::Vector3d::Zero();
  double velocity_std_m_per_s = 0.0;             ///< the larger horizontal sigma of the two [m/s]

  double duration_s() const { return end_s - start_s; }
  /// Mean horizontal ENU acceleration over the interval [m/s^2].
  Eigen::Vector2d horizontalAcceleration() const;
  /// The lower of the two horizontal speeds [m/s].
  double minimumHorizontalSpeed() const;
  /// Change of the course (direction of the horizontal velocity, counter-clockwise) per second [rad/s].
  double courseRate() const;
};

class CalibrationRecord {
 public:
  /// One IMU reading in the sensor frame at `time_s` (GNSS time with the offset in use); in time order.
  void addImu(double time_s, const Eigen::Vector3d& angular_rate_rad_per_s, const Eigen::Vector3d& specific_force_m_per_s2);
  void addVelocity(const GnssVelocitySample& velocity) { velocities_.push_back(velocity); }

  /// Means of the angular rate and the specific force over [start_s, end_s] (trapezoidal integrals,
  /// interpolated at the ends); false when the IMU does not cover the interval.
  bool imuMeans(double start_s, double end_s, Eigen::Vector3d* angular_rate_rad_per_s,
                Eigen::Vector3d* specific_force_m_per_s2) const;
  /// IMU after this time is not used by imuMeans() (default: none is excluded), so that a search sees the same
  /// IMU whether it runs live (samples arrive ahead of the epochs) or offline [s, the record's time].
  void setImuHorizon(double time_s) { imu_horizon_s_ = time_s; }
  /// Pairs of consecutive velocities (each with the first later one at least interval_s after it, and at most
  /// 2 interval_s after it).
  std::vector<GnssMotionInterval> intervals(double interval_s) const;

  double firstImuTime() const { return times_.empty() ? 0.0 : times_.front(); }
  double lastImuTime() const { return times_.empty() ? 0.0 : times_.back(); }
  double firstVelocityTime() const { return velocities_.empty() ? 0.0 : velocities_.front().time_s; }
  double lastVelocityTime() const { return velocities_.empty() ? 0.0 : velocities_.back().time_s; }
  std::size_t velocityCount() const { return velocities_.size(); }
  void clear();

 private:
  double imu_horizon_s_ = std::numeric_limits<double>::infinity();
  /// Integral of [angular rate, specific force] from the first sample to `time_s` (clamped to the record).
  Eigen::Matrix<double, 6, 1> integralAt(double time_s) const;

  std::vector<double> times_;
  std::vector<Eigen::Matrix<double, 6, 1>> readings_;   ///< [angular rate, specific force]
  std::vector<Eigen::Matrix<double, 6, 1>> integrals_;  ///< running trapezoidal integrals
  std::vector<GnssVelocitySample> velocities_;
};

}  // namespace rfgo::estimator
