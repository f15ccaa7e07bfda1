#include "rfgo/estimator/imu_rate_predictor.h"

#include <cmath>
#include <vector>

namespace rfgo::estimator {
namespace {

constexpr double kHistoryS = 5.0;  ///< samples kept before the newest: covers the solve latency of a snapshot [s]

}  // namespace

ImuRatePredictor::ImuRatePredictor(const EstimatorOptions& options)
    : options_(options), buffer_(options.imu_to_body_rotation) {}

void ImuRatePredictor::setSnapshot(const PredictionSnapshot& snapshot, double nominal_interval_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  snapshot_ = snapshot;
  nominal_interval_s_ = nominal_interval_s;
  const double start_s = snapshot.time.gpsSeconds();
  running_ = imu::Preintegration::create(options_.preintegration, options_.imu_noise,
                                         imu::ImuBias::fromBlock(snapshot.blocks.imu_biases), start_s);
  if (buffer_.empty()) return;
  const std::vector<imu::ImuSample> since_keyframe = buffer_.between(start_s, buffer_.newest().time_s);
  if (since_keyframe.empty() || since_keyframe.front().time_s > start_s) {
    running_.reset();  // the kept history does not reach back to the keyframe (a solver far behind): no output
    return;
  }
  for (const imu::ImuSample& sample : since_keyframe) integrate(sample);
}

void ImuRatePredictor::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  snapshot_.reset();
  running_.reset();
  buffer_.clear();
}

void ImuRatePredictor::clearSnapshot() {
  std::lock_guard<std::mutex> lock(mutex_);
  snapshot_.reset();
  running_.reset();
}

std::size_t ImuRatePredictor::samplesNotKept() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return samples_not_kept_;
}

void ImuRatePredictor::integrate(const imu::ImuSample& body_sample) {
  if (!running_) return;
  running_->addSample(body_sample);
  running_->integrateNewest();
}

std::optional<EpochSolution> ImuRatePredictor::addSample(const imu::ImuSample& stamped_sample) {
  imu::ImuSample sample = stamped_sample;
  sample.time_s += options_.imu_time_offset_s;
  std::lock_guard<std::mutex> lock(mutex_);
  const bool jumped = !buffer_.empty() && sample.time_s - buffer_.newest().time_s > options_.sequencer.imu_jump_threshold_s;
  const std::optional<imu::ImuSample> body = jumped ? std::nullopt : buffer_.add(sample);
  if (!body) {
    ++samples_not_kept_;
    return std::nullopt;
  }
  buffer_.discardBefore(body->time_s - kHistoryS);
  if (!snapshot_ || !running_) return std::nullopt;
  const double span_s = body->time_s - snapshot_->time.gpsSeconds();
  if (!(span_s > 0.0) || span_s > options_.health.maximum_outage_s) return std::nullopt;
  integrate(*body);
  if (!(running_->deltaTime() > 0.0)) return std::nullopt;
  return predictFromSnapshot(*snapshot_, *running_, gnss::GnssTime::fromGpsSeconds(body->time_s), nominal_interval_s_,
                             false);
}

}  // namespace rfgo::estimator
