#include "rfgo/imu/imu_buffer.h"

#include <algorithm>

namespace rfgo::imu {

ImuBuffer::ImuBuffer(const Eigen::Matrix3d& sensor_to_body) : sensor_to_body_(sensor_to_body) {}

std::optional<ImuSample> ImuBuffer::add(const ImuSample& sensor_sample) {
  if (!samples_.empty() && sensor_sample.time_s <= samples_.back().time_s) {
    ++rejected_samples_;
    return std::nullopt;
  }
  ImuSample body = sensor_sample;
  body.specific_force_m_per_s2 = sensor_to_body_ * sensor_sample.specific_force_m_per_s2;
  body.angular_rate_rad_per_s = sensor_to_body_ * sensor_sample.angular_rate_rad_per_s;
  samples_.push_back(body);
  return body;
}

void ImuBuffer::discardBefore(double keep_after_s) {
  while (samples_.size() > 2 && samples_[1].time_s < keep_after_s) samples_.pop_front();
}

std::vector<ImuSample> ImuBuffer::between(double start_s, double end_s) const {
  // Sample i belongs when (t_i >= start or t_i+1 > start) and (t_i <= end or t_i-1 < end); the times are
  // strictly increasing, so that is one index range.
  const auto by_time = [](double t, const ImuSample& sample) { return t < sample.time_s; };
  const std::size_t count = samples_.size();
  const auto first_after_start = static_cast<std::size_t>(
      std::upper_bound(samples_.begin(), samples_.end(), start_s, by_time) - samples_.begin());
  std::size_t first = first_after_start > 0 ? first_after_start - 1 : 0;
  if (first_after_start == count && (count == 0 || samples_.back().time_s < start_s)) first = count;
  const auto first_after_end = static_cast<std::size_t>(
      std::upper_bound(samples_.begin(), samples_.end(), end_s, by_time) - samples_.begin());
  std::size_t last = first_after_end;  // exclusive
  if (first_after_end < count && first_after_end > 0 && samples_[first_after_end - 1].time_s < end_s) ++last;
  std::vector<ImuSample> result;
  if (first < last) result.assign(samples_.begin() + static_cast<std::ptrdiff_t>(first),
                                  samples_.begin() + static_cast<std::ptrdiff_t>(last));
  return result;
}

Eigen::Vector3d angularRateAt(const std::vector<ImuSample>& samples, double time_s) {
  if (samples.empty()) return Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (samples[i].time_s < time_s) continue;
    const double span = samples[i].time_s - samples[i - 1].time_s;
    const double weight = span > 0.0 ? (time_s - samples[i - 1].time_s) / span : 1.0;
    return (1.0 - weight) * samples[i - 1].angular_rate_rad_per_s + weight * samples[i].angular_rate_rad_per_s;
  }
  return samples.back().angular_rate_rad_per_s;
}

double largestSampleGap(const std::vector<ImuSample>& samples, double start_s, double end_s) {
  double largest_gap_s = samples.empty() ? end_s - start_s : 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    largest_gap_s = std::max(largest_gap_s, samples[i].time_s - samples[i - 1].time_s);
  }
  return largest_gap_s;
}

bool samplesBridgeInterval(const std::vector<ImuSample>& samples, double start_s, double end_s, double maximum_gap_s,
                           double maximum_lag_s, double* largest_gap_s) {
  const double largest_s = largestSampleGap(samples, start_s, end_s);
  if (largest_gap_s) *largest_gap_s = largest_s;
  return samples.size() >= 2 && samples.front().time_s <= start_s + maximum_gap_s &&
         samples.back().time_s >= end_s - maximum_lag_s && largest_s <= maximum_gap_s;
}

}  // namespace rfgo::imu
