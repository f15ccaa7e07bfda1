#include "rfgo/ros/fusion/solver_thread.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

namespace rfgo::ros_adapter {

namespace {

double wallNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

SolverThread::SolverThread(const estimator::EstimatorOptions& options, const app::NodeOptions& node_options,
                           EpochCallback on_epoch, ImuRateCallback on_imu_rate, ResetCallback on_reset)
    : options_(options),
      node_options_(node_options),
      on_epoch_(std::move(on_epoch)),
      on_imu_rate_(std::move(on_imu_rate)),
      on_reset_(std::move(on_reset)),
      predictor_(options),
      imu_output_budget_(node_options.imu_output_budget_samples_per_s),
      sequencer_(options),
      thread_([this] { run(); }) {}

SolverThread::~SolverThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool SolverThread::push(Input input, std::size_t* queued, std::size_t capacity, std::size_t* drops) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (*queued >= capacity) {
      ++*drops;
      return false;
    }
    ++*queued;
    if (queued == &queued_imu_) statistics_.imu_queue_high_water = std::max(statistics_.imu_queue_high_water, *queued);
    queue_.push_back(std::move(input));
  }
  wake_.notify_one();
  return true;
}

bool SolverThread::pushWheelSpeed(const vehicle::WheelSpeedSample& sample) {
  return push(sample, &queued_wheel_, static_cast<std::size_t>(node_options_.imu_queue_size), &statistics_.wheel_queue_drops);
}

bool SolverThread::pushImu(const imu::ImuSample& sample, double arrival_wall_s) {
  const bool queued = push(ImuInput{sample, arrival_wall_s}, &queued_imu_,
                           static_cast<std::size_t>(node_options_.imu_queue_size), &statistics_.imu_queue_drops);
  publishImuRate(sample, arrival_wall_s);
  return queued;
}

void SolverThread::publishImuRate(const imu::ImuSample& sample, double arrival_wall_s) {
  const std::optional<estimator::EpochSolution> prediction = predictor_.addSample(sample);
  std::lock_guard<std::mutex> lock(imu_output_mutex_);
  ++samples_since_imu_output_;
  if (!prediction || !prediction->valid || !on_imu_rate_) return;
  if (samples_since_imu_output_ < static_cast<std::size_t>(node_options_.imu_output_decimation)) return;
  // One output integrates one IMU interval: the bucket bounds the outputs (and their CPU) per second.
  if (!imu_output_budget_.spend(wallNow(), 1.0)) {
    ++imu_outputs_thinned_;
    return;
  }
  samples_since_imu_output_ = 0;
  on_imu_rate_(*prediction);
  ++imu_outputs_;
  imu_latency_.add(wallNow() - arrival_wall_s);
}

bool SolverThread::pushEpoch(const gnss::ObservationEpoch& epoch, double arrival_wall_s) {
  return push(EpochInput{epoch, arrival_wall_s}, &queued_epochs_, static_cast<std::size_t>(node_options_.epoch_queue_size),
              &statistics_.epoch_queue_drops);
}

bool SolverThread::pushPositionFix(const estimator::PositionFix& fix, double arrival_wall_s) {
  return push(PositionFixInput{fix, arrival_wall_s}, &queued_epochs_, static_cast<std::size_t>(node_options_.epoch_queue_size),
              &statistics_.epoch_queue_drops);
}

bool SolverThread::pushEphemeris(const gnss::KeplerEphemeris& ephemeris) {
  return push(ephemeris, &queued_navigation_, static_cast<std::size_t>(node_options_.navigation_queue_size),
              &statistics_.navigation_queue_drops);
}

bool SolverThread::pushEphemeris(const gnss::GlonassEphemeris& ephemeris) {
  return push(ephemeris, &queued_navigation_, static_cast<std::size_t>(node_options_.navigation_queue_size),
              &statistics_.navigation_queue_drops);
}

bool SolverThread::pushIonosphere(const gnss::IonosphereCoefficients& coefficients) {
  return push(coefficients, &queued_navigation_, static_cast<std::size_t>(node_options_.navigation_queue_size),
              &statistics_.navigation_queue_drops);
}

