#pragma once
/// @file imu_buffer.h
/// The recent IMU history in the body frame, shared by every estimator (the sliding window, the TC EKF, the
/// batch graph) and by the IMU-rate predictor: rotation from the sensor axes to the body frame, rejection of
/// samples not newer than the newest one, trimming, the samples that span an interval, and the angular rate
/// at a time.

#include <Eigen/Core>

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include "rfgo/imu/imu_sample.h"

namespace rfgo::imu {

class ImuBuffer {
 public:
  /// `sensor_to_body`: f_body = R * f_sensor, w_body = R * w_sensor (EstimatorOptions::imu_to_body_rotation).
  explicit ImuBuffer(const Eigen::Matrix3d& sensor_to_body = Eigen::Matrix3d::Identity());

  /// Adds one sensor-frame sample (GNSS time). Returns its body-frame version, or nothing when the sample is
  /// not newer than the newest one (rejected and counted: rejectedSamples()).
  std::optional<ImuSample> add(const ImuSample& sensor_sample);
  /// Drops the oldest samples while the second oldest is before `keep_after_s` (two are always kept, so that
  /// the sample just before keep_after_s stays to interpolate it) [s].
  void discardBefore(double keep_after_s);
  void clear() { samples_.clear(); }

  /// The samples that span [start_s, end_s]: every sample inside it, plus the last one before start_s (when
  /// the first one inside is not at start_s) and the first one after end_s (when the last one inside is not at
  /// end_s), i.e. what imu::preintegrateBuffer() needs to interpolate both ends.
  std::vector<ImuSample> between(double start_s, double end_s) const;

  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  const ImuSample& newest() const { return samples_.back(); }
  std::size_t rejectedSamples() const { return rejected_samples_; }

 private:
  Eigen::Matrix3d sensor_to_body_;
  std::deque<ImuSample> samples_;  ///< body frame, strictly increasing times
  std::size_t rejected_samples_ = 0;
};

/// The body angular rate at `time_s`, interpolated linearly between the two samples around it; the last
/// sample's rate after the last sample, zero without samples [rad/s]. `samples` in time order.
Eigen::Vector3d angularRateAt(const std::vector<ImuSample>& samples, double time_s);

/// The largest spacing of consecutive samples (0 with one sample), or `end_s - start_s` without samples [s].
double largestSampleGap(const std::vector<ImuSample>& samples, double start_s, double end_s);

/// Whether `samples` (between(start_s, end_s)) bridge the interval: at least two, the first within
/// `maximum_gap_s` after the start, the last within `maximum_lag_s` before the end (a stream that stopped is not
/// a gap to bridge by holding its last sample), no spacing beyond `maximum_gap_s`. The largest spacing in
/// `largest_gap_s` when given [s].
bool samplesBridgeInterval(const std::vector<ImuSample>& samples, double start_s, double end_s, double maximum_gap_s,
                           double maximum_lag_s, double* largest_gap_s = nullptr);

}  // namespace rfgo::imu
