#include "rfgo/estimator/epoch_sequencer.h"

#include <algorithm>
#include <cmath>

#include "upper_median.h"

namespace rfgo::estimator {

namespace {
constexpr std::size_t kSpacingHistory = 20;   ///< spacings kept for the learned nominal interval
constexpr std::size_t kMinimumSpacings = 3;   ///< spacings needed before gaps are filled
}  // namespace

const char* imuVerdictName(ImuVerdict verdict) {
  switch (verdict) {
    case ImuVerdict::kAccepted: return "accepted";
    case ImuVerdict::kDroppedOutOfOrder: return "out of order (not after the previous sample)";
    case ImuVerdict::kDroppedDuplicate: return "duplicate stamp";
    case ImuVerdict::kHeldAsJump: return "time jump, held until confirmed";
    case ImuVerdict::kRejectedJump: return "isolated time jump rejected";
    case ImuVerdict::kResynchronizedForward: return "time jumped forward: IMU stream re-synchronized";
    case ImuVerdict::kResynchronizedBackward: return "time jumped backward: sequencer and estimator reset";
  }
  return "?";
}

bool imuVerdictForwarded(ImuVerdict verdict) {
  return verdict == ImuVerdict::kAccepted || verdict == ImuVerdict::kRejectedJump ||
         verdict == ImuVerdict::kResynchronizedForward || verdict == ImuVerdict::kResynchronizedBackward;
}

EpochSequencer::EpochSequencer(const EstimatorOptions& estimator_options)
    : estimator_options_(estimator_options),
      options_(estimator_options.sequencer),
      configured_imu_time_offset_s_(estimator_options.imu_time_offset_s),
      gnss_time_offset_s_(estimator_options.gnss_time_offset_s),
      wheel_speed_time_offset_s_(estimator_options.vehicle.wheel_speed.time_offset_s),
      estimator_(std::make_unique<SlidingWindowEstimator>(estimator_options)),
      calibration_(estimator_options) {}

double EpochSequencer::nominalInterval() const {
  if (options_.nominal_epoch_interval_s > 0.0) return options_.nominal_epoch_interval_s;
  if (recent_spacings_s_.size() < kMinimumSpacings) return 0.0;
  return internal::upperMedian(std::vector<double>(recent_spacings_s_.begin(), recent_spacings_s_.end()));
}

void EpochSequencer::addNavigation(const gnss::NavigationData& navigation) {
  navigation_.push_back(navigation);
  estimator_->addNavigation(navigation);
}

void EpochSequencer::addEphemeris(const gnss::KeplerEphemeris& ephemeris) {
  kepler_[{static_cast<int>(ephemeris.satellite.constellation), ephemeris.satellite.prn, ephemeris.toe.gpsSeconds()}] =
      ephemeris;
  estimator_->addEphemeris(ephemeris);
}

void EpochSequencer::addEphemeris(const gnss::GlonassEphemeris& ephemeris) {
  glonass_[{static_cast<int>(ephemeris.satellite.constellation), ephemeris.satellite.prn,
            ephemeris.reference_time.gpsSeconds()}] = ephemeris;
  estimator_->addEphemeris(ephemeris);
}

void EpochSequencer::setIonosphere(const gnss::IonosphereCoefficients& coefficients) {
  have_ionosphere_ = true;
  ionosphere_ = coefficients;
  estimator_->setIonosphere(coefficients);
}

void EpochSequencer::rebuildEstimator() {
  estimator_ = std::make_unique<SlidingWindowEstimator>(estimator_options_);
  for (const gnss::NavigationData& navigation : navigation_) estimator_->addNavigation(navigation);
  for (const auto& [key, ephemeris] : kepler_) estimator_->addEphemeris(ephemeris);
  for (const auto& [key, ephemeris] : glonass_) estimator_->addEphemeris(ephemeris);
  if (have_ionosphere_) estimator_->setIonosphere(ionosphere_);
}

void EpochSequencer::reset() {
  rebuildEstimator();
  held_imu_.clear();
  jumped_imu_.clear();
  newest_forwarded_imu_s_ = -1e300;
  pending_.clear();
  have_output_ = have_processed_ = false;
  recent_spacings_s_.clear();
  gap_wait_running_ = false;
  have_raw_epoch_ = false;
  forwarded_history_.clear();
  processed_history_.clear();
  wheel_speed_history_.clear();
}

ImuVerdict EpochSequencer::addImu(const imu::ImuSample& sample) {
  calibration_.addImu(sample);
  imu::ImuSample shifted = sample;
  shifted.time_s += estimator_options_.imu_time_offset_s;
  ++imu_samples_since_epoch_;
  const double newest_s = newestImuTime();
  const bool have_stream = newest_s > -1e299;
  if (!have_stream || std::abs(shifted.time_s - newest_s) <= options_.imu_jump_threshold_s) {
    if (jumped_imu_.empty()) return addInOrder(shifted);
    // Back on the old stream: the held samples were an isolated jump.
    rejected_imu_jump_samples_ += jumped_imu_.size();
    jumped_imu_.clear();
    const ImuVerdict verdict = addInOrder(shifted);
    return verdict == ImuVerdict::kAccepted ? ImuVerdict::kRejectedJump : verdict;
  }
  // A jump: does it continue the samples already held as a jump?
  const bool continues = !jumped_imu_.empty() && shifted.time_s > jumped_imu_.back().time_s &&
                         shifted.time_s - jumped_imu_.back().time_s <= options_.imu_jump_threshold_s;
  if (!continues) {
    rejected_imu_jump_samples_ += jumped_imu_.size();
    jumped_imu_.clear();
  }
  jumped_imu_.push_back(shifted);
  if (static_cast<int>(jumped_imu_.size()) < options_.imu_resync_samples) return ImuVerdict::kHeldAsJump;
  // Confirmed: re-synchronize on the new time.
  const std::vector<imu::ImuSample> confirmed = std::move(jumped_imu_);
  jumped_imu_.clear();
  const bool backward = confirmed.front().time_s < newest_s;
  if (backward) {
    ++imu_jumps_backward_;
    reset();
  } else {
    ++imu_jumps_forward_;
    forwardImu(1e300);
  }
  for (const imu::ImuSample& held : confirmed) addInOrder(held);
  return backward ? ImuVerdict::kResynchronizedBackward : ImuVerdict::kResynchronizedForward;
}

ImuVerdict EpochSequencer::addInOrder(const imu::ImuSample& shifted) {
  if (shifted.time_s <= newest_forwarded_imu_s_) {
    ++dropped_imu_samples_;
    return shifted.time_s == newest_forwarded_imu_s_ ? ImuVerdict::kDroppedDuplicate : ImuVerdict::kDroppedOutOfOrder;
  }
  const auto later = std::upper_bound(held_imu_.begin(), held_imu_.end(), shifted.time_s,
                                      [](double t, const imu::ImuSample& held) { return t < held.time_s; });
  if (later != held_imu_.begin() && std::prev(later)->time_s == shifted.time_s) {
    ++dropped_imu_samples_;
    return ImuVerdict::kDroppedDuplicate;
  }
  held_imu_.insert(later, shifted);
  forwardImu(held_imu_.back().time_s - options_.imu_reorder_window_s);
  return ImuVerdict::kAccepted;
}

void EpochSequencer::forwardImu(double up_to_s) {
  while (!held_imu_.empty() && held_imu_.front().time_s <= up_to_s) {
    newest_forwarded_imu_s_ = held_imu_.front().time_s;
    estimator_->addImuSample(held_imu_.front());
    keepForwarded(held_imu_.front());
    held_imu_.pop_front();
  }
}

bool EpochSequencer::addEpoch(const gnss::ObservationEpoch& stamped_epoch, double now_s) {
  PendingEpoch pending{stamped_epoch, now_s, std::nullopt, false, std::nullopt};
  pending.epoch.time += gnss_time_offset_s_;
  // Raw epochs win: fixes near this epoch leave the queue.
  if (!have_raw_epoch_ || pending.epoch.time > newest_raw_epoch_time_) newest_raw_epoch_time_ = pending.epoch.time;
  have_raw_epoch_ = true;
  const auto before = pending_.size();
  pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                [this](const PendingEpoch& p) { return p.position_fix && rawEpochNear(p.epoch.time); }),
                 pending_.end());
  ignored_position_fixes_ += before - pending_.size();
  return enqueue(std::move(pending));
}