void SolverThread::requestReset(const std::string& why) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    reset_requests_.push_back(why);
  }
  wake_.notify_one();
}

SolverStatistics SolverThread::statistics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return statistics_;
}

void SolverThread::run() {
  for (;;) {
    std::deque<Input> batch;
    std::vector<std::string> resets;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      // The timeout lets the sequencer release epochs and gap outputs on wall time when no input comes.
      wake_.wait_for(lock, std::chrono::milliseconds(50),
                     [this] { return stop_ || !queue_.empty() || !reset_requests_.empty(); });
      if (stop_) return;
      batch.swap(queue_);
      queued_imu_ = queued_epochs_ = queued_navigation_ = queued_wheel_ = 0;
      resets.swap(reset_requests_);
    }
    for (const std::string& why : resets) resetNow(why);
    // A failure inside the core (an exception) must not end the node: the sequencer and the estimator
    // start over, the reset is counted and reported like any other (diagnostics, warning).
    // The sequencer's clock while a batch is handled is the arrival time of its newest input, so that inputs
    // queued while the thread was busy (a long solve, a calibration restart) are sequenced as if handled when
    // they came: an epoch whose IMU is further down the batch is not given up as timed out. With no input
    // (the timeout), the wall time: a real silence still releases what waits.
    double clock_s = batch.empty() ? wallNow() : -1e300;
    try {
      for (Input& input : batch) {
        if (auto* imu_input = std::get_if<ImuInput>(&input)) {
          clock_s = std::max(clock_s, imu_input->arrival_wall_s);
          handle(*imu_input);
        } else if (auto* epoch_input = std::get_if<EpochInput>(&input)) {
          clock_s = std::max(clock_s, epoch_input->arrival_wall_s);
          handle(*epoch_input);
        } else if (auto* fix_input = std::get_if<PositionFixInput>(&input)) {
          clock_s = std::max(clock_s, fix_input->arrival_wall_s);
          handle(*fix_input);
        } else if (auto* wheel = std::get_if<vehicle::WheelSpeedSample>(&input)) {
          sequencer_.addWheelSpeed(*wheel);
        } else if (auto* kepler = std::get_if<gnss::KeplerEphemeris>(&input)) {
          sequencer_.addEphemeris(*kepler);
        } else if (auto* glonass = std::get_if<gnss::GlonassEphemeris>(&input)) {
          sequencer_.addEphemeris(*glonass);
        } else if (auto* ionosphere = std::get_if<gnss::IonosphereCoefficients>(&input)) {
          sequencer_.setIonosphere(*ionosphere);
        }
      }
      releaseReady(clock_s > -1e299 ? clock_s : wallNow());
    } catch (const std::exception& error) {
      resetNow(std::string("estimator failure (") + error.what() + "): sequencer and estimator reset");
    }
    updateStatistics();
  }
}

void SolverThread::handle(ImuInput& input) {
  const estimator::ImuVerdict verdict = sequencer_.addImu(input.sample);
  ++imu_verdict_counts_[static_cast<int>(verdict)];
  if (verdict == estimator::ImuVerdict::kResynchronizedBackward) {
    ++resets_;
    arrivals_.clear();
    have_solution_ = keyframe_changed_ = false;
    imu_rate_.reset();
    predictor_.reset();
    if (on_reset_) on_reset_("IMU time jumped back (a looping bag?): sequencer and estimator reset, outputs restart");
  } else if (verdict == estimator::ImuVerdict::kResynchronizedForward) {
    predictor_.reset();  // the predictor held the new stream back as a jump: it starts over on it
  }
  if (!estimator::imuVerdictForwarded(verdict)) return;
  imu_rate_.addSampleTime(input.sample.time_s);
  releaseReady(input.arrival_wall_s);  // an epoch this sample completes is solved at once
}

void SolverThread::handle(EpochInput& input) {
  if (first_epoch_wall_s_ < 0.0) first_epoch_wall_s_ = input.arrival_wall_s;
  if (sequencer_.addEpoch(input.epoch, input.arrival_wall_s)) recordArrival(input.epoch.time, input.arrival_wall_s);
}

