#pragma once
/// @file startup_calibration.h
/// The start-up calibration the epoch sequencer runs beside the estimator: it records the IMU and the GNSS
/// single-point velocities (calibration_record.h) from the first sample, searches the IMU-GNSS time offset
/// every evaluation_period_s (time_offset_acquisition.h) and, once an offset is found, checks the IMU mounting
/// (mounting_detection.h). An offset is applied when its sigma is below acquisition_std_s, replaced by a later
/// one that differs significantly, and final when its sigma is below maximum_std_s; the mounting decision is
/// final. A change (an offset correction; a mounting found different from the configured one, with
/// mounting.estimate) is applied by the sequencer, which restarts the estimator with it. Stops recording when
/// both are final or after maximum_duration_s.
///
/// The record's times are IMU stamps + the configured imu.time_offset_s, whatever was applied since, so
/// every correction is relative to the configured offset.

#include <Eigen/Core>

#include <optional>
#include <string>

#include "rfgo/estimator/calibration_record.h"
#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/estimator/mounting_detection.h"
#include "rfgo/estimator/time_offset_acquisition.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/imu/imu_sample.h"

namespace rfgo::estimator {

/// What the sequencer is to apply: the offset and the rotation to restart the estimator with.
struct CalibrationChange {
  double imu_time_offset_s = 0.0;
  Eigen::Matrix3d imu_to_body_rotation = Eigen::Matrix3d::Identity();
};

class StartupCalibration {
 public:
  explicit StartupCalibration(const EstimatorOptions& options);

  /// Still recording (a decision is pending).
  bool recording() const;
  /// An IMU sample with its stamp as received.
  void addImu(const imu::ImuSample& sample);
  /// A GNSS epoch (GPST, the GNSS offset applied): its single-point velocity is recorded.
  void addEpoch(const gnss::ObservationEpoch& epoch, const gnss::EphemerisStore& ephemerides);
  /// Runs the searches when due (after addEpoch); the change to apply when a decision asks for one.
  std::optional<CalibrationChange> evaluate();
  /// The offset's sigma and the acquisition and mounting states into `solution`.
  void annotate(EpochSolution* solution) const;

  TimeOffsetAcquisitionState offsetState() const { return offset_state_; }
  const std::string& offsetText() const { return offset_text_; }
  const std::string& mountingText() const { return mounting_text_; }
  /// The offset in use (the configured one or the acquired one) and the acquisition's sigma (NaN if none).
  double imuTimeOffset() const { return applied_.imu_time_offset_s; }
  double imuTimeOffsetStd() const { return offset_std_s_; }
  /// How wrong the offset in use may be, for the IMU factors (SlidingWindowEstimator::setImuTimeOffsetUncertainty)
  /// [s]: 0 once the acquisition has decided (or is off); while it searches, searching_offset_std_s, or less
  /// when the latest search has a unique minimum (sharp or not yet, or one the GNSS signal barely supports):
  /// the distance to it and its sigma, hypot(correction, sigma).
  double offsetUncertainty() const;
  /// The mounting the check found (applied or not); empty until found.
  const std::optional<Eigen::Matrix3d>& mountingFound() const { return mounting_found_; }

 private:
  void decideOffset(const TimeOffsetSearchResult& search, bool final);
  /// Returns whether the mounting asks for a restart.
  bool decideMounting(bool final);

  EstimatorOptions options_;
  CalibrationRecord record_;
  CalibrationChange applied_;
  TimeOffsetAcquisitionState offset_state_ = TimeOffsetAcquisitionState::kOff;
  bool offset_searching_ = false;  ///< the offset search goes on (nothing found yet, or refining)
  bool mounting_decided_ = true;
  std::string offset_decision_;   ///< what was applied or confirmed
  std::string offset_text_, mounting_text_;
  double offset_std_s_;
  double searching_uncertainty_s_ = 0.0;  ///< offsetUncertainty() while searching
  double next_evaluation_s_ = -1e300;
  std::optional<Eigen::Vector3d> last_fix_ecef_m_;
  std::optional<Eigen::Matrix3d> mounting_found_;
};

}  // namespace rfgo::estimator