bool EpochSequencer::addPositionFix(const PositionFix& stamped_fix, double now_s) {
  PendingEpoch pending{gnss::ObservationEpoch(), now_s, stamped_fix, false, std::nullopt};
  pending.position_fix->time += gnss_time_offset_s_;
  pending.epoch.time = pending.position_fix->time;
  if (!estimator_options_.position_fix.enabled || rawEpochNear(pending.epoch.time)) {
    ++ignored_position_fixes_;
    return false;
  }
  return enqueue(std::move(pending));
}

bool EpochSequencer::rawEpochNear(const gnss::GnssTime& time) const {
  return have_raw_epoch_ &&
         std::abs(time - newest_raw_epoch_time_) <= estimator_options_.position_fix.raw_epoch_precedence_s;
}

bool EpochSequencer::enqueue(PendingEpoch pending) {
  const gnss::GnssTime time = pending.epoch.time;
  // Only while the IMU is live (samples since the epoch before the previous one): a replay whose IMU log
  // ended early still gets its epochs.
  const bool imu_live = imu_samples_since_epoch_ + imu_samples_previous_interval_ > 0;
  imu_samples_previous_interval_ = imu_samples_since_epoch_;
  imu_samples_since_epoch_ = 0;
  const double newest_imu_s = newestImuTime();
  if (imu_live && newest_imu_s > -1e299 && std::abs(time.gpsSeconds() - newest_imu_s) > options_.maximum_epoch_imu_mismatch_s) {
    ++misstamped_epochs_;
    ++dropped_epochs_;
    return false;
  }
  // Not newer than the last processed epoch, or than a keyframe placed at a missing epoch (processMissingEpoch).
  const std::optional<PredictionSnapshot> newest_keyframe = estimator_->predictionSnapshot();
  if ((have_processed_ && time <= last_processed_time_) || (newest_keyframe && time <= newest_keyframe->time)) {
    ++dropped_epochs_;
    return false;
  }
  const auto later = std::upper_bound(pending_.begin(), pending_.end(), time,
                                      [](const gnss::GnssTime& t, const PendingEpoch& p) { return t < p.epoch.time; });
  if (later != pending_.begin() && std::prev(later)->epoch.time == time) {
    ++dropped_epochs_;
    return false;
  }
  pending_.insert(later, std::move(pending));
  return true;
}

