// Carrier-phase continuity: every check of carrier_phase.h refuses the slip it is for and passes a clean pair,
// on phases built from a known range change.
#include <gtest/gtest.h>

#include "rfgo/gnss/carrier_phase.h"
#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/gnss/observation_model.h"

namespace rfgo::gnss {
namespace {

constexpr double kL1 = 1575.42e6, kL2 = 1227.60e6;

// A GPS satellite whose range grows at `range_rate` m/s from 22 000 km, with L1 and L2 phases and codes and
// an ionosphere delay `ionosphere_l1_m` at time t [s].
CarrierPhaseSample sampleAt(double t, double range_rate = -350.0, double ionosphere_l1_m = 3.0, bool dual = true) {
  const double range = 22.0e6 + range_rate * t;
  const double ionosphere_l2 = ionosphere_l1_m * (kL1 / kL2) * (kL1 / kL2);
  CarrierPhaseSample sample;
  sample.signal_code = "1C";
  sample.frequency_hz = kL1;
  sample.phase_cycles = (range - ionosphere_l1_m) / (kSpeedOfLightMPerS / kL1) + 1000.0;
  sample.pseudorange_m = range + ionosphere_l1_m;
  sample.doppler_hz = dopplerFromRangeRateHz(range_rate, kL1);
  if (dual) {
    sample.second_signal_code = "2W";
    sample.second_frequency_hz = kL2;
    sample.second_phase_cycles = (range - ionosphere_l2) / (kSpeedOfLightMPerS / kL2) - 500.0;
    sample.second_pseudorange_m = range + ionosphere_l2;
  }
  return sample;
}

const CycleSlipOptions kDefaults;

TEST(CarrierPhaseContinuity, AContinuousPairPasses) {
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), sampleAt(1.0), 1.0, kDefaults), PhaseContinuity::kContinuous);
  EXPECT_NEAR(dopplerPhaseMismatchM(sampleAt(0.0), sampleAt(1.0), 1.0), 0.0, 1e-6);
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0, -350.0, 3.0, false), sampleAt(1.0, -350.0, 3.0, false), 1.0, kDefaults),
            PhaseContinuity::kContinuous);
}

TEST(CarrierPhaseContinuity, TheLossOfLockBitRefusesThePair) {
  CarrierPhaseSample after = sampleAt(1.0);
  after.loss_of_lock_flags = kLossOfLock;
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), after, 1.0, kDefaults), PhaseContinuity::kLossOfLock);
  EXPECT_TRUE(isCycleSlip(PhaseContinuity::kLossOfLock));
  CycleSlipOptions ignore_indicator;
  ignore_indicator.use_loss_of_lock_indicator = false;
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), after, 1.0, ignore_indicator), PhaseContinuity::kContinuous);
}

TEST(CarrierPhaseContinuity, AnUnflaggedSlipIsCaughtByTheDopplerCheck) {
  CarrierPhaseSample after = sampleAt(1.0, -350.0, 3.0, false);
  after.phase_cycles += 7.0;  // 1.33 m, no LLI
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0, -350.0, 3.0, false), after, 1.0, kDefaults), PhaseContinuity::kDopplerMismatch);
  EXPECT_NEAR(dopplerPhaseMismatchM(sampleAt(0.0, -350.0, 3.0, false), after, 1.0), 7.0 * kSpeedOfLightMPerS / kL1, 1e-6);
  // A range-rate change of 0.3 m/s over the second (acceleration) stays inside the threshold of 0.75 m.
  CarrierPhaseSample accelerating = sampleAt(1.0, -350.0, 3.0, false);
  accelerating.doppler_hz = dopplerFromRangeRateHz(-349.4, kL1);
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0, -350.0, 3.0, false), accelerating, 1.0, kDefaults),
            PhaseContinuity::kContinuous);
}

TEST(CarrierPhaseContinuity, OneCycleOnOneCarrierIsCaughtByTheGeometryFreeCheck) {
  CarrierPhaseSample after = sampleAt(1.0);
  after.phase_cycles += 1.0;  // 19 cm: below the Doppler threshold
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), after, 1.0, kDefaults), PhaseContinuity::kGeometryFreeJump);
  // The ionosphere changing by 1 cm in a second (L1) is no slip.
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), sampleAt(1.0, -350.0, 3.01), 1.0, kDefaults), PhaseContinuity::kContinuous);
}

TEST(CarrierPhaseContinuity, EqualSlipsOnBothCarriersAreCaughtByTheMelbourneWuebbenaCheck) {
  // Slips of 77 and 60 cycles keep the geometry-free combination within 1 cm (77 l1 - 60 l2 = 0.0057 m),
  // but move the wide lane by 17 cycles. (The Doppler check would see them too: turned off here.)
  CarrierPhaseSample after = sampleAt(1.0);
  after.phase_cycles += 77.0;
  after.second_phase_cycles += 60.0;
  CycleSlipOptions without_doppler;
  without_doppler.doppler_floor_m = 1e6;
  EXPECT_LT(std::abs(geometryFreePhaseM(after) - geometryFreePhaseM(sampleAt(1.0))), 0.01);
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), after, 1.0, without_doppler), PhaseContinuity::kMelbourneWubbenaJump);
  EXPECT_NEAR(melbourneWubbenaCycles(after) - melbourneWubbenaCycles(sampleAt(1.0)), 17.0, 1e-6);
}

TEST(CarrierPhaseContinuity, HalfCyclesSignalsAndIntervals) {
  CarrierPhaseSample half = sampleAt(1.0);
  half.loss_of_lock_flags = kHalfCycleAmbiguity;
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), half, 1.0, kDefaults), PhaseContinuity::kContinuous);  // constant
  CycleSlipOptions strict;
  strict.reject_half_cycle_ambiguous = true;
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), half, 1.0, strict), PhaseContinuity::kHalfCycleAmbiguous);
  EXPECT_FALSE(isCycleSlip(PhaseContinuity::kHalfCycleAmbiguous));

  CarrierPhaseSample other_signal = sampleAt(1.0);
  other_signal.signal_code = "1X";
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), other_signal, 1.0, kDefaults), PhaseContinuity::kSignalChanged);
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), sampleAt(20.0), 20.0, kDefaults), PhaseContinuity::kIntervalTooLong);
  CarrierPhaseSample no_phase = sampleAt(1.0);
  no_phase.phase_cycles = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(checkPhaseContinuity(sampleAt(0.0), no_phase, 1.0, kDefaults), PhaseContinuity::kNoPhase);
  EXPECT_STREQ(phaseContinuityName(PhaseContinuity::kDopplerMismatch), "doppler_mismatch");
}

TEST(CorrectedCarrierPhase, RemovesTheSatelliteClockAndTheDelaysWithThePhaseSigns) {
  const double wavelength = kSpeedOfLightMPerS / kL1;
  // lambda phi = rho + c dt_rx - c dt_sat - I + T  =>  corrected = rho + c dt_rx.
  const double rho = 21.0e6, receiver_clock_m = 150.0, satellite_clock_s = 2e-4, ionosphere = 4.0, troposphere = 2.5;
  const double phase_cycles = (rho + receiver_clock_m - kSpeedOfLightMPerS * satellite_clock_s - ionosphere + troposphere) /
                              wavelength;
  EXPECT_NEAR(correctedCarrierPhaseM(phase_cycles, kL1, satellite_clock_s, ionosphere, troposphere), rho + receiver_clock_m,
              1e-6);
}

}  // namespace
}  // namespace rfgo::gnss
