#pragma once
/// @file solver_thread.h
/// rfgo_node's solver thread around the one core scheduler (estimator::EpochSequencer, the same as the
/// offline replay's). The ROS callbacks only convert, validate and push into bounded queues here; this
/// thread feeds the sequencer in arrival order, runs the solves and hands the epoch-rate outputs to their
/// callback (on this thread). Every drop is counted (statistics()); the latency from an epoch's arrival at
/// the node to its output is measured.
///
/// The IMU-rate output does not wait for a solve: pushImu() also gives the sample to the core's
/// estimator::ImuRatePredictor, which propagates a snapshot of the newest solved keyframe (handed over by
/// this thread after each solve) and calls the IMU-rate callback on the pushing thread. Its CPU is bounded
/// by a token bucket (node.imu_output_budget_samples_per_s) and it is decimated by node.imu_output_decimation.

#include <array>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "rfgo/app/node_options.h"
#include "rfgo/common/token_bucket.h"
#include "rfgo/estimator/epoch_sequencer.h"
#include "rfgo/estimator/imu_rate_predictor.h"
#include "rfgo/imu/imu_rate_monitor.h"
#include "rfgo/ros/fusion/latency_statistics.h"

namespace rfgo::ros_adapter {

/// A snapshot of the solver thread's counters for diagnostics (copied under a lock).
struct SolverStatistics {
  estimator::EpochSolution last_solution;  ///< the newest processed epoch (not a prediction); no residuals
  bool have_solution = false;
  estimator::EstimatorState state = estimator::EstimatorState::kWaitingForEphemeris;
  std::size_t processed_epochs = 0, gap_predictions = 0, pending_epochs = 0;
  std::size_t epochs_late_or_duplicate = 0, epochs_misstamped = 0;
  /// Position fixes (NavSatFix): fused, and ignored because raw epochs came (or position_fix.enabled is false).
  std::size_t position_fixes_processed = 0, position_fixes_ignored = 0;
  std::size_t imu_out_of_order = 0, imu_duplicates = 0, imu_jump_samples_rejected = 0;
  std::size_t imu_jumps_forward = 0, imu_jumps_backward = 0, imu_rejected_by_estimator = 0;
  std::size_t imu_queue_drops = 0, epoch_queue_drops = 0, navigation_queue_drops = 0;
  /// Wheel speed: samples dropped for a full queue (they share node.imu_queue_size) and by the sequencer (not
  /// after the previous one).
  std::size_t wheel_queue_drops = 0, wheel_out_of_order = 0;
  std::size_t imu_queue_high_water = 0;
  std::size_t imu_outputs = 0, imu_outputs_thinned = 0, resets = 0;
  double imu_rate_hz = 0.0;                ///< measured from the stamps (last ~50 samples)
  double imu_usual_rate_hz = 0.0;          ///< the same with a 60 s time constant
  double first_epoch_wall_s = -1.0;        ///< wall time of the first epoch's arrival; < 0 before
  LatencySummary epoch_latency;            ///< epoch arrival -> its output [s]
  LatencySummary imu_output_latency;       ///< IMU sample arrival -> its odometry/imu [s]
  std::uint64_t imuDropsTotal() const {
    return imu_queue_drops + imu_out_of_order + imu_duplicates + imu_jump_samples_rejected;
  }
  std::uint64_t epochDropsTotal() const { return epoch_queue_drops + epochs_late_or_duplicate; }
};

class SolverThread {
 public:
  /// An epoch-rate output (processed epoch or IMU-only gap output); latency_s is NaN for gap outputs.
  using EpochCallback = std::function<void(const estimator::EpochSolution&, double latency_s)>;
  /// An IMU-rate output; called on the thread that pushed the IMU sample.
  using ImuRateCallback = std::function<void(const estimator::EpochSolution&)>;
  /// The sequencer was reset (service call or time jumped back); `why` for the log.
  using ResetCallback = std::function<void(const std::string& why)>;

  /// `node_options`: the queue sizes and the IMU-rate output's decimation and budget (the `node` section).
  SolverThread(const estimator::EstimatorOptions& options, const app::NodeOptions& node_options, EpochCallback on_epoch,
               ImuRateCallback on_imu_rate, ResetCallback on_reset);
  ~SolverThread();
  SolverThread(const SolverThread&) = delete;
  SolverThread& operator=(const SolverThread&) = delete;

