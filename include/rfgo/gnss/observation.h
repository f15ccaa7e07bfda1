#pragma once
/// @file observation.h
/// Raw GNSS observations of one receiver epoch, as read from RINEX or converted from GnssEpoch.msg.
/// Values are raw: no correction is applied. A measurement that is absent is NaN.

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rfgo/gnss/gnss_time.h"
#include "rfgo/gnss/precomputed_satellite.h"
#include "rfgo/gnss/satellite_id.h"

namespace rfgo::gnss {

constexpr double kNotAvailable = std::numeric_limits<double>::quiet_NaN();

/// Loss-of-lock indicator bits (RINEX LLI).
enum LossOfLockBits : std::uint8_t {
  kLossOfLock = 1,        ///< lock lost since the previous epoch: possible cycle slip
  kHalfCycleAmbiguity = 2,
  kBocTracking = 4,       ///< Galileo BOC tracking of an MBOC signal
};

/// One signal (RINEX 3 code such as "1C") of one satellite.
struct SignalObservation {
  std::string code;                        ///< RINEX 3 band + attribute, e.g. "1C", "2I", "5Q"
  double pseudorange_m = kNotAvailable;    ///< [m]
  double carrier_phase_cycles = kNotAvailable;  ///< [cycles]
  double doppler_hz = kNotAvailable;       ///< [Hz], positive when approaching
  double cn0_dbhz = kNotAvailable;         ///< [dB-Hz]
  double pseudorange_std_m = kNotAvailable;     ///< receiver-reported 1-sigma [m], NaN if not given
  double doppler_std_hz = kNotAvailable;        ///< receiver-reported 1-sigma [Hz], NaN if not given
  double carrier_phase_std_cycles = kNotAvailable;  ///< receiver-reported 1-sigma [cycles], NaN if not given
  std::uint8_t loss_of_lock_flags = 0;     ///< LossOfLockBits of the phase observation
  int signal_strength_indicator = 0;       ///< RINEX SSI 1..9 of the pseudorange, 0 if not given

  bool hasPseudorange() const { return std::isfinite(pseudorange_m) && pseudorange_m != 0.0; }
  bool hasDoppler() const { return std::isfinite(doppler_hz); }
  bool hasCarrierPhase() const { return std::isfinite(carrier_phase_cycles) && carrier_phase_cycles != 0.0; }
  bool hasCn0() const { return std::isfinite(cn0_dbhz); }
};

/// All signals of one satellite at one epoch.
struct SatelliteObservation {
  SatelliteId satellite;
  int glonass_frequency_channel = 0;   ///< k in [-7, 6] for GLONASS (from the nav data or GLONASS SLOT / FRQ #)
  std::vector<SignalObservation> signals;
  /// The satellite state computed by another tool (precomputed_satellite.h); when set, no ephemeris is needed.
  std::optional<PrecomputedSatelliteState> precomputed;

  /// The signal with the given code, or nullptr.
  const SignalObservation* findSignal(const std::string& code) const {
    for (const SignalObservation& signal : signals) {
      if (signal.code == code) return &signal;
    }
    return nullptr;
  }
};

/// One receiver epoch.
struct ObservationEpoch {
  GnssTime time;                          ///< reception time, converted to GPST
  TimeSystem receiver_time_system = TimeSystem::kGps;  ///< the system the epoch was stamped in
  int epoch_flag = 0;                     ///< RINEX epoch flag (0 OK, 1 power failure, 6 cycle slips)
  double receiver_clock_offset_s = kNotAvailable;      ///< as reported in the epoch record [s]
  std::vector<SatelliteObservation> satellites;
};

}  // namespace rfgo::gnss
