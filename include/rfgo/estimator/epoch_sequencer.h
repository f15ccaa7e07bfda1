#pragma once
/// @file epoch_sequencer.h
/// The one place that decides when the estimator sees what: rfgo_node (live) and the offline replay both
/// push their inputs into an EpochSequencer, which owns the SlidingWindowEstimator and these rules:
///
/// - IMU time: the GNSS time of an IMU sample is its stamp + EstimatorOptions::imu_time_offset_s.
/// - GNSS time: an epoch's time is its stamp + EstimatorOptions::gnss_time_offset_s.
/// - IMU order: samples are forwarded to the estimator in time order; a sample not newer than the last
///   forwarded one (or a duplicate) is dropped and counted. With `imu_reorder_window_s` > 0, samples are
///   held that long (IMU time) to put slightly out-of-order arrivals back in order.
/// - Epoch release: a GNSS epoch is processed once the forwarded IMU has reached epoch time + `imu_lead_s`
///   (so the preintegration reaches the epoch), or once it has waited `imu_wait_s` on the caller's clock.
///   The node passes wall time; the offline replay passes the data time of its newest input, so it never
///   waits on wall time and its output depends on the data only. Epochs are processed in time order; an
///   epoch arriving out of order is put in place while pending, and dropped (counted) if it is not newer
///   than the last processed epoch.
/// - GNSS gaps: on the nominal epoch grid (last output + interval), a grid point with no epoch within half an
///   interval gets an IMU-only SlidingWindowEstimator::predict() output: when the next epoch after it is
///   released, or, with no epoch pending, once the IMU has passed it by half an interval and no epoch has
///   arrived for `imu_wait_s` more on the caller's clock (live: a GNSS outage is output while it lasts, but
///   an epoch that is only late, e.g. in accelerated playback, is not pre-empted); up to
///   HealthOptions::maximum_outage_s after the last processed epoch (the estimator's bridging limit).
/// - IMU time jumps: a sample more than `imu_jump_threshold_s` ahead of or behind the stream is held, not
///   forwarded. When `imu_resync_samples` consecutive samples follow the jumped time, the stream has really
///   jumped and is re-synchronized: forward, the held samples are forwarded (the estimator sees the gap);
///   backward (a looping bag), the sequencer resets (estimator rebuilt with the navigation data received
///   so far, pending epochs dropped) and the held samples start the new stream. A sample back on the old
///   stream first rejects the held ones as an isolated jump (counted): one mis-stamped sample never blinds
///   the IMU.
/// - Epoch stamps: an epoch more than `maximum_epoch_imu_mismatch_s` from the newest IMU time is rejected
///   while the IMU is live (samples arrived within the last two epoch intervals) (counted), so one mis-stamped epoch cannot make every later epoch "late".
/// - Position fixes (position_fix.h, a receiver without raw measurements): queued, released and gap-filled
///   exactly like epochs, and processed with SlidingWindowEstimator::processPositionFix(). Raw epochs win: a
///   fix is ignored (counted in ignoredPositionFixes(), not fused) when an epoch has arrived whose time is
///   within PositionFixOptions::raw_epoch_precedence_s of the fix's, whichever of the two came first (an
///   arriving epoch takes such fixes out of the queue). With position_fix.enabled false every fix is ignored.
/// - Wheel speed (vehicle.wheel_speed): samples go to the estimator at once, their time shifted by
///   vehicle.wheel_speed.time_offset_s; one not after the newest (or not finite) is dropped and counted. A grid
///   point without an epoch becomes a keyframe without GNSS when a vehicle constraint is on
///   (SlidingWindowEstimator::processMissingEpoch()), so the constraints bridge the outage; an epoch that
///   arrives later for a time at or before that keyframe is dropped as late.
/// - End of input (flush()): everything pending is released in order, without waiting.
/// - Start-up calibration (startup_calibration.h): the IMU and the epochs are recorded from the start; when the
///   time-offset acquisition or the mounting check asks for a change, the estimator is rebuilt with it (offset,
///   rotation), the IMU samples not yet forwarded are re-stamped, and the inputs of the last
///   time_offset_acquisition.restart_replay_s (IMU re-stamped, epochs and fixes) are processed again by the
///   new estimator, in order and without outputs, except that the epoch which asked for the change gets the new
///   estimator's output. An input the re-stamped IMU does not reach yet (an offset made smaller) waits in the
///   queue and is processed, again without an output, when it does. Every output carries the calibration's
///   state (EpochSolution::time_offset_acquisition, imu_mounting).
/// - reset(): back to the state after construction, keeping the navigation data (and the calibration, but not
///   the inputs kept for a restart).

