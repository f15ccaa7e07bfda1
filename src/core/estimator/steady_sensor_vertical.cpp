#include "rfgo/estimator/steady_sensor_vertical.h"

#include <algorithm>

namespace rfgo::estimator {

namespace {

/// Whether each interval and every interval starting within margin_s of it is below the acceleration.
std::vector<bool> steadyFlags(const std::vector<GnssMotionInterval>& intervals, double maximum_acceleration_m_per_s2,
                              double margin_s) {
  std::vector<bool> below(intervals.size()), steady(intervals.size());
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    below[i] = intervals[i].horizontalAcceleration().norm() <= maximum_acceleration_m_per_s2;
  }
  std::size_t first = 0, last = 0;
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    while (intervals[first].start_s < intervals[i].start_s - margin_s) ++first;
    last = std::max(last, i);
    while (last + 1 < intervals.size() && intervals[last + 1].start_s <= intervals[i].start_s + margin_s) ++last;
    steady[i] = std::all_of(below.begin() + static_cast<long>(first), below.begin() + static_cast<long>(last) + 1,
                            [](bool b) { return b; });
  }
  return steady;
}

}  // namespace

SteadySensorVertical::SteadySensorVertical(const CalibrationRecord& record, const std::vector<GnssMotionInterval>& intervals,
                                           double maximum_acceleration_m_per_s2, double margin_s, double correction_s) {
  const std::vector<bool> steady = steadyFlags(intervals, maximum_acceleration_m_per_s2, margin_s);
  force_sums_.push_back(Eigen::Vector3d::Zero());
  steady_force_sums_.push_back(Eigen::Vector3d::Zero());
  steady_counts_.push_back(0);
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    const GnssMotionInterval& interval = intervals[i];
    Eigen::Vector3d rate, force;
    const bool covered = record.imuMeans(interval.start_s - correction_s, interval.end_s - correction_s, &rate, &force);
    const Eigen::Vector3d weighted = covered ? Eigen::Vector3d(force * interval.duration_s()) : Eigen::Vector3d::Zero();
    const bool steady_and_covered = covered && steady[i];
    start_times_s_.push_back(interval.start_s);
    force_sums_.push_back(force_sums_.back() + weighted);
    steady_force_sums_.push_back(steady_force_sums_.back() + (steady_and_covered ? weighted : Eigen::Vector3d::Zero()));
    steady_counts_.push_back(steady_counts_.back() + (steady_and_covered ? 1 : 0));
  }
}

bool SteadySensorVertical::up(double from_s, double to_s, Eigen::Vector3d* up, int* steady_intervals) const {
  const std::size_t begin = std::lower_bound(start_times_s_.begin(), start_times_s_.end(), from_s) - start_times_s_.begin();
  const std::size_t end = std::upper_bound(start_times_s_.begin(), start_times_s_.end(), to_s) - start_times_s_.begin();
  *steady_intervals = end > begin ? steady_counts_[end] - steady_counts_[begin] : 0;
  if (end <= begin) return false;
  const Eigen::Vector3d sum = *steady_intervals > 0 ? Eigen::Vector3d(steady_force_sums_[end] - steady_force_sums_[begin])
                                                    : Eigen::Vector3d(force_sums_[end] - force_sums_[begin]);
  if (sum.norm() <= 0.0) return false;
  *up = sum.normalized();
  return true;
}

}  // namespace rfgo::estimator
