#include "rfgo/ros/fusion/latency_statistics.h"

#include <algorithm>
#include <vector>

namespace rfgo::ros_adapter {

void LatencyWindow::add(double latency_s) {
  ++count_;
  window_s_.push_back(latency_s);
  if (window_s_.size() > capacity_) window_s_.pop_front();
}

LatencySummary LatencyWindow::summary() const {
  LatencySummary summary;
  summary.count = count_;
  if (window_s_.empty()) return summary;
  std::vector<double> sorted(window_s_.begin(), window_s_.end());
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double quantile) {
    return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(quantile * static_cast<double>(sorted.size())))];
  };
  summary.last_s = window_s_.back();
  summary.median_s = at(0.5);
  summary.p99_s = at(0.99);
  summary.maximum_s = sorted.back();
  return summary;
}

}  // namespace rfgo::ros_adapter
