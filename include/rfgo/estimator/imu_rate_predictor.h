#pragma once
/// @file imu_rate_predictor.h
/// The IMU-rate output of a live system, off the solver's thread. The solver hands over a snapshot of the
/// newest solved keyframe after each solve (setSnapshot()); every IMU sample as it arrives (addSample(), any
/// thread) extends a running preintegration from that keyframe by one interval and gives the state at the
/// sample's time through the one propagator (imu_prediction.h: predictFromSnapshot). The cost per sample is
/// one preintegration interval and a 9x9 covariance propagation, whatever the time since the keyframe, and no
/// sample waits for a solve.
///
/// Samples follow the epoch sequencer's time rule (GNSS time = stamp + imu_time_offset_s) and the estimator's
/// body rotation. A sample not newer than the newest one, or more than sequencer.imu_jump_threshold_s ahead of
/// it, gives no output and is not kept: the sequencer decides about time jumps, and the owner calls reset()
/// when the sequencer re-synchronizes or resets. No output beyond health.maximum_outage_s after the keyframe
/// (the estimator's bridging limit). Thread-safe.

#include <memory>
#include <mutex>
#include <optional>

#include "rfgo/estimator/estimator_options.h"
#include "rfgo/estimator/imu_prediction.h"
#include "rfgo/imu/imu_buffer.h"
#include "rfgo/imu/preintegration.h"

namespace rfgo::estimator {

class ImuRatePredictor {
 public:
  explicit ImuRatePredictor(const EstimatorOptions& options);

  /// The newest solved keyframe and the nominal epoch interval then (for the outage rule) [s]. The buffered
  /// samples after the keyframe are integrated here, so that the next sample's output starts from it.
  void setSnapshot(const PredictionSnapshot& snapshot, double nominal_interval_s);
  /// Forgets the snapshot and the samples (the sequencer was reset or re-synchronized).
  void reset();
  /// Forgets the snapshot only (the estimator stopped tracking): no output until the next one.
  void clearSnapshot();
  /// One IMU sample with its stamp as received, sensor frame. The prediction at its time, or nothing (no
  /// snapshot yet, sample not kept, or beyond the bridging limit).
  std::optional<EpochSolution> addSample(const imu::ImuSample& stamped_sample);

  /// Samples given no output because they were not newer than the newest one or jumped ahead.
  std::size_t samplesNotKept() const;

 private:
  /// Integrates one body-frame sample into the running preintegration (under mutex_).
  void integrate(const imu::ImuSample& body_sample);

  const EstimatorOptions options_;
  mutable std::mutex mutex_;
  imu::ImuBuffer buffer_;            ///< body frame, GNSS time: the samples since the snapshot and a little before
  std::optional<PredictionSnapshot> snapshot_;
  double nominal_interval_s_ = 0.0;
  std::unique_ptr<imu::Preintegration> running_;   ///< from the snapshot's time to the newest sample
  std::size_t samples_not_kept_ = 0;
};

}  // namespace rfgo::estimator