std::vector<EpochSolution> EpochSequencer::release(double now_s) {
  std::vector<EpochSolution> outputs;
  run(now_s, false, &outputs);
  return outputs;
}

std::vector<EpochSolution> EpochSequencer::flush() {
  forwardImu(1e300);
  std::vector<EpochSolution> outputs;
  run(0.0, true, &outputs);
  return outputs;
}

double EpochSequencer::imuWait() const {
  // An acquired offset below the configured one puts the IMU that covers an epoch that much later on the
  // caller's clock than imu_wait_s was set for.
  return options_.imu_wait_s + std::max(0.0, configured_imu_time_offset_s_ - estimator_options_.imu_time_offset_s);
}

void EpochSequencer::run(double now_s, bool flushing, std::vector<EpochSolution>* outputs) {
  for (PendingEpoch& pending : pending_) {
    if (!pending.wait_from_next_release_s) continue;
    pending.arrived_s = now_s + *pending.wait_from_next_release_s;
    pending.wait_from_next_release_s.reset();
  }
  for (;;) {
    const double interval_s = options_.fill_gnss_gaps && have_output_ ? nominalInterval() : 0.0;
    const gnss::GnssTime grid_time = last_output_time_ + interval_s;
    // Bridging ends where the estimator's own limit on IMU-only propagation does.
    const bool on_grid = interval_s > 0.0 && have_processed_ &&
                         grid_time - last_processed_time_ <= estimator_->options().health.maximum_outage_s;
    if (!pending_.empty()) {
      const PendingEpoch& next = pending_.front();
      const bool releasable = flushing || imuReached(next.epoch.time.gpsSeconds() + options_.imu_lead_s) ||
                              now_s - next.arrived_s > imuWait();
      if (on_grid && next.epoch.time - grid_time > 0.5 * interval_s) {
        // No epoch near the grid point: an IMU-only output there, as soon as the IMU reaches it.
        if (!releasable && !imuReached(grid_time.gpsSeconds() + options_.imu_lead_s)) return;
        predictAt(grid_time, outputs);
        continue;
      }
      if (!releasable) return;
      restarted_ = false;
      process(outputs);
      // A restart took time this call's clock reading does not know: the next call goes on with a fresh one.
      if (restarted_ && !flushing) return;
      continue;
    }
    // Nothing pending: a grid point is a gap once the IMU is half an interval past it and no epoch has come
    // for imu_wait_s more on the caller's clock (a live GNSS outage).
    if (flushing || !on_grid) return;
    if (!imuReached(grid_time.gpsSeconds() + 0.5 * interval_s)) {
      gap_wait_running_ = false;
      return;
    }
    if (!gap_wait_running_ || gap_wait_grid_ != grid_time) {
      gap_wait_running_ = true;
      gap_wait_grid_ = grid_time;
      gap_wait_start_s_ = now_s;
    }
    if (!(now_s - gap_wait_start_s_ > imuWait())) return;
    predictAt(grid_time, outputs);
  }
}

