// RINEX 3.04 writers: write -> read gives the same values (to the format's precision), and RTKLIB reads the
// written files: convbin re-exports them unchanged and rnx2rtkp computes the same SPP solutions as from the
// original files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_nav_writer.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/gnss/rinex_obs_writer.h"
#include "test_support.h"

namespace rfgo::gnss {
namespace {

std::filesystem::path temporaryPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("rfgo_test_rinex_roundtrip_" + std::to_string(::getpid()) + "_" + name);
}

bool haveTool(const std::string& tool) {
  return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0;
}

/// How closely a read-back navigation file must agree with what was written.
struct Agreement {
  /// Relative agreement: 13 significant digits for our D19.12 files; RTKLIB writes 12 (".123456789012D+00").
  double relative_tolerance = 1e-12;
  /// RTKLIB 2.4.3 reads the QZSS fit-interval flag 1 as 2 h and writes 2 h back as flag 0: not comparable.
  bool skip_qzss_fit = false;
};

void expectClose(double expected, double actual, const std::string& what, const Agreement& agreement) {
  EXPECT_NEAR(actual, expected, agreement.relative_tolerance * std::max(1.0, std::abs(expected)) + 1e-25) << what;
}

/// The shared navigation files the round trips start from.
constexpr const char* kRealNavigationFiles[] = {"urbannav_hk_20190428_tst/hksc1180.19n",
                                                "urbannav_hk_20190428_tst/hksc1180.19b",
                                                "walk_20250828_boulder/rover.nav"};

/// The first of kRealNavigationFiles that is missing, or empty when all are there.
std::string missingRealNavigationFile() {
  for (const char* file : kRealNavigationFiles) {
    if (test::sharedDataFile(file).empty()) return file;
  }
  return {};
}

// A Galileo, a QZSS and a GLONASS record built here (the shared files have none), on top of the real files
// (the caller checks that they are there: missingRealNavigationFile()).
NavigationData testNavigation() {
  NavigationData data;
  for (const char* file : kRealNavigationFiles) data.merge(readRinexNavigation(test::sharedDataFile(file).string()).data);
  KeplerEphemeris galileo;
  galileo.satellite = {Constellation::kGalileo, 11};
  galileo.toc = GnssTime::fromGpsWeekSeconds(2051, 45600.0);
  galileo.toe = galileo.toc;
  galileo.transmission_time = galileo.toc - 620.0;
  galileo.week = 2051 - 1024;
  galileo.toe_seconds_of_week = 45600.0;
  galileo.clock_bias_s = -6.0954e-4;
  galileo.clock_drift_s_per_s = -7.63833441e-12;
  galileo.sqrt_semi_major_axis_sqrt_m = 5440.61264038;
  galileo.eccentricity = 2.2569e-4;
  galileo.inclination_rad = 0.9711;
  galileo.right_ascension_rad = -2.1234;
  galileo.argument_of_perigee_rad = 0.4321;
  galileo.mean_anomaly_rad = 1.2345;
  galileo.right_ascension_rate_rad_per_s = -5.6e-9;
  galileo.cuc_rad = 1.2e-6;
  galileo.crs_m = 33.5;
  galileo.iode = 77;
  galileo.data_sources = 517;
  galileo.accuracy_m = 1.0;  // a SISA value RTKLIB's index conversion keeps exactly
  galileo.tgd1_s = 1.1e-9;
  galileo.tgd2_s = 1.3e-9;
  data.kepler.push_back(galileo);
  KeplerEphemeris qzss = galileo;
  qzss.satellite = {Constellation::kQzss, 2};
  qzss.week = 2051;
  qzss.sqrt_semi_major_axis_sqrt_m = 6493.25;
  qzss.eccentricity = 0.0751;
  qzss.iode = qzss.iodc = 913;
  qzss.data_sources = 0;
  qzss.tgd2_s = 0.0;
  qzss.fit_interval_h = 4.0;
  qzss.accuracy_m = 2.8;
  data.kepler.push_back(qzss);
  GlonassEphemeris glonass;
  glonass.satellite = {Constellation::kGlonass, 5};
  glonass.reference_time = GnssTime::fromGpsWeekSeconds(2051, 45900.0 + 18.0);
  glonass.frame_time = glonass.reference_time - 900.0;
  glonass.position_m = {-12345678.71094, 19876543.45703, 5432109.863281};
  glonass.velocity_m_per_s = {1234.567642212, 2345.678329468, -3012.345314026};
  glonass.lunisolar_acceleration_m_per_s2 = {0.0, 1.862645149231e-6, -9.313225746155e-7};
  glonass.clock_bias_s = -1.2345e-4;
  glonass.relative_frequency_bias = 1.818989403546e-12;
  glonass.frequency_channel = -4;
  glonass.health = 0;
  glonass.age_days = 2;
  glonass.iode = 63;  // tb 12:45 UTC = 15:45 Moscow time = quarter hour 63 of the day
  data.glonass.push_back(glonass);
  data.ionosphere.galileo_valid = true;
  data.ionosphere.galileo_nequick_ai = {80.25, 0.3906, 0.0149};
  if (data.gps_minus_utc_leap_seconds < 0) data.gps_minus_utc_leap_seconds = 18;
  return data;
}

const KeplerEphemeris* match(const NavigationData& data, const KeplerEphemeris& e) {
  for (const KeplerEphemeris& other : data.kepler) {
    if (other.satellite == e.satellite && std::abs(other.toe - e.toe) < 1e-6 && other.iode == e.iode &&
        std::abs(other.transmission_time - e.transmission_time) < 1e-6 && other.health == e.health) {
      return &other;
    }
  }
  return nullptr;
}

// Every record of `actual` is one of `expected` with the same values; RTKLIB drops exact duplicates, so
// `actual` may hold fewer records, but at least minimum_kepler.
void expectSameNavigation(const NavigationData& expected, const NavigationData& actual, bool compare_frame_times,
                          std::size_t minimum_kepler, const Agreement& agreement) {
  EXPECT_LE(actual.kepler.size(), expected.kepler.size());
  EXPECT_GE(actual.kepler.size(), minimum_kepler);
  ASSERT_EQ(actual.glonass.size(), expected.glonass.size());
  for (const KeplerEphemeris& a_record : actual.kepler) {
    const KeplerEphemeris* a = &a_record;
    const KeplerEphemeris* found = match(expected, a_record);
    ASSERT_NE(found, nullptr) << a_record.satellite.toString() << " " << a_record.toe.toString();
    const KeplerEphemeris& e = *found;
    const std::string name = e.satellite.toString() + " " + e.toe.toString();
    EXPECT_NEAR(a->toc - e.toc, 0.0, 1e-6) << name;
    EXPECT_NEAR(a->transmission_time - e.transmission_time, 0.0, 1e-6) << name;
    EXPECT_EQ(a->week, e.week) << name;
    EXPECT_EQ(a->iodc, e.iodc) << name;
    EXPECT_EQ(a->health, e.health) << name;
    EXPECT_EQ(a->data_sources, e.data_sources) << name;
    if (!(agreement.skip_qzss_fit && e.satellite.constellation == Constellation::kQzss)) {
      expectClose(e.fit_interval_h, a->fit_interval_h, name + " fit", agreement);
    }
    expectClose(e.toe_seconds_of_week, a->toe_seconds_of_week, name + " toe sow", agreement);
    expectClose(e.clock_bias_s, a->clock_bias_s, name + " af0", agreement);
    expectClose(e.clock_drift_s_per_s, a->clock_drift_s_per_s, name + " af1", agreement);
    expectClose(e.clock_drift_rate_s_per_s2, a->clock_drift_rate_s_per_s2, name + " af2", agreement);
    expectClose(e.sqrt_semi_major_axis_sqrt_m, a->sqrt_semi_major_axis_sqrt_m, name + " sqrtA", agreement);
    expectClose(e.eccentricity, a->eccentricity, name + " e", agreement);
    expectClose(e.inclination_rad, a->inclination_rad, name + " i0", agreement);
    expectClose(e.inclination_rate_rad_per_s, a->inclination_rate_rad_per_s, name + " idot", agreement);
    expectClose(e.right_ascension_rad, a->right_ascension_rad, name + " omega0", agreement);
    expectClose(e.right_ascension_rate_rad_per_s, a->right_ascension_rate_rad_per_s, name + " omegadot", agreement);
    expectClose(e.argument_of_perigee_rad, a->argument_of_perigee_rad, name + " omega", agreement);
    expectClose(e.mean_anomaly_rad, a->mean_anomaly_rad, name + " M0", agreement);
    expectClose(e.mean_motion_difference_rad_per_s, a->mean_motion_difference_rad_per_s, name + " dn", agreement);
    expectClose(e.cuc_rad, a->cuc_rad, name + " cuc", agreement);
    expectClose(e.cus_rad, a->cus_rad, name + " cus", agreement);
    expectClose(e.crc_m, a->crc_m, name + " crc", agreement);
    expectClose(e.crs_m, a->crs_m, name + " crs", agreement);
    expectClose(e.cic_rad, a->cic_rad, name + " cic", agreement);
    expectClose(e.cis_rad, a->cis_rad, name + " cis", agreement);
    expectClose(e.accuracy_m, a->accuracy_m, name + " accuracy", agreement);
    expectClose(e.tgd1_s, a->tgd1_s, name + " tgd1", agreement);
    expectClose(e.tgd2_s, a->tgd2_s, name + " tgd2", agreement);
  }
  for (std::size_t i = 0; i < expected.glonass.size(); ++i) {
    const GlonassEphemeris& e = expected.glonass[i];
    const GlonassEphemeris& a = actual.glonass[i];
    EXPECT_EQ(a.satellite, e.satellite);
    EXPECT_NEAR(a.reference_time - e.reference_time, 0.0, 1e-6);
    if (compare_frame_times) {
      EXPECT_NEAR(a.frame_time - e.frame_time, 0.0, 1e-6);
    }
    for (int k = 0; k < 3; ++k) {
      expectClose(e.position_m[k], a.position_m[k], "R position", agreement);
      expectClose(e.velocity_m_per_s[k], a.velocity_m_per_s[k], "R velocity", agreement);
      EXPECT_NEAR(a.lunisolar_acceleration_m_per_s2[k], e.lunisolar_acceleration_m_per_s2[k],
                  agreement.relative_tolerance * std::abs(e.lunisolar_acceleration_m_per_s2[k]) + 1e-20);
    }
    expectClose(e.clock_bias_s, a.clock_bias_s, "R tau", agreement);
    expectClose(e.relative_frequency_bias, a.relative_frequency_bias, "R gamma", agreement);
    EXPECT_EQ(a.frequency_channel, e.frequency_channel);
    EXPECT_EQ(a.age_days, e.age_days);
    EXPECT_EQ(a.iode, e.iode);
  }
}

TEST(RinexRoundTrip, NavigationWriteThenReadKeepsEveryValue) {
  if (const std::string missing = missingRealNavigationFile(); !missing.empty()) {
    GTEST_SKIP() << "shared data file " << missing << " not found (set RFGO_DATA or place the data at ../shared/data)";
  }
  const Agreement agreement;
  const NavigationData data = testNavigation();
  std::ostringstream text;
  writeRinexNavigation(text, data);
  std::istringstream input(text.str());
  const RinexNavigationReadResult back = readRinexNavigation(input, "written.rnx");
  EXPECT_TRUE(back.report.clean()) << (back.report.issues.empty() ? "" : back.report.issues[0].toString());
  EXPECT_DOUBLE_EQ(back.version, 3.04);
  expectSameNavigation(data, back.data, true, data.kepler.size(), agreement);
  ASSERT_EQ(back.data.sbas.size(), data.sbas.size());
  for (const SbasEphemeris& a : back.data.sbas) {
    bool found = false;
    for (const SbasEphemeris& e : data.sbas) {
      if (e.satellite != a.satellite || std::abs(e.reference_time - a.reference_time) > 1e-6) continue;
      found = true;
      expectClose(e.position_m.z(), a.position_m.z(), "S z", agreement);
      expectClose(e.velocity_m_per_s.x(), a.velocity_m_per_s.x(), "S vx", agreement);
      expectClose(e.clock_bias_s, a.clock_bias_s, "S af0", agreement);
      EXPECT_NEAR(a.frame_time - e.frame_time, 0.0, 1e-6);
      EXPECT_EQ(a.iodn, e.iodn);
    }
    EXPECT_TRUE(found) << a.satellite.toString();
  }
  EXPECT_EQ(back.data.gps_minus_utc_leap_seconds, 18);
  ASSERT_TRUE(back.data.ionosphere.gps.valid && back.data.ionosphere.beidou.valid && back.data.ionosphere.galileo_valid);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(back.data.ionosphere.gps.alpha[k], data.ionosphere.gps.alpha[k]);
    EXPECT_DOUBLE_EQ(back.data.ionosphere.beidou.beta[k], data.ionosphere.beidou.beta[k]);
  }
  EXPECT_DOUBLE_EQ(back.data.ionosphere.galileo_nequick_ai[1], 0.3906);
  ASSERT_EQ(back.data.time_corrections.size(), data.time_corrections.size());
  for (std::size_t i = 0; i < data.time_corrections.size(); ++i) {
    EXPECT_EQ(back.data.time_corrections[i].type, data.time_corrections[i].type);
    expectClose(data.time_corrections[i].a0_s, back.data.time_corrections[i].a0_s, "a0", agreement);
    EXPECT_EQ(back.data.time_corrections[i].reference_week, data.time_corrections[i].reference_week);
  }
}

