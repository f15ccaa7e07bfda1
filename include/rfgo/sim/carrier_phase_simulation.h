#pragma once
/// @file carrier_phase_simulation.h
/// The carrier phase of the simulated receiver (gnss_simulator.h), with the tracking events that break it:
///
///   lambda phi = rho + [NLOS extra path] + b - c dt_sat - I + T + e_eph + m_phi + n_phi + lambda (N + S + H)
///
/// the same range, clocks, ionosphere (with the opposite sign: the phase is advanced), troposphere and
/// orbit error as the pseudorange, a phase multipath m_phi (first-order Gauss-Markov, centimetres), white
/// noise n_phi scaled by C/N0 like the code's, a random integer ambiguity N per lock, the sum S of the cycle
/// slips of the lock, and H = 1/2 while a half-cycle ambiguity is unresolved.
/// Tracking events, each a new lock or a slip of a random integer number of cycles:
///  - acquisition or re-acquisition (first epoch of the satellite, or after an epoch without it: blockage, a
///    signal below the tracking threshold, an outage): new N, loss-of-lock bit set; with
///    half_cycle_probability the lock starts with a half-cycle ambiguity (LLI bit 1) that is resolved after
///    half_cycle_resolution_s, which the receiver reports as a loss of lock;
///  - a line-of-sight to NLOS transition: a slip with nlos_entry_slip_probability;
///  - random slips at cycle_slip_rate_per_s per satellite.
/// A slip is flagged by the loss-of-lock bit except for a fraction unflagged_slip_fraction (the slips only a
/// Doppler or dual-frequency check can see).

#include <cstdint>
#include <map>
#include <random>

#include "rfgo/gnss/satellite_id.h"
#include "rfgo/sim/urban_canyon.h"

namespace rfgo::sim {

struct CarrierPhaseSimulationOptions {
  bool enabled = true;                    ///< write carrier phases
  double noise_std_m = 0.003;             ///< n_phi at the reference C/N0 [m]
  double multipath_std_m = 0.01;          ///< m_phi 1-sigma [m]
  double multipath_time_s = 5.0;          ///< its correlation time [s]
  double cycle_slip_rate_per_s = 0.0;     ///< random slips per satellite and second [1/s]
  double nlos_entry_slip_probability = 0.5;  ///< a slip when the signal turns NLOS
  double unflagged_slip_fraction = 0.0;   ///< slips without the loss-of-lock bit
  int maximum_slip_cycles = 50;           ///< slip sizes are uniform in +-[1, this] cycles
  double half_cycle_probability = 0.3;    ///< locks that start with a half-cycle ambiguity
  double half_cycle_resolution_s = 4.0;   ///< ... resolved this long after the acquisition [s]
};

/// The phase of one observation, and what happened to its lock at this epoch.
struct SimulatedCarrierPhase {
  double phase_cycles = 0.0;
  std::uint8_t loss_of_lock_flags = 0;    ///< gnss::LossOfLockBits as the receiver reports them
  int slip_cycles = 0;                    ///< the slip at this epoch (0: none; half-cycle resolutions excluded)
  bool new_lock = false;                  ///< acquisition or re-acquisition at this epoch
  double multipath_m = 0.0, noise_m = 0.0;
};

/// The per-satellite tracking state along a drive; one random stream of its own, so that adding phases does
/// not change the pseudoranges of a seed.
class CarrierPhaseTracker {
 public:
  CarrierPhaseTracker(const CarrierPhaseSimulationOptions& options, std::uint64_t seed);

  /// The phase of a received observation at `time_s`, epochs `interval_s` apart (called in time order).
  /// `phase_range_m`: lambda phi without ambiguity, multipath and noise [m]; `noise_scale`: the C/N0 factor.
  SimulatedCarrierPhase observe(const gnss::SatelliteId& satellite, double time_s, double interval_s, SignalPath path,
                                double phase_range_m, double frequency_hz, double noise_scale);

 private:
  struct Lock {
    double last_time_s = -1e300;
    double ambiguity_cycles = 0.0;        ///< N + S
    double half_cycle_until_s = -1e300;   ///< unresolved until then
    SignalPath last_path = SignalPath::kLineOfSight;
    double multipath_unit = 0.0;
  };
  int slipCycles();

  CarrierPhaseSimulationOptions options_;
  std::mt19937_64 random_;
  std::map<gnss::SatelliteId, Lock> locks_;
};

}  // namespace rfgo::sim
