#pragma once
/// Test helper: an epoch sequencer fed in the order a live node gets its inputs, for comparing rfgo_node's path
/// with the offline replay's without ROS.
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

}  // namespace rfgo::test
