#include "rfgo/gnss/carrier_phase.h"

#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/observation.h"

namespace rfgo::gnss {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool sameSignal(const CarrierPhaseSample& a, const CarrierPhaseSample& b) {
  return a.signal_code == b.signal_code && std::abs(a.frequency_hz - b.frequency_hz) < 1.0;
}

bool sameSecondSignal(const CarrierPhaseSample& a, const CarrierPhaseSample& b) {
  return a.hasSecondPhase() && b.hasSecondPhase() && a.second_signal_code == b.second_signal_code &&
         std::abs(a.second_frequency_hz - b.second_frequency_hz) < 1.0;
}

// The dual-frequency checks; kContinuous when there is no second carrier at both epochs.
PhaseContinuity checkSecondCarrier(const CarrierPhaseSample& previous, const CarrierPhaseSample& current,
                                   const CycleSlipOptions& options) {
  if (!sameSecondSignal(previous, current)) return PhaseContinuity::kContinuous;
  if (options.use_loss_of_lock_indicator && (current.second_loss_of_lock_flags & kLossOfLock) != 0) {
    return PhaseContinuity::kLossOfLock;
  }
  const double geometry_free_change = geometryFreePhaseM(current) - geometryFreePhaseM(previous);
  if (std::abs(geometry_free_change) > options.geometry_free_threshold_m) return PhaseContinuity::kGeometryFreeJump;
  const double wide_lane_change = melbourneWubbenaCycles(current) - melbourneWubbenaCycles(previous);
  if (std::isfinite(wide_lane_change) && std::abs(wide_lane_change) > options.melbourne_wubbena_threshold_cycles) {
    return PhaseContinuity::kMelbourneWubbenaJump;
  }
  return PhaseContinuity::kContinuous;
}

}  // namespace

double CarrierPhaseSample::wavelengthM() const { return frequency_hz > 0.0 ? kSpeedOfLightMPerS / frequency_hz : kNaN; }

const char* phaseContinuityName(PhaseContinuity continuity) {
  switch (continuity) {
    case PhaseContinuity::kContinuous: return "continuous";
    case PhaseContinuity::kNoPhase: return "no_phase";
    case PhaseContinuity::kSignalChanged: return "signal_changed";
    case PhaseContinuity::kIntervalTooLong: return "interval_too_long";
    case PhaseContinuity::kLossOfLock: return "loss_of_lock";
    case PhaseContinuity::kHalfCycleAmbiguous: return "half_cycle_ambiguous";
    case PhaseContinuity::kDopplerMismatch: return "doppler_mismatch";
    case PhaseContinuity::kGeometryFreeJump: return "geometry_free_jump";
    case PhaseContinuity::kMelbourneWubbenaJump: return "melbourne_wubbena_jump";
  }
  return "unknown";
}

bool isCycleSlip(PhaseContinuity continuity) {
  return continuity == PhaseContinuity::kLossOfLock || continuity == PhaseContinuity::kDopplerMismatch ||
         continuity == PhaseContinuity::kGeometryFreeJump || continuity == PhaseContinuity::kMelbourneWubbenaJump;
}

PhaseContinuity checkPhaseContinuity(const CarrierPhaseSample& previous, const CarrierPhaseSample& current,
                                     double interval_s, const CycleSlipOptions& options) {
  if (!previous.hasPhase() || !current.hasPhase()) return PhaseContinuity::kNoPhase;
  if (!sameSignal(previous, current)) return PhaseContinuity::kSignalChanged;
  if (!(interval_s > 0.0) || interval_s > options.maximum_interval_s) return PhaseContinuity::kIntervalTooLong;
  if (options.use_loss_of_lock_indicator && (current.loss_of_lock_flags & kLossOfLock) != 0) {
    return PhaseContinuity::kLossOfLock;
  }
  const bool half_cycle = ((previous.loss_of_lock_flags | current.loss_of_lock_flags) & kHalfCycleAmbiguity) != 0;
  if (options.reject_half_cycle_ambiguous && half_cycle) return PhaseContinuity::kHalfCycleAmbiguous;
  const double mismatch_m = dopplerPhaseMismatchM(previous, current, interval_s);
  if (std::isfinite(mismatch_m) &&
      std::abs(mismatch_m) > options.doppler_floor_m + options.doppler_rate_m_per_s * interval_s) {
    return PhaseContinuity::kDopplerMismatch;
  }
  return checkSecondCarrier(previous, current, options);
}

double dopplerPhaseMismatchM(const CarrierPhaseSample& previous, const CarrierPhaseSample& current, double interval_s) {
  const bool previous_has = std::isfinite(previous.doppler_hz), current_has = std::isfinite(current.doppler_hz);
  if (!previous_has && !current_has) return kNaN;
  const double mean_doppler_hz = previous_has && current_has ? 0.5 * (previous.doppler_hz + current.doppler_hz)
                                 : previous_has              ? previous.doppler_hz
                                                             : current.doppler_hz;
  const double wavelength_m = current.wavelengthM();
  return wavelength_m * (current.phase_cycles - previous.phase_cycles) + wavelength_m * mean_doppler_hz * interval_s;
}

double geometryFreePhaseM(const CarrierPhaseSample& sample) {
  if (!sample.hasPhase() || !sample.hasSecondPhase()) return kNaN;
  return sample.wavelengthM() * sample.phase_cycles -
         kSpeedOfLightMPerS / sample.second_frequency_hz * sample.second_phase_cycles;
}

double melbourneWubbenaCycles(const CarrierPhaseSample& sample) {
  if (!sample.hasPhase() || !sample.hasSecondPhase() || !std::isfinite(sample.pseudorange_m) ||
      !std::isfinite(sample.second_pseudorange_m)) {
    return kNaN;
  }
  const double f1 = sample.frequency_hz, f2 = sample.second_frequency_hz;
  const double wide_lane_phase_m =
      kSpeedOfLightMPerS * (sample.phase_cycles - sample.second_phase_cycles) / (f1 - f2);  // (f1 L1 - f2 L2)/(f1 - f2)
  const double narrow_lane_code_m = (f1 * sample.pseudorange_m + f2 * sample.second_pseudorange_m) / (f1 + f2);
  const double wide_lane_wavelength_m = kSpeedOfLightMPerS / (f1 - f2);
  return (wide_lane_phase_m - narrow_lane_code_m) / wide_lane_wavelength_m;
}

}  // namespace rfgo::gnss