  /// Queue one input (any thread); false when its queue is full: dropped and counted. An IMU sample also
  /// gives its IMU-rate output (when there is one) before pushImu() returns.
  bool pushImu(const imu::ImuSample& sample, double arrival_wall_s);
  bool pushEpoch(const gnss::ObservationEpoch& epoch, double arrival_wall_s);
  /// A position fix (NavSatFix); shares the epoch queue (node.epoch_queue_size).
  bool pushPositionFix(const estimator::PositionFix& fix, double arrival_wall_s);
  /// A wheel-speed sample (its GNSS time as stamped); its own queue of node.imu_queue_size.
  bool pushWheelSpeed(const vehicle::WheelSpeedSample& sample);
  bool pushEphemeris(const gnss::KeplerEphemeris& ephemeris);
  bool pushEphemeris(const gnss::GlonassEphemeris& ephemeris);
  bool pushIonosphere(const gnss::IonosphereCoefficients& coefficients);
  /// Reset the sequencer and estimator at the next turn of the thread (navigation data kept).
  void requestReset(const std::string& why);

  SolverStatistics statistics() const;

 private:
  struct ImuInput { imu::ImuSample sample; double arrival_wall_s; };
  struct EpochInput { gnss::ObservationEpoch epoch; double arrival_wall_s; };
  struct PositionFixInput { estimator::PositionFix fix; double arrival_wall_s; };
  using Input = std::variant<ImuInput, EpochInput, PositionFixInput, vehicle::WheelSpeedSample, gnss::KeplerEphemeris,
                             gnss::GlonassEphemeris, gnss::IonosphereCoefficients>;
  bool push(Input input, std::size_t* queued, std::size_t capacity, std::size_t* drops);
  void run();
  void handle(ImuInput& input);
  void handle(EpochInput& input);
  void handle(PositionFixInput& input);
  /// An accepted epoch or fix: its arrival for the latency figure.
  void recordArrival(const gnss::GnssTime& time, double arrival_wall_s);
  /// Releases what the sequencer has ready at `clock_s` (arrival time of the newest input handled, or wall time).
  void releaseReady(double clock_s);
  /// After epochs were processed: the newest keyframe to the IMU-rate predictor.
  void handOverSnapshot();
  /// The IMU-rate output of one sample (pushing thread).
  void publishImuRate(const imu::ImuSample& sample, double arrival_wall_s);
  void resetNow(const std::string& why);
  void updateStatistics();

  const estimator::EstimatorOptions options_;
  const app::NodeOptions node_options_;
  EpochCallback on_epoch_;
  ImuRateCallback on_imu_rate_;
  ResetCallback on_reset_;

  // Shared with the pushing threads (under mutex_).
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Input> queue_;
  std::size_t queued_imu_ = 0, queued_epochs_ = 0, queued_navigation_ = 0, queued_wheel_ = 0;
  bool stop_ = false;
  std::vector<std::string> reset_requests_;
  SolverStatistics statistics_;  ///< drop counts written by the pushers, the rest copied from the thread

  // The IMU-rate path (pushing thread and solver thread; the predictor locks itself).
  estimator::ImuRatePredictor predictor_;
  mutable std::mutex imu_output_mutex_;     ///< guards the members below up to the solver-thread ones
  TokenBucket imu_output_budget_;           ///< IMU samples integrated per second
  LatencyWindow imu_latency_;
  std::size_t samples_since_imu_output_ = 0, imu_outputs_ = 0, imu_outputs_thinned_ = 0;

  // Solver thread only.
  estimator::EpochSequencer sequencer_;
  std::deque<std::pair<gnss::GnssTime, double>> arrivals_;  ///< accepted epochs: time, arrival wall time
  LatencyWindow epoch_latency_;
  estimator::EpochSolution last_solution_;
  bool have_solution_ = false;
  bool keyframe_changed_ = false;           ///< a processed epoch moved the window since the last hand-over
  imu::ImuRateMonitor imu_rate_;
  std::size_t resets_ = 0;
  std::array<std::size_t, estimator::kImuVerdictCount> imu_verdict_counts_{};  ///< addImu() results by verdict
  double first_epoch_wall_s_ = -1.0;

  std::thread thread_;  ///< last: started after everything above
};

}  // namespace rfgo::ros_adapter
