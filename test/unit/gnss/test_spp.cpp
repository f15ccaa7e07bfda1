// Single-point positioning on exactly simulated observations from hand-constructed ephemerides. The
// Dopplers are central differences of the simulated ranges over time (synthetic_constellation.h), not the
// range-rate model under test.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <iostream>

#include "rfgo/gnss/spp.h"
#include "synthetic_constellation.h"

namespace rfgo::gnss {
namespace {

constexpr double kDeg = geodesy::kPi / 180.0;

class SppTest : public ::testing::Test {
 protected:
  void SetUp() override {
    toe_ = GnssTime::fromGpsWeekSeconds(2051, 172800.0);
    ephemerides_ = test::makeConstellation(toe_);
    for (const KeplerEphemeris& eph : ephemerides_) store_.add(eph);
    truth_.position_m = geodesy::geodeticToEcef({22.3 * kDeg, 114.18 * kDeg, 10.0});
    truth_.velocity_m_per_s = Eigen::Vector3d(3.0, -2.0, 0.5);
    truth_.true_time = toe_ + 600.0;
    options_.measurement.apply_ionosphere = false;
    options_.measurement.apply_troposphere = false;
  }
  GnssTime toe_;
  std::vector<KeplerEphemeris> ephemerides_;
  EphemerisStore store_;
  test::ReceiverTruth truth_;
  SppOptions options_;
};

TEST_F(SppTest, RecoversPositionClocksAndVelocity) {
  const ObservationEpoch epoch = test::simulateEpoch(store_, ephemerides_, truth_, 12.0 * kDeg);
  ASSERT_GE(epoch.satellites.size(), 8u);
  const SppSolution solution = solveSpp(epoch, store_, options_);
  ASSERT_TRUE(solution.valid) << solution.failure_reason;
  EXPECT_LT((solution.position_ecef_m - truth_.position_m).norm(), 1e-3);
  const double c = kSpeedOfLightMPerS;
  EXPECT_NEAR(solution.receiver_clock_m[static_cast<int>(Constellation::kGps)], c * truth_.gps_clock_s, 1e-3);
  EXPECT_NEAR(solution.receiver_clock_m[static_cast<int>(Constellation::kBeidou)],
              c * (truth_.gps_clock_s + truth_.beidou_bias_s), 1e-3);
  EXPECT_TRUE(std::isnan(solution.receiver_clock_m[static_cast<int>(Constellation::kGalileo)]));
  EXPECT_EQ(solution.clock_constellations.size(), 2u);
  EXPECT_EQ(solution.satellites_used, static_cast<int>(epoch.satellites.size()));
  for (const SppSatelliteResidual& s : solution.satellites) {
    EXPECT_TRUE(s.used);
    EXPECT_LT(std::abs(s.residual_m), 1e-3) << s.satellite.toString();
  }
  EXPECT_LT(solution.weighted_residual_sum_squares, 1e-6);
  // DOPs are consistent; the covariance is symmetric positive definite.
  EXPECT_NEAR(solution.dop.horizontal * solution.dop.horizontal + solution.dop.vertical * solution.dop.vertical,
              solution.dop.position * solution.dop.position, 1e-9);
  EXPECT_GT(solution.dop.geometric, solution.dop.position);
  EXPECT_LT((solution.position_covariance_enu_m2 - solution.position_covariance_enu_m2.transpose()).norm(), 1e-9);
  EXPECT_GT(solution.position_covariance_enu_m2.determinant(), 0.0);
  // Doppler velocity and clock drift.
  ASSERT_TRUE(solution.velocity_valid) << solution.velocity_failure_reason;
  EXPECT_LT((solution.velocity_ecef_m_per_s - truth_.velocity_m_per_s).norm(), 1e-3);
  EXPECT_NEAR(solution.clock_drift_m_per_s, c * truth_.clock_drift_s_per_s, 1e-3);
}

TEST_F(SppTest, StartsFromAnyInitialPoint) {
  const ObservationEpoch epoch = test::simulateEpoch(store_, ephemerides_, truth_, 12.0 * kDeg);
  const Eigen::Vector3d far = truth_.position_m + Eigen::Vector3d(50e3, -80e3, 30e3);
  const SppSolution solution = solveSpp(epoch, store_, options_, &far);
  ASSERT_TRUE(solution.valid);
  EXPECT_LT((solution.position_ecef_m - truth_.position_m).norm(), 1e-3);
}

TEST_F(SppTest, TooFewSatellitesGiveNoSolutionWithReason) {
  ObservationEpoch epoch = test::simulateEpoch(store_, ephemerides_, truth_, 12.0 * kDeg);
  // Three GPS and one BeiDou: 4 satellites for 5 unknowns.
  ObservationEpoch reduced = epoch;
  reduced.satellites.clear();
  int gps = 0, beidou = 0;
  for (const SatelliteObservation& s : epoch.satellites) {
    if (s.satellite.constellation == Constellation::kGps && gps < 3) reduced.satellites.push_back(s), ++gps;
    if (s.satellite.constellation == Constellation::kBeidou && beidou < 1) reduced.satellites.push_back(s), ++beidou;
  }
  SppSolution solution = solveSpp(reduced, store_, options_);
  EXPECT_FALSE(solution.valid);
  EXPECT_NE(solution.failure_reason.find("4 usable satellites for 5 unknowns"), std::string::npos)
      << solution.failure_reason;
  // Without the BeiDou satellite: 3 satellites for 4 unknowns.
  reduced.satellites.pop_back();
  solution = solveSpp(reduced, store_, options_);
  EXPECT_FALSE(solution.valid);
  EXPECT_NE(solution.failure_reason.find("3 usable satellites for 4 unknowns"), std::string::npos);
  // Four GPS satellites: exactly determined, solved.
  int seen_gps = 0;
  for (const SatelliteObservation& s : epoch.satellites) {
    if (s.satellite.constellation == Constellation::kGps && seen_gps++ == 3) reduced.satellites.push_back(s);
  }
  ASSERT_EQ(reduced.satellites.size(), 4u);
  solution = solveSpp(reduced, store_, options_);
  ASSERT_TRUE(solution.valid) << solution.failure_reason;
  EXPECT_LT((solution.position_ecef_m - truth_.position_m).norm(), 1e-2);
}

TEST_F(SppTest, MissingEphemerisAndMaskAreReported) {
  ObservationEpoch epoch = test::simulateEpoch(store_, ephemerides_, truth_, -90.0 * kDeg);
  SatelliteObservation unknown;
  unknown.satellite = {Constellation::kGps, 30};
  unknown.signals.push_back(SignalObservation{});
  unknown.signals.back().code = "1C";
  unknown.signals.back().pseudorange_m = 2.2e7;
  epoch.satellites.push_back(unknown);
  const SppSolution solution = solveSpp(epoch, store_, options_);
  ASSERT_TRUE(solution.valid);
  int below = 0;
  for (const SppSatelliteResidual& s : solution.satellites) {
    if (s.satellite.prn == 30 && s.satellite.constellation == Constellation::kGps) {
      EXPECT_EQ(s.rejection, MeasurementRejection::kNoEphemeris);
      EXPECT_EQ(s.reason, "no ephemeris");
    }
    if (s.elevation_rad < 10.0 * kDeg) {
      EXPECT_FALSE(s.used);
      EXPECT_EQ(s.rejection, s.satellite.prn == 30 && s.satellite.constellation == Constellation::kGps
                                 ? MeasurementRejection::kNoEphemeris
                                 : MeasurementRejection::kBelowElevationMask);
      EXPECT_EQ(s.reason, measurementRejectionText(s.rejection));
      ++below;
    }
  }
  EXPECT_GT(below, 0);
  EXPECT_LT((solution.position_ecef_m - truth_.position_m).norm(), 1e-3);
}

TEST_F(SppTest, DuplicatedSatelliteIsUsedOnce) {
  ObservationEpoch epoch = test::simulateEpoch(store_, ephemerides_, truth_, 12.0 * kDeg);
  const std::size_t count = epoch.satellites.size();
  epoch.satellites.push_back(epoch.satellites.front());
  const SppSolution solution = solveSpp(epoch, store_, options_);
  ASSERT_TRUE(solution.valid);
  EXPECT_EQ(solution.satellites_used, static_cast<int>(count));
  EXPECT_EQ(solution.satellites.back().rejection, MeasurementRejection::kDuplicated);
  EXPECT_EQ(solution.satellites.back().reason, "duplicated observation");
}

TEST_F(SppTest, PlainWlsKeepsAFaultTheRobustDefaultAndRaimRemoveIt) {
  ObservationEpoch epoch = test::simulateEpoch(store_, ephemerides_, truth_, 12.0 * kDeg);
  ASSERT_GE(epoch.satellites.size(), 8u);
  epoch.satellites[2].signals[0].pseudorange_m += 80.0;  // a multipath-like fault
  const SatelliteId faulty = epoch.satellites[2].satellite;
  SppOptions plain_options = SppOptions::plainWls();
  plain_options.measurement = options_.measurement;
  const SppSolution plain = solveSpp(epoch, store_, plain_options);
  ASSERT_TRUE(plain.valid);
  EXPECT_EQ(plain.satellites_used, static_cast<int>(epoch.satellites.size()));
  const double plain_error = (plain.position_ecef_m - truth_.position_m).norm();
  EXPECT_GT(plain_error, 1.0);
  EXPECT_FALSE(SppOptions::rtklibCompatible().enable_raim_fde);
  EXPECT_EQ(SppOptions::rtklibCompatible().irls_kernel, SppRobustKernel::kNone);

  // The default: IRLS with the Cauchy kernel down-weights the fault to almost nothing (a soft kernel: it keeps
  // a weight of a few thousandths, so the fix is not exact as with RAIM, but 50 times closer than plain WLS).
  ASSERT_EQ(SppOptions().irls_kernel, SppRobustKernel::kCauchy) << "the default single-point fix is the robust one";
  const SppSolution robust = solveSpp(epoch, store_, options_);
  ASSERT_TRUE(robust.valid);
  const double robust_error = (robust.position_ecef_m - truth_.position_m).norm();
  std::cout << "80 m fault: plain WLS error " << plain_error << " m, IRLS Cauchy " << robust_error << " m\n";
  EXPECT_LT(robust_error, 1.0);
  EXPECT_LT(robust_error, plain_error / 50.0);
  for (const SppSatelliteResidual& s : robust.satellites) {
    if (s.satellite == faulty) {
      EXPECT_LT(s.robust_weight, 0.01);
      EXPECT_NEAR(s.residual_m, 80.0, 2.0);
    } else {
      EXPECT_GT(s.robust_weight, 0.9) << s.satellite.toString();
    }
  }

  // RAIM FDE excludes it.
  SppOptions raim = plain_options;
  raim.enable_raim_fde = true;
  const SppSolution cleaned = solveSpp(epoch, store_, raim);
  ASSERT_TRUE(cleaned.valid);
  ASSERT_EQ(cleaned.raim_excluded.size(), 1u);
  EXPECT_EQ(cleaned.raim_excluded[0], faulty);
  EXPECT_LT((cleaned.position_ecef_m - truth_.position_m).norm(), 1e-3);
  for (const SppSatelliteResidual& s : cleaned.satellites) {
    if (s.satellite == faulty) {
      EXPECT_TRUE(s.excluded_by_raim);
      EXPECT_EQ(s.rejection, MeasurementRejection::kExcludedByFaultDetection);
      EXPECT_FALSE(s.used);
      EXPECT_NEAR(s.residual_m, 80.0, 1e-3);  // the injected fault, seen from the clean solution
    }
  }
}

// GLONASS end to end: FDMA channel frequencies, RK4 orbits, a third receiver clock.
TEST_F(SppTest, GlonassWithFrequencyChannelsAndItsOwnClock) {
  std::vector<SatelliteId> satellites;
  for (const KeplerEphemeris& eph : ephemerides_) satellites.push_back(eph.satellite);
  // GLONASS ephemerides: state vectors taken from inclined circular orbits at tb = truth time - 600 s.
  const GnssTime tb = truth_.true_time + (-600.0);
  for (int slot = 1; slot <= 8; ++slot) {
    const KeplerEphemeris kepler = test::makeKepler(Constellation::kGps, 40 + slot, toe_, slot * 0.785, slot * 1.3,
                                                    64.8 * kDeg, std::sqrt(25510000.0));
    const SatelliteState state = keplerSatelliteState(kepler, tb);
    GlonassEphemeris eph;
    eph.satellite = {Constellation::kGlonass, slot};
    eph.frequency_channel = slot - 5;
    eph.reference_time = eph.frame_time = tb;
    eph.position_m = state.position_m;
    eph.velocity_m_per_s = state.velocity_m_per_s;
    eph.clock_bias_s = 3e-5 * slot;
    eph.relative_frequency_bias = 1e-12;
    store_.add(eph);
    satellites.push_back(eph.satellite);
  }
  const ObservationEpoch epoch = test::simulateEpoch(store_, satellites, truth_, 12.0 * kDeg);
  int glonass = 0;
  for (const SatelliteObservation& s : epoch.satellites) glonass += s.satellite.constellation == Constellation::kGlonass;
  ASSERT_GE(glonass, 2);
  const SppSolution solution = solveSpp(epoch, store_, options_);
  ASSERT_TRUE(solution.valid) << solution.failure_reason;
  EXPECT_EQ(solution.clock_constellations.size(), 3u);
  EXPECT_LT((solution.position_ecef_m - truth_.position_m).norm(), 1e-3);
  EXPECT_NEAR(solution.receiver_clock_m[static_cast<int>(Constellation::kGlonass)],
              kSpeedOfLightMPerS * (truth_.gps_clock_s + truth_.glonass_bias_s), 1e-3);
  ASSERT_TRUE(solution.velocity_valid);
  EXPECT_LT((solution.velocity_ecef_m_per_s - truth_.velocity_m_per_s).norm(), 1e-3);
}

// The velocity from Dopplers that the test made by differencing ranges: the model's Sagnac rate must be the
// time derivative (RTKLIB's sign would leave millimetres per second).
TEST_F(SppTest, VelocityFromDifferencedRangesAndTheRtklibSignIsWorse) {
  truth_.velocity_m_per_s = Eigen::Vector3d(-21.0, 17.0, 12.0);
  const ObservationEpoch epoch = test::simulateEpoch(store_, ephemerides_, truth_, 12.0 * kDeg);
  const SppSolution solution = solveSpp(epoch, store_, options_);
  ASSERT_TRUE(solution.velocity_valid) << solution.velocity_failure_reason;
  const double error = (solution.velocity_ecef_m_per_s - truth_.velocity_m_per_s).norm();
  SppOptions rtklib_rate = options_;
  rtklib_rate.measurement.rtklib_compatible_sagnac_rate = true;
  const SppSolution rtklib = solveSpp(epoch, store_, rtklib_rate);
  ASSERT_TRUE(rtklib.velocity_valid);
  const double rtklib_error = (rtklib.velocity_ecef_m_per_s - truth_.velocity_m_per_s).norm();
  std::cout << "velocity error, time-derivative Sagnac rate " << error << " m/s, RTKLIB sign " << rtklib_error
            << " m/s\n";
  EXPECT_LT(error, 1e-4);
  EXPECT_GT(rtklib_error, 10.0 * error);
  EXPECT_NEAR(solution.clock_drift_m_per_s, kSpeedOfLightMPerS * truth_.clock_drift_s_per_s, 1e-3);
}

// One band per constellation by default: a satellite with only an L5 pseudorange is not used (its code bias
// would go into the L1 receiver clock) unless the fallback is asked for.
TEST_F(SppTest, OtherBandsOnlyWithSignalFallback) {
  ObservationEpoch epoch = test::simulateEpoch(store_, ephemerides_, truth_, 12.0 * kDeg);
  ASSERT_GE(epoch.satellites.size(), 8u);
  SatelliteObservation* l5_only = nullptr;
  for (SatelliteObservation& s : epoch.satellites) {
    if (s.satellite.constellation == Constellation::kGps) {
      l5_only = &s;
      break;
    }
  }
  ASSERT_NE(l5_only, nullptr);
  l5_only->signals[0].code = "5Q";
  l5_only->signals[0].doppler_hz *= kGpsL5FrequencyHz / kGpsL1FrequencyHz;  // the same range rate on L5
  const SatelliteId satellite = l5_only->satellite;
  // The simulation applied the L1 group delay (TGD); L5 has none in the broadcast model.
  l5_only->signals[0].pseudorange_m -=
      kSpeedOfLightMPerS * store_.evaluate(satellite, truth_.true_time, "1C").group_delay_s;
  const SppSolution by_default = solveSpp(epoch, store_, options_);
  ASSERT_TRUE(by_default.valid);
  EXPECT_EQ(by_default.satellites_used, static_cast<int>(epoch.satellites.size()) - 1);
  for (const SppSatelliteResidual& s : by_default.satellites) {
    if (s.satellite == satellite) {
      EXPECT_FALSE(s.used);
      EXPECT_EQ(s.rejection, MeasurementRejection::kNoSignal);
    }
  }
  SppOptions fallback = options_;
  fallback.measurement.allow_signal_fallback = true;
  const SppSolution with_fallback = solveSpp(epoch, store_, fallback);
  ASSERT_TRUE(with_fallback.valid);
  EXPECT_EQ(with_fallback.satellites_used, static_cast<int>(epoch.satellites.size()));
  bool seen = false;
  for (const SppSatelliteResidual& s : with_fallback.satellites) {
    if (s.satellite != satellite) continue;
    seen = true;
    EXPECT_TRUE(s.used);
    EXPECT_EQ(s.signal_code, "5Q");
  }
  EXPECT_TRUE(seen);
  EXPECT_LT((with_fallback.position_ecef_m - truth_.position_m).norm(), 2e-3);
}

TEST(ChiSquare, KnownQuantiles) {
  // Tabulated upper quantiles (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.4).
  EXPECT_NEAR(chiSquareUpperQuantile(1, 0.05), 3.841, 1e-3);
  EXPECT_NEAR(chiSquareUpperQuantile(5, 0.01), 15.086, 1e-3);
  EXPECT_NEAR(chiSquareUpperQuantile(10, 0.001), 29.588, 1e-3);
  EXPECT_NEAR(chiSquareUpperQuantile(30, 0.05), 43.773, 1e-3);
}

TEST(MeasurementModel, CorrectedPseudorangeMatchesTheDocumentedModel) {
  const GnssTime toe = GnssTime::fromGpsWeekSeconds(2051, 172800.0);
  const auto ephemerides = test::makeConstellation(toe);
  EphemerisStore store;
  for (const auto& eph : ephemerides) store.add(eph);
  IonosphereCoefficients iono;
  iono.gps.valid = true;
  iono.gps.alpha = {1.1e-8, 0.0, -6e-8, 0.0};
  iono.gps.beta = {90000.0, 0.0, -200000.0, 0.0};
  store.setIonosphere(iono);
  test::ReceiverTruth truth;
  truth.position_m = geodesy::geodeticToEcef({22.3 * kDeg, 114.18 * kDeg, 10.0});
  truth.true_time = toe + 21600.0 * 0.0 + 300.0;
  const ObservationEpoch epoch = test::simulateEpoch(store, ephemerides, truth, 15.0 * kDeg);
  MeasurementModelOptions options;
  const auto measurements = prepareMeasurements(epoch, store, truth.position_m, options);
  ASSERT_EQ(measurements.size(), epoch.satellites.size());
  for (const PreparedMeasurement& m : measurements) {
    ASSERT_TRUE(m.usable) << measurementRejectionText(m.rejection);
    EXPECT_GT(m.ionosphere_delay_m, 0.5);
    EXPECT_GT(m.troposphere_delay_m, 2.0);
    const double receiver_clock_m =
        kSpeedOfLightMPerS * (truth.gps_clock_s + (m.satellite.constellation == Constellation::kBeidou ? truth.beidou_bias_s : 0.0));
    // The simulation has no atmosphere, so P + c dt_sat = range + clock and corrected = that - I - T.
    EXPECT_NEAR(m.corrected_pseudorange_m + m.ionosphere_delay_m + m.troposphere_delay_m,
                m.geometric_range_m + receiver_clock_m, 1e-3);
    // BeiDou on B1I gets the (f_L1 / f_B1I)^2 scaled GPS model only with kGpsForAll; native uses BDS coefficients
    // which are absent here, so the GPS model is used with the B1I scaling.
    EXPECT_GT(m.pseudorange_variance_m2, 4.0);
  }
}

}  // namespace
}  // namespace rfgo::gnss
