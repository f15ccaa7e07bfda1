// EpochSequencer: applying the start-up calibration's changes (startup_calibration.h): the estimator is rebuilt
// with the change and given the kept inputs again, re-stamped.
#include "rfgo/estimator/epoch_sequencer.h"

#include <algorithm>
#include <deque>
#include <iterator>

namespace rfgo::estimator {

namespace {
/// Forwarded IMU kept before the oldest kept input: the alignment's accelerometer window, the largest offset
/// correction and a second of margin [s].
double imuLeadIn(const EstimatorOptions& options) {
  return options.initialization.accelerometer_averaging_s + options.time_offset_acquisition.search_range_s + 1.0;
}
/// While `recording`: appends `sample` to `history` and drops what is more than keep_s older than it (the
/// samples carry time_s); else empties it.
template <typename Sample>
void keepRecent(bool recording, double keep_s, const Sample& sample, std::deque<Sample>* history) {
  if (!recording) {
    history->clear();
    return;
  }
  history->push_back(sample);
  while (!history->empty() && history->front().time_s < sample.time_s - keep_s) history->pop_front();
}
}  // namespace

void EpochSequencer::keepForwarded(const imu::ImuSample& shifted) {
  keepRecent(calibration_.recording(),
             estimator_options_.time_offset_acquisition.restart_replay_s + imuLeadIn(estimator_options_), shifted,
             &forwarded_history_);
}

void EpochSequencer::keepProcessed(const PendingEpoch& input) {
  const double keep_s = estimator_options_.time_offset_acquisition.restart_replay_s;
  if (!calibration_.recording() || keep_s <= 0.0) {
    processed_history_.clear();
    return;
  }
  processed_history_.push_back(input);
  processed_history_.back().replayed = false;
  while (!processed_history_.empty() && input.epoch.time - processed_history_.front().epoch.time > keep_s) {
    processed_history_.pop_front();
  }
}

void EpochSequencer::keepWheelSpeed(const vehicle::WheelSpeedSample& shifted) {
  keepRecent(calibration_.recording(),
             estimator_options_.time_offset_acquisition.restart_replay_s + imuLeadIn(estimator_options_), shifted,
             &wheel_speed_history_);
}

void EpochSequencer::applyCalibration(const CalibrationChange& change, EpochSolution* latest) {
  const double shift_s = change.imu_time_offset_s - estimator_options_.imu_time_offset_s;
  estimator_options_.imu_time_offset_s = change.imu_time_offset_s;
  estimator_options_.imu_to_body_rotation = change.imu_to_body_rotation;
  rebuildEstimator();
  restarted_ = true;
  // The wheel speed is on its own clock (vehicle.wheel_speed.time_offset_s): given again unchanged.
  for (const vehicle::WheelSpeedSample& sample : wheel_speed_history_) estimator_->addWheelSpeedSample(sample);
  for (imu::ImuSample& sample : held_imu_) sample.time_s += shift_s;
  for (imu::ImuSample& sample : jumped_imu_) sample.time_s += shift_s;
  std::deque<imu::ImuSample> imu = std::move(forwarded_history_);
  std::deque<PendingEpoch> inputs = std::move(processed_history_);
  forwarded_history_.clear();
  processed_history_.clear();
  for (imu::ImuSample& sample : imu) sample.time_s += shift_s;
  newest_forwarded_imu_s_ = -1e300;
  auto next_imu = imu.begin();
  auto forward_to = [&](double up_to_s) {
    for (; next_imu != imu.end() && next_imu->time_s <= up_to_s; ++next_imu) {
      newest_forwarded_imu_s_ = next_imu->time_s;
      estimator_->addImuSample(*next_imu);
      keepForwarded(*next_imu);
    }
  };
  for (auto input = inputs.begin(); input != inputs.end(); ++input) {
    const double release_s = input->epoch.time.gpsSeconds() + options_.imu_lead_s;
    if (imu.empty() || imu.back().time_s < release_s) {
      // The re-stamped IMU does not reach it yet: it and the later ones wait for the IMU in the queue, from
      // the next release() (after this restart, on the caller's clock) plus the time the IMU has to make up,
      // not from their first arrival.
      for (auto waiting = inputs.rbegin(); waiting.base() != input; ++waiting) {
        waiting->replayed = true;
        waiting->wait_from_next_release_s = std::max(0.0, -shift_s);
        pending_.push_front(std::move(*waiting));
      }
      break;
    }
    forward_to(release_s);
    EpochSolution solution = processInput(*input);
    keepProcessed(*input);
    if (std::next(input) == inputs.end() && latest) *latest = std::move(solution);
  }
  forward_to(1e300);
}

}  // namespace rfgo::estimator