void SolverThread::handle(PositionFixInput& input) {
  if (sequencer_.addPositionFix(input.fix, input.arrival_wall_s)) recordArrival(input.fix.time, input.arrival_wall_s);
}

void SolverThread::recordArrival(const gnss::GnssTime& time, double arrival_wall_s) {
  arrivals_.emplace_back(time, arrival_wall_s);
  while (arrivals_.size() > 1000) arrivals_.pop_front();
}

void SolverThread::releaseReady(double clock_s) {
  for (const estimator::EpochSolution& solution : sequencer_.release(clock_s)) {
    double latency_s = std::numeric_limits<double>::quiet_NaN();
    if (!estimator::isPrediction(solution)) {
      last_solution_ = solution;
      last_solution_.residuals.clear();
      have_solution_ = true;
      keyframe_changed_ = true;
      while (!arrivals_.empty() && arrivals_.front().first < solution.time) arrivals_.pop_front();
      if (!arrivals_.empty() && arrivals_.front().first == solution.time) {
        latency_s = wallNow() - arrivals_.front().second;  // the solve done; publishing takes microseconds
        epoch_latency_.add(latency_s);
        arrivals_.pop_front();
      }
    }
    on_epoch_(solution, latency_s);
  }
  handOverSnapshot();
}

void SolverThread::handOverSnapshot() {
  if (!keyframe_changed_) return;
  keyframe_changed_ = false;
  const std::optional<estimator::PredictionSnapshot> snapshot = sequencer_.estimator().predictionSnapshot();
  if (snapshot) {
    predictor_.setSnapshot(*snapshot, sequencer_.nominalInterval());
  } else {
    predictor_.clearSnapshot();  // not tracking (aligning, re-initializing): no IMU-rate output
  }
}

void SolverThread::resetNow(const std::string& why) {
  sequencer_.reset();
  ++resets_;
  arrivals_.clear();
  have_solution_ = keyframe_changed_ = false;
  imu_rate_.reset();
  predictor_.reset();
  if (on_reset_) on_reset_(why);
}

void SolverThread::updateStatistics() {
  using estimator::ImuVerdict;
  std::lock_guard<std::mutex> lock(mutex_);
  SolverStatistics& s = statistics_;
  s.last_solution = last_solution_;
  s.have_solution = have_solution_;
  s.state = sequencer_.estimator().state();
  s.processed_epochs = sequencer_.processedEpochs();
  s.gap_predictions = sequencer_.predictions();
  s.pending_epochs = sequencer_.pendingEpochs();
  s.epochs_misstamped = sequencer_.misstampedEpochs();
  s.epochs_late_or_duplicate = sequencer_.droppedEpochs();
  s.position_fixes_processed = sequencer_.processedPositionFixes();
  s.position_fixes_ignored = sequencer_.ignoredPositionFixes();
  s.wheel_out_of_order = sequencer_.droppedWheelSpeedSamples();
  s.imu_out_of_order = imu_verdict_counts_[static_cast<int>(ImuVerdict::kDroppedOutOfOrder)];
  s.imu_duplicates = imu_verdict_counts_[static_cast<int>(ImuVerdict::kDroppedDuplicate)];
  s.imu_jump_samples_rejected = sequencer_.rejectedImuJumpSamples();
  s.imu_jumps_forward = sequencer_.imuJumpsForward();
  s.imu_jumps_backward = sequencer_.imuJumpsBackward();
  s.imu_rejected_by_estimator = sequencer_.estimator().rejectedImuSamples();
  s.resets = resets_;
  s.imu_rate_hz = imu_rate_.rateHz();
  s.imu_usual_rate_hz = imu_rate_.usualRateHz();
  s.first_epoch_wall_s = first_epoch_wall_s_;
  s.epoch_latency = epoch_latency_.summary();
  std::lock_guard<std::mutex> imu_lock(imu_output_mutex_);
  s.imu_outputs = imu_outputs_;
  s.imu_outputs_thinned = imu_outputs_thinned_;
  s.imu_output_latency = imu_latency_.summary();
}

}  // namespace rfgo::ros_adapter
