#include "rfgo/sim/carrier_phase_simulation.h"

#include <cmath>

#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/observation.h"

namespace rfgo::sim {

CarrierPhaseTracker::CarrierPhaseTracker(const CarrierPhaseSimulationOptions& options, std::uint64_t seed)
    : options_(options), random_(seed * 1000003u + 3u) {}

int CarrierPhaseTracker::slipCycles() {
  std::uniform_int_distribution<int> size(1, std::max(1, options_.maximum_slip_cycles));
  std::bernoulli_distribution negative(0.5);
  return negative(random_) ? -size(random_) : size(random_);
}

SimulatedCarrierPhase CarrierPhaseTracker::observe(const gnss::SatelliteId& satellite, double time_s, double interval_s,
                                                   SignalPath path, double phase_range_m, double frequency_hz,
                                                   double noise_scale) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  SimulatedCarrierPhase out;
  Lock& lock = locks_[satellite];
  const double dt = time_s - lock.last_time_s;
  out.new_lock = !(dt <= 1.5 * interval_s);
  if (out.new_lock) {
    lock.ambiguity_cycles = std::floor(uniform(random_) * 2e6) - 1e6;
    lock.half_cycle_until_s = uniform(random_) < options_.half_cycle_probability
                                  ? time_s + options_.half_cycle_resolution_s
                                  : -1e300;
    lock.multipath_unit = normal(random_);
    out.loss_of_lock_flags |= gnss::kLossOfLock;
  } else {
    const bool nlos_entry = path == SignalPath::kNonLineOfSight && lock.last_path != SignalPath::kNonLineOfSight;
    const double random_slip_probability = 1.0 - std::exp(-options_.cycle_slip_rate_per_s * dt);
    const bool slips = (nlos_entry && uniform(random_) < options_.nlos_entry_slip_probability) ||
                       uniform(random_) < random_slip_probability;
    if (slips) {
      out.slip_cycles = slipCycles();
      lock.ambiguity_cycles += out.slip_cycles;
      if (uniform(random_) >= options_.unflagged_slip_fraction) out.loss_of_lock_flags |= gnss::kLossOfLock;
    }
    // The half cycle resolved since the last epoch: the receiver corrects the phase and flags it.
    if (lock.half_cycle_until_s > time_s - dt && lock.half_cycle_until_s <= time_s) out.loss_of_lock_flags |= gnss::kLossOfLock;
    const double phi = std::exp(-dt / options_.multipath_time_s);
    lock.multipath_unit = phi * lock.multipath_unit + std::sqrt(1.0 - phi * phi) * normal(random_);
  }
  const bool half_cycle = time_s < lock.half_cycle_until_s;
  if (half_cycle) out.loss_of_lock_flags |= gnss::kHalfCycleAmbiguity;
  lock.last_time_s = time_s;
  lock.last_path = path;
  out.multipath_m = options_.multipath_std_m * lock.multipath_unit;
  out.noise_m = options_.noise_std_m * noise_scale * normal(random_);
  const double wavelength_m = gnss::kSpeedOfLightMPerS / frequency_hz;
  out.phase_cycles = (phase_range_m + out.multipath_m + out.noise_m) / wavelength_m + lock.ambiguity_cycles +
                     (half_cycle ? 0.5 : 0.0);
  return out;
}

}  // namespace rfgo::sim
