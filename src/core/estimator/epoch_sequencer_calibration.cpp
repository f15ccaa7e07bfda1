// EpochSequencer: applying the start-up calibration's changes (startup_calibration.h).
#include "rfgo/estimator/epoch_sequencer.h"

#include <algorithm>

namespace rfgo::estimator {

namespace {
/// Forwarded IMU kept for a restart: the alignment's accelerometer window, the largest offset correction and a
/// second of margin [s].
double historyLength(const EstimatorOptions& options) {
  return options.initialization.accelerometer_averaging_s + options.time_offset_acquisition.search_range_s + 1.0;
}
}  // namespace

void EpochSequencer::keepForwarded(const imu::ImuSample& shifted) {
  if (!calibration_.recording()) {
    forwarded_history_.clear();
    return;
  }
  forwarded_history_.push_back(shifted);
  const double keep_s = historyLength(estimator_options_);
  while (!forwarded_history_.empty() && forwarded_history_.front().time_s < shifted.time_s - keep_s) {
    forwarded_history_.pop_front();
  }
}

void EpochSequencer::applyCalibration(const CalibrationChange& change) {
  const double shift_s = change.imu_time_offset_s - imu_time_offset_s_;
  imu_time_offset_s_ = change.imu_time_offset_s;
  estimator_options_.imu_time_offset_s = change.imu_time_offset_s;
  estimator_options_.imu_to_body_rotation = change.imu_to_body_rotation;
  rebuildEstimator();
  for (imu::ImuSample& sample : held_imu_) sample.time_s += shift_s;
  for (imu::ImuSample& sample : jumped_imu_) sample.time_s += shift_s;
  newest_forwarded_imu_s_ = -1e300;
  for (imu::ImuSample sample : forwarded_history_) {
    sample.time_s += shift_s;
    newest_forwarded_imu_s_ = sample.time_s;
    estimator_->addImuSample(sample);
  }
  forwarded_history_.clear();
}

}  // namespace rfgo::estimator
