#pragma once
/// Test helper: an epoch sequencer fed in the order a live node gets its inputs, for comparing rfgo_node's path
/// with the offline replay's without ROS.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "rfgo/app/offline_replay.h"
#include "rfgo/estimator/epoch_sequencer.h"

namespace rfgo::test {

/// The IMU sample stamped s arrives at wall time s + imu_arrival_offset_s, each epoch 20 ms after its GNSS time;
/// release() after every arrival with the wall time as the clock (as rfgo_node's solver thread does), then
/// flush(). No wall-time budget on the solver (the offline replay's options).
inline std::vector<estimator::EpochSolution> liveArrivalOrderRun(const std::vector<gnss::ObservationEpoch>& epochs,
                                                                 const gnss::NavigationData& navigation,
                                                                 const std::vector<imu::ImuSample>& imu,
                                                                 double imu_arrival_offset_s,
                                                                 const estimator::EstimatorOptions& options) {
  estimator::EpochSequencer sequencer(app::replayEstimatorOptions(options));
  sequencer.addNavigation(navigation);
  std::vector<estimator::EpochSolution> outputs;
  const auto collect = [&outputs](std::vector<estimator::EpochSolution> released) {
    for (estimator::EpochSolution& solution : released) outputs.push_back(std::move(solution));
  };
  std::size_t next_imu = 0;
  const auto feedImuUpTo = [&](double wall_s) {
    for (; next_imu < imu.size() && imu[next_imu].time_s + imu_arrival_offset_s <= wall_s; ++next_imu) {
      sequencer.addImu(imu[next_imu]);
      collect(sequencer.release(imu[next_imu].time_s + imu_arrival_offset_s));
    }
  };
  for (const gnss::ObservationEpoch& epoch : epochs) {
    const double arrival_s = epoch.time.gpsSeconds() + 0.02;
    feedImuUpTo(arrival_s);
    sequencer.addEpoch(epoch, arrival_s);
    collect(sequencer.release(arrival_s));
  }
  if (!epochs.empty()) feedImuUpTo(epochs.back().time.gpsSeconds() + 2.0);
  collect(sequencer.flush());
  return outputs;
}

/// The live outputs against the offline ones of the same epochs (valid ones, matched by time).
struct LiveAgainstOffline {
  std::size_t matched = 0, offline_valid = 0;
  double largest_difference_m = 0.0;
  double first_difference_time_s = std::nan("");  ///< GNSS seconds of the first difference above 1 mm
};
inline LiveAgainstOffline compareLiveToOffline(const std::vector<estimator::EpochSolution>& live,
                                               const std::vector<estimator::EpochSolution>& offline) {
  std::map<double, Eigen::Vector3d> offline_by_time;
  for (const estimator::EpochSolution& solution : offline) {
    if (solution.valid) offline_by_time[solution.time.gpsSeconds()] = solution.position_ecef_m;
  }
  LiveAgainstOffline result;
  result.offline_valid = offline_by_time.size();
  for (const estimator::EpochSolution& solution : live) {
    const auto found = offline_by_time.find(solution.time.gpsSeconds());
    if (!solution.valid || found == offline_by_time.end()) continue;
    ++result.matched;
    const double difference_m = (solution.position_ecef_m - found->second).norm();
    if (difference_m > 1e-3 && std::isnan(result.first_difference_time_s)) {
      result.first_difference_time_s = solution.time.gpsSeconds();
    }
    result.largest_difference_m = std::max(result.largest_difference_m, difference_m);
  }
  return result;
}

}  // namespace rfgo::test