TEST(RinexRoundTrip, RtklibConvbinReadsWrittenNavigation) {
  if (!haveTool("convbin")) GTEST_SKIP() << "RTKLIB convbin not installed";
  if (const std::string missing = missingRealNavigationFile(); !missing.empty()) {
    GTEST_SKIP() << "shared data file " << missing << " not found (set RFGO_DATA or place the data at ../shared/data)";
  }
  const NavigationData data = testNavigation();
  const auto written = temporaryPath("nav.rnx");
  const auto exported = temporaryPath("nav_rtklib.rnx");
  writeRinexNavigationFile(written.string(), data);
  const std::string command =
      "convbin -r rinex -v 3.04 -n " + exported.string() + " " + written.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const RinexNavigationReadResult rtklib = readRinexNavigation(exported.string());
  std::filesystem::remove(written);
  std::filesystem::remove(exported);
  EXPECT_TRUE(rtklib.report.clean()) << (rtklib.report.issues.empty() ? "" : rtklib.report.issues[0].toString());
  // RTKLIB keeps one record per satellite, toe and IODE (the files repeat some with other transmission times).
  std::size_t unique = 0;
  for (std::size_t i = 0; i < data.kepler.size(); ++i) {
    bool repeated = false;
    for (std::size_t k = 0; k < i; ++k) {
      repeated = repeated || (data.kepler[k].satellite == data.kepler[i].satellite &&
                              data.kepler[k].toe == data.kepler[i].toe && data.kepler[k].iode == data.kepler[i].iode);
    }
    unique += repeated ? 0 : 1;
  }
  Agreement agreement;
  agreement.relative_tolerance = 1e-11;
  agreement.skip_qzss_fit = true;
  expectSameNavigation(data, rtklib.data, true, unique, agreement);
}

