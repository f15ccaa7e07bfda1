#include "rfgo/vehicle/wheel_speed.h"

#include <algorithm>
#include <cmath>

namespace rfgo::vehicle {

std::string wheelSpeedProblem(double forward_speed_m_per_s) {
  if (!std::isfinite(forward_speed_m_per_s)) return "not finite";
  if (std::abs(forward_speed_m_per_s) > kMaximumPlausibleSpeedM_per_s) {
    return "implausible: " + std::to_string(forward_speed_m_per_s) + " m/s (more than " +
           std::to_string(static_cast<int>(kMaximumPlausibleSpeedM_per_s)) + " m/s)";
  }
  return "";
}

bool WheelSpeedBuffer::add(const WheelSpeedSample& sample) {
  if (!std::isfinite(sample.time_s) || !std::isfinite(sample.forward_speed_m_per_s) ||
      (!samples_.empty() && !(sample.time_s > samples_.back().time_s))) {
    ++rejected_;
    return false;
  }
  samples_.push_back(sample);
  while (samples_.size() > 2 && samples_.front().time_s < sample.time_s - span_s_) samples_.pop_front();
  return true;
}

std::optional<double> WheelSpeedBuffer::speedAt(double time_s, const WheelSpeedLookupOptions& options) const {
  if (samples_.empty()) return std::nullopt;
  const auto later = std::lower_bound(samples_.begin(), samples_.end(), time_s,
                                      [](const WheelSpeedSample& s, double t) { return s.time_s < t; });
  if (later != samples_.end() && later->time_s == time_s) return later->forward_speed_m_per_s;
  if (later != samples_.begin() && later != samples_.end()) {
    const WheelSpeedSample& a = *std::prev(later);
    const WheelSpeedSample& b = *later;
    if (b.time_s - a.time_s <= options.maximum_interpolation_gap_s) {
      const double fraction = (time_s - a.time_s) / (b.time_s - a.time_s);
      return a.forward_speed_m_per_s + fraction * (b.forward_speed_m_per_s - a.forward_speed_m_per_s);
    }
  }
  // The nearest sample on either side.
  const WheelSpeedSample* nearest = nullptr;
  if (later != samples_.end()) nearest = &*later;
  if (later != samples_.begin()) {
    const WheelSpeedSample& before = *std::prev(later);
    if (!nearest || time_s - before.time_s < nearest->time_s - time_s) nearest = &before;
  }
  if (nearest && std::abs(nearest->time_s - time_s) <= options.maximum_nearest_distance_s) {
    return nearest->forward_speed_m_per_s;
  }
  return std::nullopt;
}

}  // namespace rfgo::vehicle
