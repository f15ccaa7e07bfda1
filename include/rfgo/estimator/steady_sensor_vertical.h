#pragma once
/// @file steady_sensor_vertical.h
/// The sensor-frame up direction from gravity, free of the vehicle's acceleration: the mean specific force
/// over the steady GNSS intervals only. An accelerometer measures f = a - g; averaged over a stretch where the
/// vehicle speeds up (or turns) for several seconds, f tilts towards a by about |a| / g, and the part of the
/// later "horizontal" specific force along a is then the acceleration minus its average over that stretch.
/// An interval is steady when its GNSS horizontal acceleration and that of every interval starting within
/// margin_s of it are below a threshold: the margin covers the IMU-GNSS offset not yet known, so that the
/// IMU readings that belong to a steady interval are steady too.

#include <Eigen/Core>

#include <vector>

#include "rfgo/estimator/calibration_record.h"

namespace rfgo::estimator {

class SteadySensorVertical {
 public:
  /// `intervals` in time order (CalibrationRecord::intervals); the IMU of an interval [t0, t1] is read over
  /// [t0 - correction_s, t1 - correction_s] (GNSS time = record time + correction_s).
  SteadySensorVertical(const CalibrationRecord& record, const std::vector<GnssMotionInterval>& intervals,
                       double maximum_acceleration_m_per_s2, double margin_s, double correction_s);

  /// The normalised mean specific force over the steady intervals starting in [from_s, to_s] (GNSS time)
  /// and their number; without any, over all of those intervals (good enough to project an angular rate on,
  /// not to take the acceleration off) with *steady_intervals = 0. False without IMU data there.
  bool up(double from_s, double to_s, Eigen::Vector3d* up, int* steady_intervals) const;

 private:
  std::vector<double> start_times_s_;
  /// Running sums over the intervals of the mean specific force x duration, the same over the steady ones
  /// only, and the steady count.
  std::vector<Eigen::Vector3d> force_sums_, steady_force_sums_;
  std::vector<int> steady_counts_;
};

}  // namespace rfgo::estimator