#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <vector>

#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/estimator/position_fix.h"
#include "rfgo/estimator/sliding_window_estimator.h"
#include "rfgo/estimator/startup_calibration.h"
#include "rfgo/gnss/ephemeris.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/imu/imu_sample.h"

namespace rfgo::estimator {

/// What addImu() did with a sample.
enum class ImuVerdict {
  kAccepted,            ///< queued for the estimator
  kDroppedOutOfOrder,   ///< older than the last forwarded sample (by less than the jump threshold)
  kDroppedDuplicate,    ///< same stamp as the last forwarded sample or a held one
  kHeldAsJump,          ///< a time jump, held until confirmed (see the file comment)
  kRejectedJump,        ///< back on the old stream: the held jumped samples were rejected (this one accepted)
  kResynchronizedForward,   ///< a confirmed forward jump: the stream continues at the new time
  kResynchronizedBackward,  ///< a confirmed backward jump: the sequencer was reset
};
/// The number of ImuVerdict values (for per-verdict counters).
constexpr int kImuVerdictCount = static_cast<int>(ImuVerdict::kResynchronizedBackward) + 1;
/// "accepted", "out of order", ... for logs and diagnostics.
const char* imuVerdictName(ImuVerdict verdict);
/// Whether a sample with this verdict went on to the estimator (now or with the re-synchronized stream).
bool imuVerdictForwarded(ImuVerdict verdict);

/// How inputs are sequenced into the estimator: YAML section `sequencer:` (EpochSequencerOptions).
class EpochSequencer {
 public:
  /// Sequences by estimator_options.sequencer.
  explicit EpochSequencer(const EstimatorOptions& estimator_options);

  /// Navigation data are forwarded at once (they do not wait).
  /// (They are also kept, one per satellite and reference time, to rebuild the estimator on reset().)
  void addNavigation(const gnss::NavigationData& navigation);
  void addEphemeris(const gnss::KeplerEphemeris& ephemeris);
  void addEphemeris(const gnss::GlonassEphemeris& ephemeris);
  void setIonosphere(const gnss::IonosphereCoefficients& coefficients);

  /// One IMU sample with its stamp as received (the offset is applied here); what happened to it.
  ImuVerdict addImu(const imu::ImuSample& sample);
  /// One wheel-speed sample with its stamp as received (the offset is applied here); false when dropped.
  bool addWheelSpeed(const vehicle::WheelSpeedSample& sample);
  /// One GNSS epoch; `now_s` is the caller's clock at arrival. Returns false when it is dropped as late
  /// (not newer than the last processed epoch), as a duplicate of a pending one, or as mis-stamped (too far
  /// from the IMU time).
  bool addEpoch(const gnss::ObservationEpoch& epoch, double now_s);
  /// One position fix (its time is the GNSS time: the GNSS offset is applied here as for epochs). Returns false
  /// when it is ignored (raw epochs win, or position fixes are off) or dropped as an epoch would be.
  bool addPositionFix(const PositionFix& fix, double now_s);
  /// Back to the state after construction (estimator, pending epochs, IMU), keeping the navigation data.
  void reset();

