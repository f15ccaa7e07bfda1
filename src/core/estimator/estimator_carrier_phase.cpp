// EstimatorCore: the time-differenced carrier-phase factors between consecutive keyframes.
#include <cmath>

#include "estimator_core.h"

namespace rfgo::estimator::internal {
namespace {

// sigma_phase of one measurement (CarrierPhaseOptions): max(a, receiver std)^2 + (b / sin E)^2.
double carrierPhaseSigmaM(const CarrierPhaseOptions& options, const GnssMeasurement& measurement) {
  double constant_m = options.constant_std_m;
  const double receiver_std_m = measurement.carrier_phase.phase_std_cycles * measurement.carrier_phase.wavelengthM();
  if (options.use_receiver_std && std::isfinite(receiver_std_m)) constant_m = std::max(constant_m, receiver_std_m);
  const double sine = std::max(std::sin(measurement.elevation_rad), 0.1);
  const double elevation_m = options.elevation_std_m / sine;
  return std::sqrt(constant_m * constant_m + elevation_m * elevation_m);
}

const UsedSignal* findSignal(const Keyframe& keyframe, const gnss::SatelliteId& satellite) {
  for (const UsedSignal& signal : keyframe.signals) {
    if (signal.measurement.satellite == satellite) return &signal;
  }
  return nullptr;
}

}  // namespace

void EstimatorCore::attachCarrierPhaseLinks(const Keyframe& previous, Keyframe* keyframe, EpochSolution* solution) const {
  const CarrierPhaseOptions& options = options_.carrier_phase;
  // Not with the online time offset: the TDCP factors would see the state unshifted and pull the offset to 0.
  if (!options.enabled || options_.loosely_coupled.enabled || options_.time_offset_estimation.enabled) return;
  const double interval_s = keyframe->time - previous.time;
  for (const UsedSignal& current : keyframe->signals) {
    const UsedSignal* before = findSignal(previous, current.measurement.satellite);
    // The clock must be continuous: a receiver clock step cuts the pair as it cuts the clock random walk.
    if (!before || before->clock_index != current.clock_index || keyframe->clock_reset[current.clock_index]) continue;
    const gnss::PhaseContinuity continuity = gnss::checkPhaseContinuity(
        before->measurement.carrier_phase, current.measurement.carrier_phase, interval_s, options.cycle_slips);
    if (gnss::isCycleSlip(continuity)) ++solution->cycle_slips_detected;
    solution->residuals.at(current.report_index).carrier_phase_continuity = gnss::phaseContinuityName(continuity);
    if (continuity != gnss::PhaseContinuity::kContinuous || !before->measurement.hasCarrierPhase() ||
        !current.measurement.hasCarrierPhase()) {
      continue;
    }
    const double sigma_i = carrierPhaseSigmaM(options, before->measurement);
    const double sigma_j = carrierPhaseSigmaM(options, current.measurement);
    CarrierPhaseLink link;
    link.clock_index = current.clock_index;
    link.report_index = current.report_index;
    link.factor = std::make_unique<TimeDifferencedCarrierPhaseFactor>(
        before->measurement, current.measurement, *frame_, options_.antenna_lever_arm_body_m,
        std::sqrt(sigma_i * sigma_i + sigma_j * sigma_j));
    if (link.factor->leverArmIsZero()) {
      link.body_origin_factor = std::make_unique<BodyOriginTimeDifferencedCarrierPhaseFactor>(link.factor.get());
    }
    keyframe->carrier_phase_links.push_back(std::move(link));
  }
  solution->carrier_phases_used = static_cast<int>(keyframe->carrier_phase_links.size());
}

void EstimatorCore::reportNewestCarrierPhases(EpochSolution* solution) const {
  if (window_.size() < 2) return;
  const Keyframe& newest = *window_.back();
  const KeyframeBlocks& previous = window_[window_.size() - 2]->blocks;
  const KeyframeBlocks& current = newest.blocks;
  for (const CarrierPhaseLink& link : newest.carrier_phase_links) {
    SatelliteResidualReport& report = solution->residuals.at(link.report_index);
    report.carrier_phase_residual_m = link.factor->residualMetres(
        previous.position_enu_m, previous.orientation_xyzw, &previous.clock_bias_m[link.clock_index],
        current.position_enu_m, current.orientation_xyzw, &current.clock_bias_m[link.clock_index]);
    report.carrier_phase_sigma_m = link.factor->sigmaM();
    const double whitened = report.carrier_phase_residual_m / report.carrier_phase_sigma_m;
    report.carrier_phase_robust_weight = robust::relativeWeight(carrier_phase_loss_, whitened * whitened);
  }
}

}  // namespace rfgo::estimator::internal
