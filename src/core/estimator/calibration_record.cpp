#include "rfgo/estimator/calibration_record.h"

#include <algorithm>
#include <cmath>

namespace rfgo::estimator {

namespace {
double wrapAngle(double angle_rad) { return std::atan2(std::sin(angle_rad), std::cos(angle_rad)); }
}  // namespace

Eigen::Vector2d GnssMotionInterval::horizontalAcceleration() const {
  return (end_velocity_enu_m_per_s - start_velocity_enu_m_per_s).head<2>() / duration_s();
}

double GnssMotionInterval::minimumHorizontalSpeed() const {
  return std::min(start_velocity_enu_m_per_s.head<2>().norm(), end_velocity_enu_m_per_s.head<2>().norm());
}

double GnssMotionInterval::courseRate() const {
  const double start = std::atan2(start_velocity_enu_m_per_s.y(), start_velocity_enu_m_per_s.x());
  const double end = std::atan2(end_velocity_enu_m_per_s.y(), end_velocity_enu_m_per_s.x());
  return wrapAngle(end - start) / duration_s();
}

void CalibrationRecord::addImu(double time_s, const Eigen::Vector3d& angular_rate_rad_per_s,
                               const Eigen::Vector3d& specific_force_m_per_s2) {
  if (!times_.empty() && time_s <= times_.back()) return;
  Eigen::Matrix<double, 6, 1> reading;
  reading << angular_rate_rad_per_s, specific_force_m_per_s2;
  Eigen::Matrix<double, 6, 1> integral = Eigen::Matrix<double, 6, 1>::Zero();
  if (!times_.empty()) integral = integrals_.back() + 0.5 * (time_s - times_.back()) * (reading + readings_.back());
  times_.push_back(time_s);
  readings_.push_back(reading);
  integrals_.push_back(integral);
}

Eigen::Matrix<double, 6, 1> CalibrationRecord::integralAt(double time_s) const {
  if (time_s <= times_.front()) return integrals_.front();
  if (time_s >= times_.back()) return integrals_.back();
  const std::size_t upper = std::upper_bound(times_.begin(), times_.end(), time_s) - times_.begin();
  const std::size_t lower = upper - 1;
  const double dt = time_s - times_[lower];
  const double fraction = dt / (times_[upper] - times_[lower]);
  const Eigen::Matrix<double, 6, 1> reading = readings_[lower] + fraction * (readings_[upper] - readings_[lower]);
  return integrals_[lower] + 0.5 * dt * (readings_[lower] + reading);
}

bool CalibrationRecord::imuMeans(double start_s, double end_s, Eigen::Vector3d* angular_rate_rad_per_s,
                                 Eigen::Vector3d* specific_force_m_per_s2) const {
  if (times_.size() < 2 || start_s < times_.front() || end_s > std::min(times_.back(), imu_horizon_s_) || end_s <= start_s) {
    return false;
  }
  const Eigen::Matrix<double, 6, 1> mean = (integralAt(end_s) - integralAt(start_s)) / (end_s - start_s);
  *angular_rate_rad_per_s = mean.head<3>();
  *specific_force_m_per_s2 = mean.tail<3>();
  return true;
}

std::vector<GnssMotionInterval> CalibrationRecord::intervals(double interval_s) const {
  std::vector<GnssMotionInterval> result;
  std::size_t end = 0;
  for (std::size_t start = 0; start < velocities_.size(); ++start) {
    end = std::max(end, start + 1);
    while (end < velocities_.size() && velocities_[end].time_s - velocities_[start].time_s < interval_s - 1e-6) ++end;
    if (end >= velocities_.size()) break;
    const GnssVelocitySample& a = velocities_[start];
    const GnssVelocitySample& b = velocities_[end];
    if (b.time_s - a.time_s > 2.0 * interval_s) continue;  // a gap in the GNSS velocities
    result.push_back({a.time_s, b.time_s, a.velocity_enu_m_per_s, b.velocity_enu_m_per_s,
                      std::max(a.horizontal_std_m_per_s, b.horizontal_std_m_per_s)});
  }
  return result;
}

void CalibrationRecord::clear() {
  times_.clear();
  readings_.clear();
  integrals_.clear();
  velocities_.clear();
}

}  // namespace rfgo::estimator
