#pragma once
/// @file latency_statistics.h
/// Median and 99th percentile of the last latencies measured by rfgo_node (a bounded window).

#include <cstddef>
#include <deque>

namespace rfgo::ros_adapter {

struct LatencySummary {
  std::size_t count = 0;   ///< latencies measured since start (not only the window)
  double last_s = 0.0, median_s = 0.0, p99_s = 0.0, maximum_s = 0.0;  ///< over the window [s]
};

class LatencyWindow {
 public:
  explicit LatencyWindow(std::size_t capacity = 2000) : capacity_(capacity) {}
  void add(double latency_s);
  LatencySummary summary() const;

 private:
  std::size_t capacity_;
  std::size_t count_ = 0;
  std::deque<double> window_s_;
};

}  // namespace rfgo::ros_adapter