std::vector<ObservationEpoch> syntheticEpochs() {
  std::vector<ObservationEpoch> epochs;
  for (int i = 0; i < 3; ++i) {
    ObservationEpoch epoch;
    epoch.time = GnssTime::fromGpsWeekSeconds(2051, 45874.0 + 0.1 * i + 1e-7);
    epoch.epoch_flag = i == 1 ? 1 : 0;
    epoch.receiver_clock_offset_s = i == 2 ? kNotAvailable : 1.234567890123e-4 * (i + 1);
    SatelliteObservation glonass;
    glonass.satellite = {Constellation::kGlonass, 7};
    glonass.glonass_frequency_channel = -3;
    SignalObservation g1;
    g1.code = "1C";
    g1.pseudorange_m = 21000123.456 + i;
    g1.carrier_phase_cycles = 112345678.912;
    g1.doppler_hz = -1234.567;
    g1.cn0_dbhz = 43.25;
    g1.loss_of_lock_flags = i == 0 ? kLossOfLock : 0;
    g1.signal_strength_indicator = 7;
    SignalObservation g2 = g1;
    g2.code = "2P";
    g2.carrier_phase_cycles = kNotAvailable;
    glonass.signals = {g1, g2};
    SatelliteObservation beidou;
    beidou.satellite = {Constellation::kBeidou, 59};
    SignalObservation b1 = g1;
    b1.code = "2I";
    b1.pseudorange_m = 38000000.125;
    b1.signal_strength_indicator = 0;
    beidou.signals = {b1};
    epoch.satellites = {glonass, beidou};
    epochs.push_back(epoch);
  }
  return epochs;
}