  /// Runs the estimator on everything ready at `now_s` (same clock as addEpoch) and returns the solutions
  /// in output order: processed epochs and IMU-only predictions.
  std::vector<EpochSolution> release(double now_s);
  /// End of input: forwards every held IMU sample and releases every pending epoch without waiting.
  std::vector<EpochSolution> flush();

  const SlidingWindowEstimator& estimator() const { return *estimator_; }
  SlidingWindowEstimator& estimator() { return *estimator_; }
  const EpochSequencerOptions& options() const { return options_; }
  std::size_t pendingEpochs() const { return pending_.size(); }
  std::size_t processedEpochs() const { return processed_epochs_; }
  std::size_t predictions() const { return predictions_; }
  std::size_t droppedEpochs() const { return dropped_epochs_; }
  std::size_t droppedImuSamples() const { return dropped_imu_samples_; }
  /// Wheel-speed samples not after the newest one, or not finite.
  std::size_t droppedWheelSpeedSamples() const { return dropped_wheel_speed_samples_; }
  /// Epochs rejected as too far from the IMU time (part of droppedEpochs()).
  std::size_t misstampedEpochs() const { return misstamped_epochs_; }
  /// Position fixes ignored because raw epochs came (or position_fix.enabled is false); not in droppedEpochs().
  std::size_t ignoredPositionFixes() const { return ignored_position_fixes_; }
  /// Position fixes processed (part of processedEpochs()).
  std::size_t processedPositionFixes() const { return processed_position_fixes_; }
  /// IMU samples rejected as an isolated time jump; confirmed jumps forward and backward (resets).
  std::size_t rejectedImuJumpSamples() const { return rejected_imu_jump_samples_; }
  std::size_t imuJumpsForward() const { return imu_jumps_forward_; }
  std::size_t imuJumpsBackward() const { return imu_jumps_backward_; }
  /// The newest IMU time forwarded to the estimator (GNSS time) [s]: predict() has IMU up to it.
  double newestForwardedImuTime() const { return newest_forwarded_imu_s_; }
  /// The newest IMU time received (GNSS time, after the offset) [s]; -1e300 before any.
  double newestImuTime() const { return held_imu_.empty() ? newest_forwarded_imu_s_ : held_imu_.back().time_s; }
  /// The IMU-GNSS offset applied to the stamps now (the configured one, or the start-up acquisition's) [s].
  double imuTimeOffset() const { return estimator_options_.imu_time_offset_s; }
  const StartupCalibration& calibration() const { return calibration_; }
  /// The nominal epoch interval in use [s]; <= 0 while not yet known.
  double nominalInterval() const;

 private:
  struct PendingEpoch {
    gnss::ObservationEpoch epoch;  ///< for a position fix: only its time
    double arrived_s = 0.0;  ///< caller's clock at arrival
    std::optional<PositionFix> position_fix;  ///< set: a position fix, not an epoch
    bool replayed = false;  ///< processed again by a restarted estimator: its output was given before
    /// Queued again by a restart that left the re-stamped IMU short of it: its imu_wait_s starts at the next
    /// release() (the restart itself takes time on the caller's clock), plus this much for the IMU to make up.
    std::optional<double> wait_from_next_release_s;
  };
  /// The checks and the queue insertion shared by epochs and fixes (time already shifted).
  bool enqueue(PendingEpoch pending);
  /// Whether a raw epoch has arrived within raw_epoch_precedence_s of `time`.
  bool rawEpochNear(const gnss::GnssTime& time) const;
  void forwardImu(double up_to_s);
  void run(double now_s, bool flushing, std::vector<EpochSolution>* outputs);
  /// imu_wait_s, longer by what the start-up calibration moved the IMU later than configured [s].
  double imuWait() const;
  void process(std::vector<EpochSolution>* outputs);
  /// The estimator's step for one epoch or position fix.
  EpochSolution processInput(const PendingEpoch& input);
  void predictAt(const gnss::GnssTime& time, std::vector<EpochSolution>* outputs);
  bool imuReached(double time_s) const { return newest_forwarded_imu_s_ >= time_s; }

