// Ephemeris selection: nearest toe, maximum age / fit interval, health, IODE/IODC, IODE changes, I/NAV
// preference, real-time transmission, GLONASS.
#include <gtest/gtest.h>

#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/measurement_rejection.h"
#include "synthetic_constellation.h"

namespace rfgo::gnss {
namespace {

const GnssTime kT0 = GnssTime::fromGpsWeekSeconds(2051, 172800.0);

KeplerEphemeris gps(int iode, double toe_offset_s) {
  KeplerEphemeris eph = test::makeKepler(Constellation::kGps, 5, kT0 + toe_offset_s, 1.0, 0.5, 0.96, 5153.7);
  eph.iode = iode;
  eph.iodc = iode;
  eph.transmission_time = eph.toe + (-7200.0);
  return eph;
}

TEST(EphemerisStore, PicksNearestToeWithinMaximumAge) {
  EphemerisStore store;
  store.add(gps(1, 0.0));
  store.add(gps(2, 7200.0));
  EphemerisRejection reason = EphemerisRejection::kNone;
  EXPECT_EQ(store.selectKepler({Constellation::kGps, 5}, kT0 + 3000.0, &reason)->iode, 1);
  EXPECT_EQ(store.selectKepler({Constellation::kGps, 5}, kT0 + 4000.0, &reason)->iode, 2);
  EXPECT_EQ(store.selectKepler({Constellation::kGps, 5}, kT0 + 7200.0 + 7200.0, &reason)->iode, 2);
  EXPECT_EQ(store.selectKepler({Constellation::kGps, 5}, kT0 + 7200.0 + 7201.0, &reason), nullptr);
  EXPECT_EQ(reason, EphemerisRejection::kTooOld);
  EXPECT_STREQ(ephemerisRejectionText(reason), "ephemeris too old");
  EXPECT_EQ(store.selectKepler({Constellation::kGps, 6}, kT0, &reason), nullptr);
  EXPECT_EQ(reason, EphemerisRejection::kNoEphemeris);
  EXPECT_EQ(store.keplerCount(), 2u);
}

TEST(EphemerisStore, FitIntervalExtendsValidity) {
  EphemerisStore store;
  KeplerEphemeris eph = gps(3, 0.0);
  eph.fit_interval_h = 6.0;
  store.add(eph);
  EXPECT_NE(store.selectKepler({Constellation::kGps, 5}, kT0 + 3.0 * 3600.0), nullptr);
  EXPECT_EQ(store.selectKepler({Constellation::kGps, 5}, kT0 + 3.0 * 3600.0 + 1.0), nullptr);
  EphemerisSelectionOptions options;
  options.use_fit_interval = false;
  EphemerisStore fixed(options);
  fixed.add(eph);
  EXPECT_EQ(fixed.selectKepler({Constellation::kGps, 5}, kT0 + 2.5 * 3600.0), nullptr);
}

TEST(EphemerisStore, UnhealthyNearestIsNotReplacedByAnOlderOne) {
  EphemerisStore store;
  store.add(gps(1, 0.0));
  KeplerEphemeris bad = gps(2, 7200.0);
  bad.health = 0x3F;
  store.add(bad);
  EphemerisRejection reason = EphemerisRejection::kNone;
  EXPECT_EQ(store.selectKepler({Constellation::kGps, 5}, kT0 + 7000.0, &reason), nullptr);
  EXPECT_EQ(reason, EphemerisRejection::kUnhealthy);
  const SatelliteEvaluation evaluation = store.evaluate({Constellation::kGps, 5}, kT0 + 7000.0, "1C");
  EXPECT_FALSE(evaluation.valid);
  EXPECT_EQ(evaluation.rejection, EphemerisRejection::kUnhealthy);
  EXPECT_EQ(fromEphemerisRejection(evaluation.rejection), MeasurementRejection::kUnhealthy);
  EphemerisSelectionOptions options;
  options.allow_unhealthy = true;
  EphemerisStore permissive(options);
  permissive.add(bad);
  EXPECT_NE(permissive.selectKepler({Constellation::kGps, 5}, kT0 + 7000.0), nullptr);
}

TEST(EphemerisStore, IodeChangesAndRepeats) {
  EphemerisStore store;
  // A repeated message replaces the stored one.
  store.add(gps(7, 0.0));
  KeplerEphemeris repeat = gps(7, 0.0);
  repeat.transmission_time = repeat.toe + (-3600.0);
  repeat.clock_bias_s = 1.25e-4;
  store.add(repeat);
  EXPECT_EQ(store.keplerCount(), 1u);
  EXPECT_DOUBLE_EQ(store.selectKepler({Constellation::kGps, 5}, kT0)->clock_bias_s, 1.25e-4);
  // A new upload with the same toe but another IODE: the latest transmitted wins.
  KeplerEphemeris upload = gps(8, 0.0);
  upload.transmission_time = kT0 + (-600.0);
  store.add(upload);
  EXPECT_EQ(store.keplerCount(), 2u);
  const SatelliteEvaluation evaluation = store.evaluate({Constellation::kGps, 5}, kT0 + 60.0, "1C");
  ASSERT_TRUE(evaluation.valid);
  EXPECT_EQ(evaluation.iode, 8);
  // IODE must match IODC mod 256 (a cut-over in progress otherwise).
  EphemerisStore strict;
  KeplerEphemeris mismatch = gps(9, 0.0);
  mismatch.iodc = 9 + 256 + 1;
  strict.add(mismatch);
  EphemerisRejection reason = EphemerisRejection::kNone;
  EXPECT_EQ(strict.selectKepler({Constellation::kGps, 5}, kT0, &reason), nullptr);
  EXPECT_EQ(reason, EphemerisRejection::kIodeIodcMismatch);
  mismatch.iodc = 9 + 256;
  strict.add(mismatch);
  EXPECT_NE(strict.selectKepler({Constellation::kGps, 5}, kT0), nullptr);
}

TEST(EphemerisStore, RealTimeUsesOnlyTransmittedMessages) {
  EphemerisSelectionOptions options;
  options.require_transmitted = true;
  EphemerisStore store(options);
  KeplerEphemeris future = gps(4, 3600.0);
  future.transmission_time = kT0 + 1800.0;
  store.add(gps(3, 0.0));
  store.add(future);
  EXPECT_EQ(store.selectKepler({Constellation::kGps, 5}, kT0 + 1799.0)->iode, 3);
  EXPECT_EQ(store.selectKepler({Constellation::kGps, 5}, kT0 + 1801.0)->iode, 4);
}

TEST(EphemerisStore, GalileoPrefersInav) {
  EphemerisStore store;
  KeplerEphemeris inav = test::makeKepler(Constellation::kGalileo, 11, kT0, 1.0, 0.5, 0.98, 5440.6);
  inav.data_sources = 517;
  KeplerEphemeris fnav = inav;
  fnav.toe = fnav.toc = kT0 + 600.0;
  fnav.data_sources = 258;
  store.add(inav);
  store.add(fnav);
  EXPECT_EQ(store.selectKepler({Constellation::kGalileo, 11}, kT0 + 600.0)->data_sources, 517);
  EphemerisSelectionOptions options;
  options.prefer_galileo_inav = false;
  EphemerisStore any(options);
  any.add(inav);
  any.add(fnav);
  EXPECT_EQ(any.selectKepler({Constellation::kGalileo, 11}, kT0 + 600.0)->data_sources, 258);
}

TEST(EphemerisStore, GlonassSelectionAndState) {
  EphemerisStore store;
  GlonassEphemeris eph;
  eph.satellite = {Constellation::kGlonass, 7};
  eph.frequency_channel = -3;
  eph.reference_time = eph.frame_time = kT0;
  eph.position_m = Eigen::Vector3d(7003.008789e3, -12206.626953e3, 21280.765625e3);
  eph.velocity_m_per_s = Eigen::Vector3d(0.7835417e3, 2.8042530e3, 1.3525150e3);
  eph.clock_bias_s = 2e-5;
  eph.group_delay_s = 1e-9;
  store.add(eph);
  int channel = 0;
  ASSERT_TRUE(store.glonassFrequencyChannel(7, &channel));
  EXPECT_EQ(channel, -3);
  const SatelliteEvaluation evaluation = store.evaluate({Constellation::kGlonass, 7}, kT0 + 600.0, "2C");
  ASSERT_TRUE(evaluation.valid);
  EXPECT_LT((evaluation.state.position_m - Eigen::Vector3d(7523.174853e3, -10506.962176e3, 21999.239866e3)).norm(), 0.02);
  EXPECT_DOUBLE_EQ(evaluation.group_delay_s, 1e-9);
  EXPECT_EQ(store.evaluate({Constellation::kGlonass, 7}, kT0 + 1801.0, "1C").rejection, EphemerisRejection::kTooOld);
  EXPECT_EQ(store.evaluate({Constellation::kSbas, 20}, kT0, "1C").rejection, EphemerisRejection::kConstellationNotSupported);
}

TEST(EphemerisStore, NavigationDataAndIonosphere) {
  NavigationData navigation;
  navigation.kepler.push_back(gps(1, 0.0));
  navigation.ionosphere.gps.valid = true;
  navigation.ionosphere.gps.alpha = {1e-8, 0, 0, 0};
  EphemerisStore store;
  store.add(navigation);
  EXPECT_EQ(store.keplerCount(), 1u);
  EXPECT_TRUE(store.ionosphere().gps.valid);
  EXPECT_FALSE(store.ionosphere().beidou.valid);
  IonosphereCoefficients beidou_only;
  beidou_only.beidou.valid = true;
  store.setIonosphere(beidou_only);  // keeps the GPS set
  EXPECT_TRUE(store.ionosphere().gps.valid);
  EXPECT_TRUE(store.ionosphere().beidou.valid);
}

}  // namespace
}  // namespace rfgo::gnss