void expectSameEpochs(const std::vector<ObservationEpoch>& expected, const std::vector<ObservationEpoch>& actual) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const ObservationEpoch& e = expected[i];
    const ObservationEpoch& a = actual[i];
    EXPECT_NEAR(a.time - e.time, 0.0, 5e-8);
    EXPECT_EQ(a.epoch_flag, e.epoch_flag);
    if (std::isnan(e.receiver_clock_offset_s)) {
      EXPECT_TRUE(std::isnan(a.receiver_clock_offset_s));
    } else {
      EXPECT_NEAR(a.receiver_clock_offset_s, e.receiver_clock_offset_s, 5e-13);
    }
    ASSERT_EQ(a.satellites.size(), e.satellites.size()) << e.time.toString();
    for (std::size_t s = 0; s < e.satellites.size(); ++s) {
      EXPECT_EQ(a.satellites[s].satellite, e.satellites[s].satellite);
      EXPECT_EQ(a.satellites[s].glonass_frequency_channel, e.satellites[s].glonass_frequency_channel);
      ASSERT_EQ(a.satellites[s].signals.size(), e.satellites[s].signals.size());
      for (const SignalObservation& signal : e.satellites[s].signals) {
        const SignalObservation* other = a.satellites[s].findSignal(signal.code);
        ASSERT_NE(other, nullptr) << signal.code;
        auto same = [](double x, double y) { return (std::isnan(x) && std::isnan(y)) || std::abs(x - y) <= 5e-4; };
        EXPECT_TRUE(same(signal.pseudorange_m, other->pseudorange_m)) << signal.pseudorange_m << " " << other->pseudorange_m;
        EXPECT_TRUE(same(signal.carrier_phase_cycles, other->carrier_phase_cycles));
        EXPECT_TRUE(same(signal.doppler_hz, other->doppler_hz));
        EXPECT_TRUE(same(signal.cn0_dbhz, other->cn0_dbhz));
        if (std::isfinite(signal.carrier_phase_cycles)) {
          EXPECT_EQ(other->loss_of_lock_flags, signal.loss_of_lock_flags);
        }
        EXPECT_EQ(other->signal_strength_indicator, signal.signal_strength_indicator);
      }
    }
  }
}

