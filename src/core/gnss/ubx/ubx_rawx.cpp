// UBX-RXM-RAWX to ObservationEpoch (see ubx_rawx.h).
#include "rfgo/gnss/ubx/ubx_rawx.h"

#include <cmath>

#include "rfgo/gnss/ubx/ubx_signal_map.h"
#include "ubx_bytes.h"

namespace rfgo::gnss::ubx {

namespace {
constexpr std::size_t kHeaderBytes = 16;
constexpr std::size_t kMeasurementBytes = 32;
constexpr double kNoPhaseCycles = -0.5;  // the receiver's "phase not available" value

enum TrackingStatusBits : std::uint8_t {
  kPseudorangeValid = 1,
  kCarrierPhaseValid = 2,
  kHalfCycleValid = 4,
  kSubHalfCycle = 8,
};
}  // namespace

UbxRawxParser::UbxRawxParser(const UbxRawxOptions& options) : options_(options) {}

bool UbxRawxParser::parse(const std::vector<std::uint8_t>& payload, ObservationEpoch* epoch, UbxRawxEpochInfo* info,
                          std::string* error) {
  using namespace bytes;
  if (payload.size() < kHeaderBytes) {
    *error = "RXM-RAWX/header: payload of " + std::to_string(payload.size()) + " bytes, shorter than 16";
    return false;
  }
  const std::uint8_t* p = payload.data();
  *info = UbxRawxEpochInfo();
  info->receiver_time_of_week_s = r8(p);
  info->gps_week = u2(p + 8);
  info->leap_seconds = i1(p + 10);
  info->measurements = u1(p + 11);
  info->leap_seconds_valid = (u1(p + 12) & 1) != 0;
  info->clock_reset = (u1(p + 12) & 2) != 0;
  if (payload.size() < kHeaderBytes + kMeasurementBytes * static_cast<std::size_t>(info->measurements)) {
    *error = "RXM-RAWX/numMeas: " + std::to_string(info->measurements) + " measurements need " +
             std::to_string(kHeaderBytes + kMeasurementBytes * info->measurements) + " bytes, payload has " +
             std::to_string(payload.size());
    return false;
  }
  if (!std::isfinite(info->receiver_time_of_week_s) || info->receiver_time_of_week_s < 0.0 ||
      info->receiver_time_of_week_s >= kSecondsPerWeek + 1.0 || info->gps_week < 1024) {
    *error = "RXM-RAWX/rcvTow,week: implausible receiver time (week " + std::to_string(info->gps_week) + ", tow " +
             std::to_string(info->receiver_time_of_week_s) + " s)";
    return false;
  }
  *epoch = ObservationEpoch();
  epoch->time = GnssTime::fromGpsWeekSeconds(info->gps_week, info->receiver_time_of_week_s);
  epoch->receiver_time_system = TimeSystem::kGps;
  epoch->epoch_flag = 0;
  for (int m = 0; m < info->measurements; ++m) {
    const std::uint8_t* q = p + kHeaderBytes + kMeasurementBytes * static_cast<std::size_t>(m);
    const int gnss_id = u1(q + 20), sv_id = u1(q + 21), sig_id = u1(q + 22), freq_id = u1(q + 23);
    const std::optional<SatelliteId> satellite = satelliteFromUbx(gnss_id, sv_id);
    const std::string code = signalCodeFromUbx(gnss_id, sig_id);
    if (!satellite || code.empty()) {
      ++info->unknown_signals;
      continue;
    }
    const double pseudorange_m = r8(q);
    const double phase_cycles = r8(q + 8);
    const double doppler_hz = r4(q + 16);
    const double lock_time_s = 1e-3 * u2(q + 24);
    const int cn0 = u1(q + 26);
    const int pseudorange_std_index = u1(q + 27) & 0x0F;
    const int phase_std_index = u1(q + 28) & 0x0F;
    const int doppler_std_index = u1(q + 29) & 0x0F;
    const std::uint8_t tracking = u1(q + 30);

    SignalObservation signal;
    signal.code = code;
    if ((tracking & kPseudorangeValid) != 0 && std::isfinite(pseudorange_m) && pseudorange_m != 0.0) {
      signal.pseudorange_m = pseudorange_m;
      signal.pseudorange_std_m = 0.01 * std::ldexp(1.0, pseudorange_std_index);
    }
    if ((tracking & kCarrierPhaseValid) != 0 && phase_cycles != kNoPhaseCycles && std::isfinite(phase_cycles) &&
        phase_cycles != 0.0 && phase_std_index <= options_.max_phase_std_index) {
      signal.carrier_phase_cycles = phase_cycles;
      signal.carrier_phase_std_cycles = 0.004 * phase_std_index;  // cpStdev: 0.004 cycles per unit
    }
    if (std::isfinite(doppler_hz)) {
      signal.doppler_hz = doppler_hz;
      signal.doppler_std_hz = 0.002 * std::ldexp(1.0, doppler_std_index);
    }
    if (cn0 > 0) signal.cn0_dbhz = cn0;

    // Loss of lock: new signal, lock time restarted, or the half-cycle correction state changed.
    const bool sub_half_cycle = (tracking & kSubHalfCycle) != 0;
    const auto key = std::make_tuple(static_cast<int>(satellite->constellation), satellite->prn, code);
    const auto previous = lock_states_.find(key);
    const bool slip = previous == lock_states_.end() || lock_time_s == 0.0 ||
                      lock_time_s < previous->second.lock_time_s || sub_half_cycle != previous->second.sub_half_cycle;
    lock_states_[key] = LockState{lock_time_s, sub_half_cycle};
    if (slip) signal.loss_of_lock_flags |= kLossOfLock;
    if ((tracking & kHalfCycleValid) == 0) signal.loss_of_lock_flags |= kHalfCycleAmbiguity;

    SatelliteObservation* target = nullptr;
    for (SatelliteObservation& existing : epoch->satellites) {
      if (existing.satellite == *satellite) target = &existing;
    }
    if (target == nullptr) {
      epoch->satellites.emplace_back();
      target = &epoch->satellites.back();
      target->satellite = *satellite;
      if (satellite->constellation == Constellation::kGlonass) target->glonass_frequency_channel = freq_id - 7;
    }
    target->signals.push_back(std::move(signal));
  }
  return true;
}

}  // namespace rfgo::gnss::ubx
