#include "rfgo/estimator/mounting_detection.h"

#include <cmath>
#include <complex>
#include <limits>

#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/steady_sensor_vertical.h"

namespace rfgo::estimator {

namespace {

/// A level basis (e1, e2) of the sensor frame with `up`.
void levelBasis(const Eigen::Vector3d& up, Eigen::Vector3d* e1, Eigen::Vector3d* e2) {
  Eigen::Vector3d axis = std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *e1 = (axis - axis.dot(up) * up).normalized();
  *e2 = up.cross(*e1);
}

}  // namespace

MountingDetectionResult detectMounting(const CalibrationRecord& record, double correction_s,
                                       const TimeOffsetAcquisitionOptions& interval_options,
                                       const MountingDetectionOptions& options) {
  MountingDetectionResult result;
  const std::vector<GnssMotionInterval> intervals = record.intervals(interval_options.interval_s);
  const SteadySensorVertical vertical(record, intervals, options.maximum_unaccelerated_m_per_s2, 0.0, correction_s);
  Eigen::Vector3d up;
  const double everything_s = std::numeric_limits<double>::infinity();
  if (!vertical.up(-everything_s, everything_s, &up, &result.unaccelerated_intervals) ||
      result.unaccelerated_intervals < options.minimum_unaccelerated_intervals) {
    result.reason = "too few unaccelerated intervals for the vertical";
    return result;
  }
  Eigen::Vector3d e1, e2;
  levelBasis(up, &e1, &e2);
  std::complex<double> sum(0.0, 0.0);
  double magnitudes = 0.0;
  for (const GnssMotionInterval& interval : intervals) {
    const Eigen::Vector2d acceleration = interval.horizontalAcceleration();
    if (acceleration.norm() < options.minimum_accelerated_m_per_s2 ||
        interval.minimumHorizontalSpeed() < interval_options.minimum_speed_m_per_s) {
      continue;
    }
    Eigen::Vector3d rate, force;
    if (!record.imuMeans(interval.start_s - correction_s, interval.end_s - correction_s, &rate, &force)) continue;
    const Eigen::Vector2d course = (interval.start_velocity_enu_m_per_s + interval.end_velocity_enu_m_per_s).head<2>().normalized();
    const std::complex<double> gnss(acceleration.dot(course), course.x() * acceleration.y() - course.y() * acceleration.x());
    const std::complex<double> imu(force.dot(e1), force.dot(e2));
    sum += imu * std::conj(gnss);
    magnitudes += std::abs(imu) * std::abs(gnss);
    ++result.accelerated_intervals;
  }
  result.coherence = magnitudes > 0.0 ? std::abs(sum) / magnitudes : 0.0;
  if (result.accelerated_intervals < options.minimum_accelerated_intervals) {
    result.reason = "too few accelerated intervals for the forward axis";
    return result;
  }
  if (result.coherence < options.minimum_coherence) {
    result.reason = "the accelerated intervals disagree on the forward axis";
    return result;
  }
  const double psi = std::arg(sum);
  const Eigen::Vector3d forward = std::cos(psi) * e1 + std::sin(psi) * e2;
  result.imu_to_body_rotation.row(0) = forward.transpose();
  result.imu_to_body_rotation.row(1) = up.cross(forward).transpose();
  result.imu_to_body_rotation.row(2) = up.transpose();
  result.found = true;
  return result;
}

double rotationDifferenceDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double cosine = std::clamp(0.5 * ((a * b.transpose()).trace() - 1.0), -1.0, 1.0);
  return geodesy::radToDeg(std::acos(cosine));
}

Eigen::Vector3d rollPitchYawDeg(const Eigen::Matrix3d& rotation) {
  const double pitch = -std::asin(std::clamp(rotation(2, 0), -1.0, 1.0));
  const double roll = std::atan2(rotation(2, 1), rotation(2, 2));
  const double yaw = std::atan2(rotation(1, 0), rotation(0, 0));
  return Eigen::Vector3d(geodesy::radToDeg(roll), geodesy::radToDeg(pitch), geodesy::radToDeg(yaw));
}

}  // namespace rfgo::estimator