TEST(RinexRoundTrip, ObservationWriteThenReadSynthetic) {
  const std::vector<ObservationEpoch> epochs = syntheticEpochs();
  RinexObservationHeader header;
  header.marker_name = "SIM";
  // (No GLONASS SLOT / FRQ # given: the writer takes the channels from the epochs.)
  header.leap_seconds = 18;
  header.approximate_position_m = {-2419215.8865, 5385498.5603, 2405403.6314};
  const auto path = temporaryPath("synthetic.obs");
  writeRinexObservationFile(path.string(), header, epochs);
  const RinexObservationFile back = readRinexObservationFile(path.string());
  std::filesystem::remove(path);
  EXPECT_TRUE(back.report.clean()) << (back.report.issues.empty() ? "" : back.report.issues[0].toString());
  EXPECT_EQ(back.header.marker_name, "SIM");
  EXPECT_EQ(back.header.typesOf(Constellation::kGlonass),
            (std::vector<std::string>{"C1C", "L1C", "D1C", "S1C", "C2P", "D2P", "S2P"}));
  EXPECT_NEAR((back.header.approximate_position_m - header.approximate_position_m).norm(), 0.0, 1e-4);
  EXPECT_EQ(back.header.leap_seconds, 18);
  expectSameEpochs(epochs, back.epochs);
}

