#pragma once
/// @file measurement_gate.h
/// The one measurement gate of every estimator (the sliding window, the TC EKF, the batch graph): which of an
/// epoch's prepared measurements become factors, at a predicted antenna position and predicted receiver
/// clocks. In order:
///   1. every prepared measurement gets a residual report; unusable ones keep the engine's rejection reason;
///      a non-finite pseudorange or satellite position is rejected (it would poison the solve);
///   2. clock warm start: per receiver clock, the innovation step is the upper median of
///      (corrected pseudorange − modelled range − predicted clock). With one shared receiver clock, a median
///      step of the continued clocks beyond the jump threshold (u-blox millisecond steps) moves every clock
///      alike (`shared_clock_jump_m`). A clock not continued from before, or (independent clocks, jump
///      detection on) whose step exceeds the threshold, restarts at the median (`clock_restarted`);
///   3. gross-error gate: a pseudorange whose innovation differs from its clock's remaining step by more
///      than the gross-error threshold is rejected.
/// The gate changes only the clock predictions; what a restart means for the estimator's state (a cut
/// random walk, a reset covariance) stays with the estimator.

#include <Eigen/Core>

#include <array>
#include <vector>

#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/estimator/gnss_measurement.h"
#include "rfgo/gnss/measurement_model.h"

namespace rfgo::estimator {

struct MeasurementGateOptions {
  double gross_error_threshold_m = 1000.0;  ///< HealthOptions::gross_error_threshold_m
  double clock_jump_threshold_m = 3000.0;   ///< HealthOptions::clock_jump_threshold_m
  bool detect_clock_jumps = true;           ///< false: a clock that continues is never restarted
  bool use_doppler = true;                  ///< false: the range rates are dropped (NaN)
  bool qzss_shares_gps_clock = true;        ///< gnss::receiverClockIndex()
};

/// The gate's settings from the estimator's (health thresholds, use_doppler, the QZSS clock rule).
MeasurementGateOptions measurementGateOptions(const EstimatorOptions& options);

/// What the estimator knows about its receiver clocks before the epoch.
struct ClockContinuity {
  /// continued[s]: clock s was estimated before (its prediction holds); otherwise it restarts.
  std::array<bool, gnss::kConstellationCount> continued{};
  /// The reference constellation of one shared receiver clock, or -1 for independent clocks.
  int shared_reference = -1;
};

/// A measurement that passed the gate.
struct GatedMeasurement {
  GnssMeasurement measurement;
  int clock_index = 0;            ///< the receiver clock its pseudorange refers to
  std::size_t report_index = 0;   ///< its entry in the reports
};

struct MeasurementGateResult {
  std::vector<GatedMeasurement> accepted;
  /// The clock restarted at its median innovation (added to the clock prediction).
  std::array<bool, gnss::kConstellationCount> clock_restarted{};
  /// Shared clock: the common step applied to every clock (0 without a jump) [m]; `shared_clock_jumped` then.
  double shared_clock_jump_m = 0.0;
  bool shared_clock_jumped = false;
};

/// Gates `prepared` at the antenna position `antenna_ecef_m` and the predicted receiver clocks
/// `clock_bias_m` (updated in place by the warm start and the jump). Appends one report per prepared
/// measurement to `reports` (accepted ones as kUsed, to be completed by the estimator after its solve).
MeasurementGateResult gateMeasurements(const std::vector<gnss::PreparedMeasurement>& prepared,
                                       const Eigen::Vector3d& antenna_ecef_m, const ClockContinuity& continuity,
                                       const MeasurementGateOptions& options,
                                       std::array<double, gnss::kConstellationCount>* clock_bias_m,
                                       std::vector<SatelliteResidualReport>* reports);

}  // namespace rfgo::estimator
