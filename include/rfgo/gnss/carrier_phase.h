#pragma once
/// @file carrier_phase.h
/// Carrier phase of one satellite at one epoch, and the checks that decide whether the phase of two epochs
/// is continuous (no cycle slip), so that their difference measures the change of range.
///
/// Sign convention (RINEX, u-blox RAWX): the phase in cycles grows with the range, lambda phi ~ P - 2 I.
/// Carrier-phase model, with N the integer ambiguity and lambda = c / f:
///   lambda phi = rho + c dt_rx - c dt_sat - I + T + lambda N + noise
/// Between two epochs of continuous lock N cancels, and so does every constant bias.
///
/// Continuity checks, in this order (checkPhaseContinuity):
///   - the signal is the same (code and carrier frequency) and both epochs have a phase;
///   - the epochs are at most maximum_interval_s apart;
///   - the loss-of-lock indicator (RINEX LLI bit 0; for u-blox RAWX set by the decoder when the lock time
///     restarted or went down, or the half-cycle correction changed) is clear at the later epoch;
///   - neither phase has an unresolved half-cycle ambiguity (LLI bit 1), only when reject_half_cycle_ambiguous;
///   - Doppler: the measured phase change agrees with the mean Doppler of the two epochs times the interval,
///       | lambda (phi_j - phi_i) + lambda (D_i + D_j) / 2 dt |  <=  doppler_floor_m + doppler_rate_m_per_s dt
///     (D > 0 approaching, so the range falls at lambda D per second);
///   - with a phase on a second carrier: the geometry-free combination lambda_1 phi_1 - lambda_2 phi_2 changes
///     by at most geometry_free_threshold_m, and the Melbourne-Wuebbena combination by at most
///     melbourne_wubbena_threshold_cycles wide-lane cycles.

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace rfgo::gnss {

/// The phase of the satellite's primary signal (the one of its pseudorange), and of one signal on another
/// carrier when the receiver tracks one. Missing values are NaN.
struct CarrierPhaseSample {
  std::string signal_code;                   ///< RINEX code of the primary signal
  double frequency_hz = 0.0;                 ///< its carrier [Hz] (GLONASS FDMA: of the satellite's channel)
  double phase_cycles = std::numeric_limits<double>::quiet_NaN();
  double phase_std_cycles = std::numeric_limits<double>::quiet_NaN();  ///< receiver-reported 1-sigma, NaN if none
  double pseudorange_m = std::numeric_limits<double>::quiet_NaN();
  double doppler_hz = std::numeric_limits<double>::quiet_NaN();
  std::uint8_t loss_of_lock_flags = 0;       ///< LossOfLockBits (observation.h)

  std::string second_signal_code;            ///< the other carrier's signal, empty if none
  double second_frequency_hz = 0.0;
  double second_phase_cycles = std::numeric_limits<double>::quiet_NaN();
  double second_pseudorange_m = std::numeric_limits<double>::quiet_NaN();
  std::uint8_t second_loss_of_lock_flags = 0;

  bool hasPhase() const { return std::isfinite(phase_cycles) && phase_cycles != 0.0 && frequency_hz > 0.0; }
  bool hasSecondPhase() const {
    return std::isfinite(second_phase_cycles) && second_phase_cycles != 0.0 && second_frequency_hz > 0.0 &&
           std::abs(second_frequency_hz - frequency_hz) > 1e6;
  }
  double wavelengthM() const;
};

/// Thresholds of the continuity checks (file comment). Defaults: a Doppler of ~0.1 m/s integrated over the
/// interval, RTKLIB's geometry-free threshold, and a wide-lane jump several times the code noise of a
/// mass-market receiver.
struct CycleSlipOptions {
  bool use_loss_of_lock_indicator = true;   ///< the receiver's LLI bit
  /// No pair when either phase has an unresolved half cycle (LLI bit 1). Default false: while unresolved the
  /// half cycle is constant and cancels in the difference; receivers flag its later correction as a slip
  /// (u-blox: the sub-half-cycle bit changes, which rfgo's RAWX decoder and RTKLIB turn into the LLI bit 0).
  bool reject_half_cycle_ambiguous = false;
  double doppler_floor_m = 0.25;            ///< Doppler check: allowed mismatch at dt -> 0 [m]
  double doppler_rate_m_per_s = 0.5;        ///< ... growing by this per second of interval [m/s]
  double geometry_free_threshold_m = 0.05;  ///< change of lambda1 phi1 - lambda2 phi2 [m]
  double melbourne_wubbena_threshold_cycles = 4.0;  ///< change of the MW combination [wide-lane cycles]
  double maximum_interval_s = 10.0;         ///< longer intervals give no pair [s]
};

/// What the continuity check of a phase pair found.
enum class PhaseContinuity : std::uint8_t {
  kContinuous,          ///< the pair is usable
  kNoPhase,             ///< an epoch has no phase
  kSignalChanged,       ///< another signal or carrier than at the previous epoch
  kIntervalTooLong,
  kLossOfLock,          ///< slip: the LLI bit
  kHalfCycleAmbiguous,  ///< a phase with an unresolved half cycle
  kDopplerMismatch,     ///< slip: phase change against the Doppler
  kGeometryFreeJump,    ///< slip: geometry-free combination
  kMelbourneWubbenaJump,  ///< slip: Melbourne-Wuebbena combination
};

/// A short name ("continuous", "loss_of_lock", "doppler_mismatch", ...).
const char* phaseContinuityName(PhaseContinuity continuity);
/// Whether the verdict is a detected cycle slip (LLI, Doppler, geometry-free or Melbourne-Wuebbena).
bool isCycleSlip(PhaseContinuity continuity);

/// The checks of the file comment between `previous` and `current`, `interval_s` apart.
PhaseContinuity checkPhaseContinuity(const CarrierPhaseSample& previous, const CarrierPhaseSample& current,
                                     double interval_s, const CycleSlipOptions& options);

/// lambda (phi_j - phi_i) + lambda (D_i + D_j) / 2 dt [m]: the phase change the Doppler does not explain
/// (NaN without a Doppler at either epoch; one Doppler is used alone when the other is missing).
double dopplerPhaseMismatchM(const CarrierPhaseSample& previous, const CarrierPhaseSample& current, double interval_s);
/// lambda_1 phi_1 - lambda_2 phi_2 [m] (NaN without a second phase).
double geometryFreePhaseM(const CarrierPhaseSample& sample);
/// Melbourne-Wuebbena combination (f1 L1 - f2 L2)/(f1 - f2) - (f1 P1 + f2 P2)/(f1 + f2) in wide-lane cycles
/// c / (f1 - f2) (NaN without both pseudoranges and phases).
double melbourneWubbenaCycles(const CarrierPhaseSample& sample);

}  // namespace rfgo::gnss
