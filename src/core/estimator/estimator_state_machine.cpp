#include "estimator_state_machine.h"

#include <utility>

#include "rfgo/common/number_text.h"

namespace rfgo::estimator {

std::string statusReasonText(StatusReason reason) {
  switch (reason) {
    case StatusReason::kNone: return "";
    case StatusReason::kWaitingForEphemeris: return "waiting for ephemeris";
    case StatusReason::kAligningNoFix: return "aligning: no single-point fix";
    case StatusReason::kAligningTooFewSatellites: return "aligning: too few satellites";
    case StatusReason::kAligningPoorFix: return "aligning: single-point fix too uncertain";
    case StatusReason::kAligningNoVelocity: return "aligning: no Doppler velocity";
    case StatusReason::kAligningNoImu: return "aligning: the IMU data do not reach the epoch";
    case StatusReason::kAligningMeasuringAcceleration: return "aligning: measuring the vehicle acceleration";
    case StatusReason::kAligningWaitingForMotion: return "aligning: waiting for motion to observe the heading";
    case StatusReason::kAligned: return "aligned from single-point positioning";
    case StatusReason::kTracking: return "tracking";
    case StatusReason::kTrackingHeadingUnknown: return "tracking at rest (heading unknown until the vehicle moves)";
    case StatusReason::kHeadingAligned: return "heading aligned to the velocity";
    case StatusReason::kGnssOutage: return "GNSS outage: IMU-only propagation";
    case StatusReason::kEpochNotAfterPrevious: return "epoch not after the previous one: skipped";
    case StatusReason::kReinitializedImuGap: return "re-initializing: IMU gap";
    case StatusReason::kReinitializedResidualsDiverged: return "re-initializing: pseudorange residuals diverged";
    case StatusReason::kReinitializedStateDiverged: return "re-initializing: state diverged";
    case StatusReason::kReinitializedOutageTooLong: return "re-initializing: outage longer than the IMU-only limit";
    case StatusReason::kPredicted: return "IMU propagation from the last epoch";
    case StatusReason::kPredictedThroughOutage: return "GNSS outage: IMU-only propagation";
    case StatusReason::kNoStateToPropagate: return "no state to propagate";
    case StatusReason::kNoImuForPrediction: return "no IMU data up to the requested time";
    case StatusReason::kSolveNotConverged: return "solve did not converge";
    case StatusReason::kAlignedFromPositionFix: return "aligned from a position fix (loosely coupled)";
    case StatusReason::kGnssOutageVehicleConstrained:
      return "GNSS outage: IMU with the vehicle constraints (wheel speed / non-holonomic)";
  }
  return "unknown";
}

namespace internal {
namespace {

// "reason text (detail)".
std::string statusText(StatusReason reason, const std::string& detail) {
  std::string text = statusReasonText(reason);
  if (!detail.empty()) text += text.empty() ? detail : " (" + detail + ")";
  return text;
}

}  // namespace

std::string EstimatorStateMachine::describe() const {
  const std::string text = statusText(reason_, detail_);
  return waiting_.empty() ? text : text + "; " + waiting_;
}

void EstimatorStateMachine::report(EpochSolution* solution) const {
  solution->state = state_;
  solution->status_reason = reason_;
  solution->state_reason = describe();
}

void EstimatorStateMachine::enter(EstimatorState state, StatusReason reason, std::string detail) {
  waiting_.clear();
  state_ = state;
  reason_ = reason;
  detail_ = std::move(detail);
}

void EstimatorStateMachine::waitForEphemeris(std::string detail) {
  enter(EstimatorState::kWaitingForEphemeris, StatusReason::kWaitingForEphemeris, std::move(detail));
}

void EstimatorStateMachine::ephemerisAvailable() {
  if (state_ == EstimatorState::kWaitingForEphemeris) enter(EstimatorState::kAligning, StatusReason::kNone, "");
}

void EstimatorStateMachine::notAligned(StatusReason reason, std::string detail) {
  if (state_ == EstimatorState::kReinitializing) {
    waiting_ = statusText(reason, detail);  // the reason stays the re-initialization's; what alignment waits for is added
    return;
  }
  enter(EstimatorState::kAligning, reason, std::move(detail));
}

void EstimatorStateMachine::aligned(bool heading_unknown, std::string detail, bool from_position_fix) {
  heading_unknown_ = heading_unknown;
  divergent_epochs_ = 0;
  outage_start_s_ = -1.0;
  enter(EstimatorState::kRunning, from_position_fix ? StatusReason::kAlignedFromPositionFix : StatusReason::kAligned,
        std::move(detail));
}

void EstimatorStateMachine::tracked(bool gnss_update, double epoch_s, double interval_s, bool vehicle_constrained) {
  if (gnss_update) {
    outage_start_s_ = -1.0;
    enter(EstimatorState::kRunning, StatusReason::kTracking, "");
    return;
  }
  if (outage_start_s_ < 0.0) outage_start_s_ = epoch_s;
  enter(EstimatorState::kDegraded, vehicle_constrained ? StatusReason::kGnssOutageVehicleConstrained : StatusReason::kGnssOutage,
        "for " + numberText(epoch_s - outage_start_s_ + interval_s, 1) + " s");
}

void EstimatorStateMachine::solveNotConverged(std::string detail) {
  if (state_ == EstimatorState::kDegraded &&
      (reason_ == StatusReason::kGnssOutage || reason_ == StatusReason::kGnssOutageVehicleConstrained)) {
    detail_ += "; solve did not converge: " + detail;  // stays the outage (DEGRADED either way)
    return;
  }
  enter(EstimatorState::kDegraded, StatusReason::kSolveNotConverged, std::move(detail));
}

void EstimatorStateMachine::headingAligned(std::string detail) {
  heading_unknown_ = false;
  enter(state_, StatusReason::kHeadingAligned, std::move(detail));
}

void EstimatorStateMachine::trackingHeadingUnknown() {
  if (state_ == EstimatorState::kRunning) enter(state_, StatusReason::kTrackingHeadingUnknown, "");
}

int EstimatorStateMachine::recordDivergence(bool diverged) {
  divergent_epochs_ = diverged ? divergent_epochs_ + 1 : 0;
  return divergent_epochs_;
}

void EstimatorStateMachine::reinitialize(StatusReason reason, std::string detail) {
  heading_unknown_ = false;
  divergent_epochs_ = 0;
  outage_start_s_ = -1.0;
  enter(EstimatorState::kReinitializing, reason, std::move(detail));
}

}  // namespace internal

void describeSolution(EstimatorState state, StatusReason reason, const std::string& detail, EpochSolution* solution) {
  solution->state = state;
  solution->status_reason = reason;
  solution->state_reason = internal::statusText(reason, detail);
}
}  // namespace rfgo::estimator