  ImuVerdict addInOrder(const imu::ImuSample& shifted);
  void rebuildEstimator();
  /// Restarts the estimator with the calibration's change and processes the kept inputs again
  /// (epoch_sequencer_calibration.cpp); `latest`, the output of the newest kept input, is replaced by the new
  /// estimator's when that input could be processed again at once.
  void applyCalibration(const CalibrationChange& change, EpochSolution* latest);
  /// Keeps a forwarded sample, and a processed input, for applyCalibration() while the calibration records.
  void keepForwarded(const imu::ImuSample& shifted);
  void keepProcessed(const PendingEpoch& input);
  void keepWheelSpeed(const vehicle::WheelSpeedSample& shifted);

  /// The estimator's options, with the IMU time offset and mounting in use (the configured ones or what the
  /// start-up calibration applied since).
  EstimatorOptions estimator_options_;
  EpochSequencerOptions options_;
  double configured_imu_time_offset_s_ = 0.0;  ///< the configured imu.time_offset_s
  double gnss_time_offset_s_ = 0.0;  ///< GPST of an epoch = its stamp + this
  double wheel_speed_time_offset_s_ = 0.0;  ///< GNSS time of a wheel-speed sample = its stamp + this
  std::size_t dropped_wheel_speed_samples_ = 0;
  std::unique_ptr<SlidingWindowEstimator> estimator_;
  // Navigation data kept for reset(): one record per satellite and reference time.
  std::map<std::tuple<int, int, double>, gnss::KeplerEphemeris> kepler_;
  std::map<std::tuple<int, int, double>, gnss::GlonassEphemeris> glonass_;
  std::vector<gnss::NavigationData> navigation_;
  bool have_ionosphere_ = false;
  gnss::IonosphereCoefficients ionosphere_;
  std::vector<imu::ImuSample> jumped_imu_;  ///< held samples of a possible time jump (shifted)
  std::deque<imu::ImuSample> held_imu_;   ///< time-sorted, newer than newest_forwarded_imu_s_
  double newest_forwarded_imu_s_ = -1e300;
  std::deque<PendingEpoch> pending_;      ///< time-sorted
  bool have_output_ = false, have_processed_ = false;
  gnss::GnssTime last_output_time_, last_processed_time_;
  std::deque<double> recent_spacings_s_;  ///< between consecutive processed epochs
  bool gap_wait_running_ = false;         ///< the IMU has passed gap_wait_grid_ + half an interval ...
  gnss::GnssTime gap_wait_grid_;
  double gap_wait_start_s_ = 0.0;         ///< ... since this time on the caller's clock
  std::size_t processed_epochs_ = 0, predictions_ = 0, dropped_epochs_ = 0, dropped_imu_samples_ = 0;
  /// IMU samples since the last epoch arrived and in the interval before: the IMU is live when either is > 0.
  std::size_t imu_samples_since_epoch_ = 0, imu_samples_previous_interval_ = 0;
  bool have_raw_epoch_ = false;
  gnss::GnssTime newest_raw_epoch_time_;  ///< the newest raw epoch that arrived (GNSS time)
  std::size_t ignored_position_fixes_ = 0, processed_position_fixes_ = 0;
  StartupCalibration calibration_;
  std::deque<imu::ImuSample> forwarded_history_;  ///< the last forwarded samples while the calibration records
  std::deque<PendingEpoch> processed_history_;    ///< the last processed epochs and fixes, likewise
  std::deque<vehicle::WheelSpeedSample> wheel_speed_history_;
  bool restarted_ = false;  ///< process() restarted the estimator: run() returns for a fresh clock reading  ///< the last accepted wheel speeds, likewise
  std::size_t misstamped_epochs_ = 0, rejected_imu_jump_samples_ = 0, imu_jumps_forward_ = 0, imu_jumps_backward_ = 0;
};

}  // namespace rfgo::estimator
