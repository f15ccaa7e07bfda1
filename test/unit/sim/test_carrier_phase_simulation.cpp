// The simulator's carrier-phase tracking: the phase follows the range between events, and every tracking
// event (acquisition, re-acquisition after a gap, NLOS entry, random slip, half cycle) shows as documented in
// carrier_phase_simulation.h, flagged or not.
#include <gtest/gtest.h>

#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/sim/carrier_phase_simulation.h"

namespace rfgo::sim {
namespace {

constexpr double kL1 = 1575.42e6;
const double kWavelength = gnss::kSpeedOfLightMPerS / kL1;
const gnss::SatelliteId kSatellite{gnss::Constellation::kGps, 7};

CarrierPhaseSimulationOptions quiet() {
  CarrierPhaseSimulationOptions options;
  options.noise_std_m = 0.0;
  options.multipath_std_m = 0.0;
  options.nlos_entry_slip_probability = 0.0;
  options.half_cycle_probability = 0.0;
  return options;
}

double range(double t) { return 21.0e6 + 300.0 * t; }

TEST(CarrierPhaseTracker, ThePhaseFollowsTheRangeAndANewLockIsFlagged) {
  CarrierPhaseTracker tracker(quiet(), 1);
  const SimulatedCarrierPhase first = tracker.observe(kSatellite, 0.0, 1.0, SignalPath::kLineOfSight, range(0.0), kL1, 1.0);
  EXPECT_TRUE(first.new_lock);
  EXPECT_EQ(first.loss_of_lock_flags & gnss::kLossOfLock, gnss::kLossOfLock);
  double previous = first.phase_cycles;
  for (int t = 1; t <= 20; ++t) {
    const SimulatedCarrierPhase next = tracker.observe(kSatellite, t, 1.0, SignalPath::kLineOfSight, range(t), kL1, 1.0);
    EXPECT_FALSE(next.new_lock);
    EXPECT_EQ(next.loss_of_lock_flags, 0);
    EXPECT_EQ(next.slip_cycles, 0);
    EXPECT_NEAR((next.phase_cycles - previous) * kWavelength, 300.0, 1e-6);
    previous = next.phase_cycles;
  }
  // Two epochs missing (blocked): a new lock, with a new ambiguity.
  const SimulatedCarrierPhase back = tracker.observe(kSatellite, 23.0, 1.0, SignalPath::kLineOfSight, range(23.0), kL1, 1.0);
  EXPECT_TRUE(back.new_lock);
  EXPECT_EQ(back.loss_of_lock_flags & gnss::kLossOfLock, gnss::kLossOfLock);
  EXPECT_GT(std::abs((back.phase_cycles - previous) * kWavelength - 900.0), 1.0);
}

TEST(CarrierPhaseTracker, SlipsAreWholeCyclesAndFlaggedAsConfigured) {
  CarrierPhaseSimulationOptions options = quiet();
  options.cycle_slip_rate_per_s = 0.5;
  options.unflagged_slip_fraction = 0.5;
  CarrierPhaseTracker tracker(options, 3);
  double previous = tracker.observe(kSatellite, 0.0, 1.0, SignalPath::kLineOfSight, range(0.0), kL1, 1.0).phase_cycles;
  int slips = 0, flagged = 0;
  for (int t = 1; t <= 400; ++t) {
    const SimulatedCarrierPhase next = tracker.observe(kSatellite, t, 1.0, SignalPath::kLineOfSight, range(t), kL1, 1.0);
    const double jump_cycles = (next.phase_cycles - previous) - 300.0 / kWavelength;
    EXPECT_NEAR(jump_cycles, next.slip_cycles, 1e-6);
    if (next.slip_cycles != 0) {
      ++slips;
      EXPECT_LE(std::abs(next.slip_cycles), options.maximum_slip_cycles);
      if (next.loss_of_lock_flags & gnss::kLossOfLock) ++flagged;
    } else {
      EXPECT_EQ(next.loss_of_lock_flags, 0);
    }
    previous = next.phase_cycles;
  }
  // 1 - exp(-0.5) = 39 % of the epochs slip; half of the slips are flagged.
  EXPECT_NEAR(slips / 400.0, 0.39, 0.07);
  EXPECT_NEAR(static_cast<double>(flagged) / slips, 0.5, 0.12);
}

TEST(CarrierPhaseTracker, NlosEntriesSlipAndHalfCyclesAreFlaggedUntilResolved) {
  CarrierPhaseSimulationOptions options = quiet();
  options.nlos_entry_slip_probability = 1.0;
  options.half_cycle_probability = 1.0;
  options.half_cycle_resolution_s = 3.0;
  CarrierPhaseTracker tracker(options, 5);
  const SimulatedCarrierPhase first = tracker.observe(kSatellite, 0.0, 1.0, SignalPath::kLineOfSight, range(0.0), kL1, 1.0);
  EXPECT_EQ(first.loss_of_lock_flags, gnss::kLossOfLock | gnss::kHalfCycleAmbiguity);
  double previous = first.phase_cycles;
  for (int t = 1; t <= 2; ++t) {
    const SimulatedCarrierPhase next = tracker.observe(kSatellite, t, 1.0, SignalPath::kLineOfSight, range(t), kL1, 1.0);
    EXPECT_EQ(next.loss_of_lock_flags, gnss::kHalfCycleAmbiguity);
    previous = next.phase_cycles;
  }
  // Resolved at 3 s: the half cycle leaves the phase, and the receiver flags the correction.
  const SimulatedCarrierPhase resolved = tracker.observe(kSatellite, 3.0, 1.0, SignalPath::kLineOfSight, range(3.0), kL1, 1.0);
  EXPECT_EQ(resolved.loss_of_lock_flags, gnss::kLossOfLock);
  EXPECT_NEAR((resolved.phase_cycles - previous) - 300.0 / kWavelength, -0.5, 1e-6);
  const SimulatedCarrierPhase nlos = tracker.observe(kSatellite, 4.0, 1.0, SignalPath::kNonLineOfSight, range(4.0), kL1, 1.0);
  EXPECT_NE(nlos.slip_cycles, 0);
  EXPECT_EQ(nlos.loss_of_lock_flags, gnss::kLossOfLock);
  const SimulatedCarrierPhase still_nlos =
      tracker.observe(kSatellite, 5.0, 1.0, SignalPath::kNonLineOfSight, range(5.0), kL1, 1.0);
  EXPECT_EQ(still_nlos.slip_cycles, 0);  // only the entry slips
}

}  // namespace
}  // namespace rfgo::sim
