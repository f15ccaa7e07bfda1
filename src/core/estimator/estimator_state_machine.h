#pragma once
// Internal: the estimator's state machine. Every state change goes through one of its transitions, each
// with an enum reason (epoch_solution.h: StatusReason) and an optional detail text; it also owns the
// counters the transitions depend on (divergent epochs, outage start, heading still unknown).
//
//   WAITING_FOR_EPHEMERIS --ephemerisAvailable--> ALIGNING --aligned--> RUNNING <--tracked--> DEGRADED
//   RUNNING --solveNotConverged--> DEGRADED (until an epoch's solve converges again)
//   RUNNING / DEGRADED --reinitialize--> REINITIALIZING --aligned--> RUNNING
#include <string>

#include "rfgo/estimator/epoch_solution.h"

namespace rfgo::estimator::internal {

class EstimatorStateMachine {
 public:
  EstimatorState state() const { return state_; }
  StatusReason reason() const { return reason_; }
  /// statusReasonText(reason) and the detail.
  std::string describe() const;
  /// Fills state, status_reason and state_reason of a solution.
  void report(EpochSolution* solution) const;

  /// Whether the estimator has a window to track with (RUNNING or DEGRADED).
  bool tracking() const { return state_ == EstimatorState::kRunning || state_ == EstimatorState::kDegraded; }
  bool aligning() const { return state_ == EstimatorState::kAligning || state_ == EstimatorState::kReinitializing; }
  bool headingUnknown() const { return heading_unknown_; }

  /// WAITING_FOR_EPHEMERIS: stays, with the count of satellites that have an ephemeris.
  void waitForEphemeris(std::string detail);
  /// WAITING_FOR_EPHEMERIS -> ALIGNING.
  void ephemerisAvailable();
  /// ALIGNING / REINITIALIZING: not aligned at this epoch. While REINITIALIZING the reason stays the
  /// re-initialization's and the alignment's reason is added to the text.
  void notAligned(StatusReason reason, std::string detail);
  /// ALIGNING / REINITIALIZING -> RUNNING (from a single-point fix, or from a position fix).
  void aligned(bool heading_unknown, std::string detail, bool from_position_fix = false);
  /// RUNNING <-> DEGRADED after an epoch was added: DEGRADED while fewer satellites than needed are used
  /// (`vehicle_constrained`: the keyframe had a wheel-speed or non-holonomic factor, and the reason says so).
  void tracked(bool gnss_update, double epoch_s, double interval_s, bool vehicle_constrained = false);
  /// RUNNING -> DEGRADED (or DEGRADED with this reason): the solve did not converge (detail: the solver's
  /// termination). During a GNSS outage the reason stays the outage's and the detail is added.
  void solveNotConverged(std::string detail);
  /// The yaw became observable: the heading fix was applied.
  void headingAligned(std::string detail);
  /// Fused at rest with the heading still unknown.
  void trackingHeadingUnknown();
  /// Counts an epoch whose residuals diverged (or resets the count); returns the count.
  int recordDivergence(bool diverged);
  /// Seconds of IMU-only bridging up to `epoch_s` (0 when GNSS is being used).
  double outageDuration(double epoch_s) const { return outage_start_s_ < 0.0 ? 0.0 : epoch_s - outage_start_s_; }
  /// Any state -> REINITIALIZING (window dropped by the caller).
  void reinitialize(StatusReason reason, std::string detail);

 private:
  void enter(EstimatorState state, StatusReason reason, std::string detail);

  EstimatorState state_ = EstimatorState::kWaitingForEphemeris;
  StatusReason reason_ = StatusReason::kNone;
  std::string detail_;
  std::string waiting_;  ///< while REINITIALIZING: what the alignment waits for (the reason stays the re-initialization's)
  int divergent_epochs_ = 0;
  double outage_start_s_ = -1.0;
  bool heading_unknown_ = false;
};


}  // namespace rfgo::estimator::internal