void EpochSequencer::process(std::vector<EpochSolution>* outputs) {
  PendingEpoch input = std::move(pending_.front());
  pending_.pop_front();
  if (input.replayed) {  // for a restarted estimator, after its IMU came: the output was given before
    processInput(input);
    keepProcessed(input);
    return;
  }
  const gnss::GnssTime time = input.epoch.time;
  if (have_processed_) {
    recent_spacings_s_.push_back(time - last_processed_time_);
    if (recent_spacings_s_.size() > kSpacingHistory) recent_spacings_s_.pop_front();
  }
  if (!input.position_fix) calibration_.addEpoch(input.epoch, estimator_->ephemerides());
  outputs->push_back(processInput(input));
  keepProcessed(input);
  if (input.position_fix) {
    ++processed_position_fixes_;
  } else if (const std::optional<CalibrationChange> change = calibration_.evaluate()) {
    applyCalibration(*change, &outputs->back());
  }
  calibration_.annotate(&outputs->back());
  ++processed_epochs_;
  have_processed_ = true;
  last_processed_time_ = time;
  if (!have_output_ || time > last_output_time_) last_output_time_ = time;
  have_output_ = true;
}

EpochSolution EpochSequencer::processInput(const PendingEpoch& input) {
  estimator_->setImuTimeOffsetUncertainty(calibration_.offsetUncertainty());
  return input.position_fix ? estimator_->processPositionFix(*input.position_fix) : estimator_->processEpoch(input.epoch);
}

bool EpochSequencer::addWheelSpeed(const vehicle::WheelSpeedSample& sample) {
  vehicle::WheelSpeedSample shifted = sample;
  shifted.time_s += wheel_speed_time_offset_s_;
  const bool accepted = estimator_->addWheelSpeedSample(shifted);
  if (accepted) {
    keepWheelSpeed(shifted);
  } else {
    ++dropped_wheel_speed_samples_;
  }
  return accepted;
}

void EpochSequencer::predictAt(const gnss::GnssTime& time, std::vector<EpochSolution>* outputs) {
  // A gap: the epoch at `time` is missing (a keyframe there with the vehicle constraints, else a prediction).
  outputs->push_back(estimator_->processMissingEpoch(time, nominalInterval()));
  calibration_.annotate(&outputs->back());
  ++predictions_;
  last_output_time_ = time;
}

}  // namespace rfgo::estimator