TEST(RinexRoundTrip, ObservationWriteThenReadRealFile) {
  RFGO_REQUIRE_SHARED_DATA(path, "walk_20250828_boulder/rover.obs");
  const RinexObservationFile original = readRinexObservationFile(path.string());
  std::ostringstream text;
  RinexObservationWriter writer(text, original.header);
  for (const ObservationEpoch& epoch : original.epochs) writer.write(epoch);
  writer.finish();
  EXPECT_EQ(writer.valuesNotWritten(), 0u);
  std::istringstream input(text.str());
  RinexObservationReader reader(input, "written.obs");
  std::vector<ObservationEpoch> back;
  ObservationEpoch epoch;
  while (reader.next(&epoch)) back.push_back(epoch);
  EXPECT_TRUE(reader.report().clean());
  expectSameEpochs(original.epochs, back);
}

// RTKLIB's SPP on the written files equals its SPP on the original files, epoch by epoch.
TEST(RinexRoundTrip, RtklibSolvesWrittenFilesIdentically) {
  RFGO_REQUIRE_SHARED_DATA(obs, "urbannav_hk_20190428_tst/rover_ublox_m8t.obs");
  RFGO_REQUIRE_SHARED_DATA(gps_nav, "urbannav_hk_20190428_tst/hksc1180.19n");
  RFGO_REQUIRE_SHARED_DATA(bds_nav, "urbannav_hk_20190428_tst/hksc1180.19b");
  if (!haveTool("rnx2rtkp")) GTEST_SKIP() << "RTKLIB rnx2rtkp not installed";
  const RinexObservationFile observations = readRinexObservationFile(obs.string());
  NavigationData navigation = readRinexNavigation(gps_nav.string()).data;
  navigation.merge(readRinexNavigation(bds_nav.string()).data);
  const auto written_obs = temporaryPath("tst.obs");
  const auto written_nav = temporaryPath("tst.nav");
  const auto original_pos = temporaryPath("original.pos");
  const auto written_pos = temporaryPath("written.pos");
  writeRinexObservationFile(written_obs.string(), observations.header, observations.epochs);
  writeRinexNavigationFile(written_nav.string(), navigation);
  const std::string options = " -p 0 -sys G,C -m 10 -ti 5 ";
  ASSERT_EQ(std::system(("rnx2rtkp" + options + "-o " + original_pos.string() + " " + obs.string() + " " +
                         gps_nav.string() + " " + bds_nav.string() + " >/dev/null 2>&1").c_str()), 0);
  ASSERT_EQ(std::system(("rnx2rtkp" + options + "-o " + written_pos.string() + " " + written_obs.string() + " " +
                         written_nav.string() + " >/dev/null 2>&1").c_str()), 0);
  auto solutions = [](const std::filesystem::path& file) {
    std::ifstream stream(file);
    std::vector<std::string> rows;
    std::string line;
    while (std::getline(stream, line)) {
      if (!line.empty() && line[0] != '%') rows.push_back(line);
    }
    return rows;
  };
  const std::vector<std::string> expected = solutions(original_pos);
  const std::vector<std::string> actual = solutions(written_pos);
  for (const auto& file : {written_obs, written_nav, original_pos, written_pos}) std::filesystem::remove(file);
  EXPECT_GT(expected.size(), 100u);
  EXPECT_EQ(actual, expected);
}

}  // namespace
}  // namespace rfgo::gnss
