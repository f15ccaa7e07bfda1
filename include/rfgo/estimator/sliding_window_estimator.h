#pragma once
/// @file sliding_window_estimator.h
/// The tightly coupled GNSS/IMU sliding-window estimator (ROS-free). Feed it IMU samples and navigation
/// data as they arrive, and every GNSS epoch; it returns the state at each epoch.
///
///   rfgo::estimator::SlidingWindowEstimator estimator(options);
///   estimator.addNavigation(navigation_data);         // or addEphemeris() per message
///   for each IMU sample:  estimator.addImuSample(sample);   // sensor frame, GPST time_s
///   for each GNSS epoch:  EpochSolution solution = estimator.processEpoch(epoch);
///
/// IMU samples up to (and preferably just past) an epoch's time should be added before the epoch.
/// One keyframe per epoch holds p, q, v, biases, one receiver clock per constellation and the clock
/// drift; pseudorange and Doppler factors (robust losses), the IMU preintegration factor and the clock
/// random walks link them; the oldest keyframe is marginalized into a prior (marginalization.h) once the
/// window holds `window_size` keyframes. See docs/estimator.md.

#include <deque>
#include <memory>
#include <optional>

#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/estimator/imu_prediction.h"
#include "rfgo/estimator/initial_alignment.h"
#include "rfgo/estimator/position_fix.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/vehicle/wheel_speed.h"

namespace rfgo::estimator {

namespace internal {
class EstimatorCore;
}

class SlidingWindowEstimator {
 public:
  explicit SlidingWindowEstimator(const EstimatorOptions& options);
  ~SlidingWindowEstimator();
  SlidingWindowEstimator(const SlidingWindowEstimator&) = delete;
  SlidingWindowEstimator& operator=(const SlidingWindowEstimator&) = delete;

  void addNavigation(const gnss::NavigationData& navigation);
  /// Adds one ephemeris; false (with the problems, gnss/ephemeris_validation.h) when it is refused as invalid.
  bool addEphemeris(const gnss::KeplerEphemeris& ephemeris, std::string* problems = nullptr);
  bool addEphemeris(const gnss::GlonassEphemeris& ephemeris, std::string* problems = nullptr);
  /// The ephemerides in use, with the refused ones (invalidEphemerides()) for diagnostics.
  const gnss::EphemerisStore& ephemerides() const;
  void setIonosphere(const gnss::IonosphereCoefficients& coefficients);

  /// An IMU sample in the sensor frame (rotated into the body frame here). Samples older than the newest
  /// one are rejected and counted (rejectedImuSamples()).
  void addImuSample(const imu::ImuSample& sensor_sample);
  /// A wheel-speed sample (GNSS time, vehicle/wheel_speed.h) for the wheel-speed factors (vehicle.wheel_speed).
  /// Returns false for a sample not after the newest one, or not finite: rejected.
  bool addWheelSpeedSample(const vehicle::WheelSpeedSample& sample);
  /// The 1-sigma of the error of the IMU-GNSS time offset in use, for the IMU factors of the keyframes added
  /// from now on (imu::Preintegration::setTimeShiftStd): the sequencer sets it while the start-up acquisition
  /// has not decided (time_offset_acquisition.searching_offset_std_s) and back to 0 once it has [s].
  void setImuTimeOffsetUncertainty(double std_s);

  /// Processes one GNSS epoch.
  EpochSolution processEpoch(const gnss::ObservationEpoch& epoch);
  /// Processes one position fix of a receiver without raw measurements (position_fix.h): aligned and tracked
  /// like an epoch, with one robust position factor (loosely coupled) instead of the pseudoranges. The
  /// solution says so: while aligning it is the fix itself (gnss_only), satellites_used is 0, and the state
  /// reason names the position fix.
  EpochSolution processPositionFix(const PositionFix& fix);

  /// The state at `time` propagated with the IMU from the newest keyframe, without adding a keyframe, with
  /// its covariance propagated from the keyframe's: for output between GNSS epochs and through GNSS outages
  /// (imu_prediction.h). DEGRADED ("through an outage") when `epoch_missing` (the epoch at `time` is known to
  /// be missing) or when `time` is more than max(1.5 `nominal_interval_s`, 0.5 s) past the newest keyframe;
  /// invalid before alignment or without IMU data up to `time`.
  EpochSolution predict(const gnss::GnssTime& time, double nominal_interval_s, bool epoch_missing = false) const;
  /// A missing GNSS epoch at `time` (a gap in the epoch grid): with a vehicle constraint on (vehicle.*) and
  /// vehicle.keyframes_in_outages, a keyframe without GNSS, placed by the IMU and the constraints and solved
  /// with the window (DEGRADED, kGnssOutageVehicleConstrained); otherwise predict(time, ..., true).
  EpochSolution processMissingEpoch(const gnss::GnssTime& time, double nominal_interval_s);
  /// The newest keyframe as an IMU-rate predictor needs it (imu_rate_predictor.h); empty while not tracking.
  std::optional<PredictionSnapshot> predictionSnapshot() const;

  EstimatorState state() const;
  const EstimatorOptions& options() const;
  std::size_t rejectedImuSamples() const;

 private:
  std::unique_ptr<internal::EstimatorCore> core_;
};

}  // namespace rfgo::estimator
