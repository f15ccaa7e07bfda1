#pragma once
/// @file time_offset_acquisition.h
/// The search of the IMU-GNSS time offset over a range (estimator_options.h: TimeOffsetAcquisitionOptions).
/// For a correction d of the offset in use (GNSS time = IMU time + d), every GNSS interval [t0, t1]
/// (calibration_record.h) is compared with the IMU means over [t0 - d, t1 - d]:
///   course rate of the GNSS velocities  vs  the mean angular rate about the sensor's vertical (gravity),
///   |horizontal GNSS acceleration|      vs  |the mean specific force off the vertical|,
/// both independent of the IMU mounting. The cost J(d) is the sum of the squared residuals over their
/// variances (velocity sigmas and the floors); the minimum on the grid is refined by a parabola, whose
/// curvature gives the sigma: sigma^2 = 2 / J'' times the reduced chi-square (at least 1) and the overlap
/// of the intervals (interval_s over the spacing of their starts).

#include <limits>
#include <string>

#include "rfgo/estimator/calibration_record.h"
#include "rfgo/estimator/estimator_options.h"

namespace rfgo::estimator {

/// What one search concluded.
enum class TimeOffsetSearchVerdict {
  kFound,       ///< a unique, sharp minimum: correction_s and std_s hold
  kUncertain,   ///< a unique minimum, but its sigma is above acquisition_std_s (more motion needed)
  kNoMotion,    ///< fewer than minimum_moving_intervals intervals above the speed threshold
  kFlat,        ///< the best correction explains less than minimum_explained_fraction of the signal
  kAmbiguous,   ///< another local minimum costs nearly as little
  kOutOfRange,  ///< the minimum is beyond +-search_range_s (by more than a grid step)
  /// The course-rate term alone (the gyro) and the acceleration term alone (the accelerometer) find
  /// corrections further apart than term_agreement_sigmas: no one offset fits both (channels stamped apart).
  kInconsistent,
};
const char* timeOffsetSearchVerdictName(TimeOffsetSearchVerdict verdict);

struct TimeOffsetSearchResult {
  TimeOffsetSearchVerdict verdict = TimeOffsetSearchVerdict::kNoMotion;
  double correction_s = 0.0;        ///< best correction of the offset in use [s]
  double std_s = 0.0;               ///< its 1-sigma [s]
  double explained_fraction = 0.0;  ///< 1 - J(best) / J(no IMU signal)
  /// (J(best other local minimum) - J(best)) / the chi-square scale, as sigma; infinity without one
  double ambiguity_sigmas = 0.0;
  int moving_intervals = 0;
  int residuals = 0;                ///< terms of J
  /// Each term alone, where it has a minimum of its own (a found or uncertain search), else NaN (also when
  /// term_agreement_sigmas is 0: not searched) [s].
  double acceleration_correction_s = std::numeric_limits<double>::quiet_NaN();
  double acceleration_std_s = std::numeric_limits<double>::quiet_NaN();
  double course_rate_correction_s = std::numeric_limits<double>::quiet_NaN();
  double course_rate_std_s = std::numeric_limits<double>::quiet_NaN();
};

/// Searches the correction over +-options.search_range_s (the grid runs two steps further, so that a minimum
/// at the end of the range is refined like any other). A found or uncertain minimum is checked against each
/// term searched alone (kInconsistent).
TimeOffsetSearchResult searchTimeOffset(const CalibrationRecord& record, const TimeOffsetAcquisitionOptions& options);

}  // namespace rfgo::estimator
