// Precomputed satellites (gnss/precomputed_satellite.h): the simulator's open-sky drive fused once from raw
// observations with broadcast ephemerides and once as precomputed satellite states without any ephemeris,
// with the corrections bitmask varied across satellites. Both go through the one measurement and observation
// model, so the trajectories must agree within 1 cm.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "rfgo/app/offline_replay.h"
#include "rfgo/app/configuration_loader.h"
#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/measurement_model.h"
#include "rfgo/gnss/precomputed_measurement.h"
#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/gnss/spp.h"
#include "rfgo/imu/imu_csv.h"
#include "test_support.h"

namespace rfgo::estimator {
namespace {
namespace fs = std::filesystem;
using gnss::PrecomputedSatelliteState;

/// One way a producer may have prepared a satellite (cycled over the satellites by PRN).
enum class ProducerStyle { kRawWithClock, kEverythingAppliedDelaysGiven, kRelativityAndAtmosphereApplied, kSagnacAndStdGiven };

/// The satellite states as a preprocessor would give them: computed from the broadcast ephemerides, with the
/// pseudorange corrected as the style says, at the single-point position of the epoch.
std::vector<gnss::ObservationEpoch> precompute(const std::vector<gnss::ObservationEpoch>& raw_epochs,
                                               const gnss::EphemerisStore& store, const gnss::SppOptions& spp,
                                               std::map<ProducerStyle, int>* style_count) {
  std::vector<gnss::ObservationEpoch> epochs;
  for (const gnss::ObservationEpoch& raw : raw_epochs) {
    const gnss::SppSolution fix = gnss::solveSpp(raw, store, spp);
    std::vector<gnss::PreparedMeasurement> prepared = gnss::computeSatellites(raw, store, spp.measurement);
    gnss::applyReceiverGeometry(fix.valid ? fix.position_ecef_m : Eigen::Vector3d::Zero(), raw.time, store.ionosphere(),
                                spp.measurement, &prepared);
    gnss::ObservationEpoch epoch;
    epoch.time = raw.time;
    epoch.receiver_time_system = raw.receiver_time_system;
    for (const gnss::PreparedMeasurement& m : prepared) {
      if (!m.satellite_valid) continue;
      gnss::SatelliteObservation satellite;
      satellite.satellite = m.satellite;
      gnss::SignalObservation signal;
      signal.code = m.signal_code;
      signal.doppler_hz = m.doppler_hz;
      signal.cn0_dbhz = m.cn0_dbhz;
      PrecomputedSatelliteState state;
      state.position_ecef_m = m.satellite_state.position_m;
      state.velocity_ecef_m_per_s = m.satellite_state.velocity_m_per_s;
      state.clock_bias_m = gnss::kSpeedOfLightMPerS * m.satellite_state.clock_offset_s;
      state.clock_drift_m_per_s = m.satellite_clock_drift_m_per_s;
      state.carrier_wavelength_m = gnss::kSpeedOfLightMPerS / m.frequency_hz;
      const double c = gnss::kSpeedOfLightMPerS;
      const double group_delay_m = c * m.group_delay_s;
      double pseudorange = m.pseudorange_m;
      const auto style = static_cast<ProducerStyle>(m.satellite.prn % 4);
      ++(*style_count)[style];
      switch (style) {
        case ProducerStyle::kRawWithClock:  // only the group delay applied, rfgo models the atmosphere
          pseudorange -= group_delay_m;
          state.corrections_applied = gnss::kAppliedGroupDelay;
          break;
        case ProducerStyle::kEverythingAppliedDelaysGiven:  // clock and group delay in, delays given
          pseudorange += c * m.satellite_state.clock_offset_s - group_delay_m;
          state.corrections_applied = gnss::kAppliedSatelliteClock | gnss::kAppliedRelativity | gnss::kAppliedGroupDelay;
          state.ionosphere_delay_m = m.ionosphere_delay_m;
          state.troposphere_delay_m = m.troposphere_delay_m;
          break;
        case ProducerStyle::kRelativityAndAtmosphereApplied:
          pseudorange += c * m.satellite_state.relativistic_correction_s - group_delay_m - m.ionosphere_delay_m -
                         m.troposphere_delay_m;
          state.corrections_applied = gnss::kAppliedRelativity | gnss::kAppliedGroupDelay | gnss::kAppliedIonosphere |
                                      gnss::kAppliedTroposphere;
          break;
        case ProducerStyle::kSagnacAndStdGiven:  // Sagnac removed, the producer's sigma given
          pseudorange -= group_delay_m + gnss::sagnacCorrectionM(m.satellite_state.position_m, m.receiver_ecef_m);
          state.corrections_applied = gnss::kAppliedGroupDelay | gnss::kAppliedSagnac;
          state.pseudorange_std_m = std::sqrt(m.pseudorange_variance_m2);
          break;
      }
      signal.pseudorange_m = pseudorange;
      satellite.signals.push_back(signal);
      satellite.precomputed = state;
      epoch.satellites.push_back(satellite);
    }
    epochs.push_back(epoch);
  }
  return epochs;
}

TEST(PrecomputedSatellites, SameDriveAsRawObservationsGivesTheSameTrajectory) {
  const test::SimulatedDataset simulated = test::simulate("open_sky");
  ASSERT_TRUE(simulated.ok()) << simulated.describe();

  EstimatorOptions options =
      app::loadRfgoConfiguration((fs::path(RFGO_SOURCE_DIR) / "config" / "sim_drive.yaml").string()).estimator;
  // A precomputed satellite carries no broadcast URA: leave it out of both runs so that the weights agree.
  options.spp.measurement.variance.include_ephemeris_variance = false;
  const gnss::RinexNavigationReadResult navigation = gnss::readRinexNavigation(simulated.navigation_file.string());
  gnss::RinexObservationFile observations = gnss::readRinexObservationFile(simulated.observation_file.string());
  InputReport imu_report;
  const std::vector<imu::ImuSample> imu = imu::readImuCsv(simulated.imu_file.string(), &imu_report);
  ASSERT_GT(observations.epochs.size(), 150u);
  observations.epochs.resize(150);  // 150 s: the static start, the alignment and the first straight and turn

  gnss::EphemerisStore store(options.ephemeris);
  store.add(navigation.data);
  std::map<ProducerStyle, int> style_count;
  const std::vector<gnss::ObservationEpoch> precomputed = precompute(observations.epochs, store, options.spp, &style_count);
  for (int style = 0; style < 4; ++style) EXPECT_GT(style_count[static_cast<ProducerStyle>(style)], 100) << style;

  gnss::NavigationData ionosphere_only;  // no ephemeris at all: every satellite must come from its given state
  ionosphere_only.ionosphere = navigation.data.ionosphere;
  const app::ReplayResult raw_run = app::runReplay(observations.epochs, navigation.data, imu, options);
  const app::ReplayResult precomputed_run = app::runReplay(precomputed, ionosphere_only, imu, options);

  ASSERT_EQ(raw_run.solutions.size(), precomputed_run.solutions.size());
  double max_difference_m = 0.0;
  std::size_t fused = 0;
  for (std::size_t i = 0; i < raw_run.solutions.size(); ++i) {
    const EpochSolution& raw = raw_run.solutions[i];
    const EpochSolution& given = precomputed_run.solutions[i];
    ASSERT_EQ(raw.valid, given.valid) << i;
    EXPECT_EQ(raw.satellites_used, given.satellites_used) << i;
    if (!raw.valid) continue;
    if (!raw.gnss_only) ++fused;
    max_difference_m = std::max(max_difference_m, (raw.position_ecef_m - given.position_ecef_m).norm());
  }
  std::printf("precomputed vs raw: %zu solutions (%zu fused), max position difference %.6f m\n",
              raw_run.solutions.size(), fused, max_difference_m);
  EXPECT_GT(fused, 100u);
  EXPECT_LT(max_difference_m, 0.01);
  test::removeSimulatedDataset(simulated);
}

TEST(PrecomputedSatellites, UnusableGivenStatesAreRejected) {
  gnss::EphemerisStore store;
  gnss::PreparedMeasurement m;
  m.satellite = {gnss::Constellation::kGps, 5};
  m.signal_code = "1C";
  m.pseudorange_m = 2.1e7;
  m.frequency_hz = gnss::kGpsL1FrequencyHz;
  PrecomputedSatelliteState state;
  state.clock_bias_m = 10.0;
  const gnss::GnssTime time = gnss::GnssTime::fromGpsWeekSeconds(2300, 1000.0);
  EXPECT_EQ(gnss::preparePrecomputedSatellite(state, time, store, &m), gnss::MeasurementRejection::kNoEphemeris);
  state.position_ecef_m = {1.5e7, 1.0e7, 1.8e7};
  state.clock_bias_m = PrecomputedSatelliteState::kAbsent;
  EXPECT_EQ(gnss::preparePrecomputedSatellite(state, time, store, &m), gnss::MeasurementRejection::kNoEphemeris);
  state.corrections_applied = gnss::kAppliedSatelliteClock;  // relativity still to add: needs the velocity
  EXPECT_EQ(gnss::preparePrecomputedSatellite(state, time, store, &m), gnss::MeasurementRejection::kNoEphemeris);
  state.velocity_ecef_m_per_s = {1000.0, -2000.0, 2500.0};
  ASSERT_EQ(gnss::preparePrecomputedSatellite(state, time, store, &m), gnss::MeasurementRejection::kNone);
  EXPECT_DOUBLE_EQ(m.satellite_clock_s, gnss::relativisticClockTermS(state.position_ecef_m, state.velocity_ecef_m_per_s));
  EXPECT_FALSE(m.hasRangeRate());  // no Doppler
}

// A producer's pseudorange sigma replaces the variance model's, and the model's persistent and multipath parts
// (the covariance's shared errors, CovarianceOptions) are capped to it, the persistent part first: never more
// shared variance than the measurement has. A producer's sigma above the model's leaves both parts as the model
// has them. Zenith satellite, no C/N0 (no C/N0 term), no ionosphere coefficients.
TEST(PrecomputedSatellites, GivenSigmaCapsTheSharedVarianceParts) {
  const gnss::GnssTime time = gnss::GnssTime::fromGpsWeekSeconds(2300, 1000.0);
  const Eigen::Vector3d receiver(-2.418e6, 5.386e6, 2.405e6);
  gnss::MeasurementModelOptions options;
  options.variance.include_ephemeris_variance = false;
  const auto prepared = [&](double producer_sigma_m) {
    gnss::EphemerisStore store;
    gnss::PreparedMeasurement m;
    m.satellite = {gnss::Constellation::kGps, 7};
    m.signal_code = "1C";
    m.frequency_hz = gnss::kGpsL1FrequencyHz;
    PrecomputedSatelliteState state;
    state.position_ecef_m = receiver.normalized() * (receiver.norm() + 2.02e7);  // at the zenith
    state.velocity_ecef_m_per_s = {0.0, 0.0, 3000.0};
    state.clock_bias_m = 0.0;
    state.corrections_applied = gnss::kAppliedSatelliteClock | gnss::kAppliedRelativity | gnss::kAppliedGroupDelay;
    state.pseudorange_std_m = producer_sigma_m;
    m.pseudorange_m = (state.position_ecef_m - receiver).norm();
    EXPECT_EQ(gnss::preparePrecomputedSatellite(state, time, store, &m), gnss::MeasurementRejection::kNone);
    std::vector<gnss::PreparedMeasurement> measurements{m};
    gnss::applyReceiverGeometry(receiver, time, store.ionosphere(), options, &measurements);
    return measurements.front();
  };
  const gnss::PreparedMeasurement model = prepared(PrecomputedSatelliteState::kAbsent);
  ASSERT_GT(model.pseudorange_persistent_variance_m2, 0.0);
  ASSERT_GT(model.pseudorange_multipath_variance_m2, 0.0);
  ASSERT_GT(model.pseudorange_variance_m2,
            model.pseudorange_persistent_variance_m2 + model.pseudorange_multipath_variance_m2);  // a white part
  const double model_sigma_m = std::sqrt(model.pseudorange_variance_m2);

  const gnss::PreparedMeasurement large = prepared(2.0 * model_sigma_m);
  EXPECT_DOUBLE_EQ(large.pseudorange_variance_m2, 4.0 * model.pseudorange_variance_m2);
  EXPECT_DOUBLE_EQ(large.pseudorange_persistent_variance_m2, model.pseudorange_persistent_variance_m2);
  EXPECT_DOUBLE_EQ(large.pseudorange_multipath_variance_m2, model.pseudorange_multipath_variance_m2);

  // Between the persistent part and the two parts together: the multipath part gets what is left, no white part.
  const double between_m2 =
      model.pseudorange_persistent_variance_m2 + 0.5 * model.pseudorange_multipath_variance_m2;
  const gnss::PreparedMeasurement between = prepared(std::sqrt(between_m2));
  EXPECT_NEAR(between.pseudorange_variance_m2, between_m2, 1e-12);
  EXPECT_DOUBLE_EQ(between.pseudorange_persistent_variance_m2, model.pseudorange_persistent_variance_m2);
  EXPECT_NEAR(between.pseudorange_multipath_variance_m2, 0.5 * model.pseudorange_multipath_variance_m2, 1e-12);

  // Below the persistent part: all of it persistent, no multipath.
  const gnss::PreparedMeasurement small = prepared(0.5 * std::sqrt(model.pseudorange_persistent_variance_m2));
  EXPECT_NEAR(small.pseudorange_persistent_variance_m2, small.pseudorange_variance_m2, 1e-15);
  EXPECT_EQ(small.pseudorange_multipath_variance_m2, 0.0);
}

TEST(PrecomputedSatellites, RelativisticTermMatchesTheKeplerForm) {
  // -2 r.v / c^2 against the broadcast form F e sqrt(A) sin E of a Kepler ephemeris, at several instants.
  gnss::KeplerEphemeris e;
  e.satellite = {gnss::Constellation::kGps, 3};
  e.toe = e.toc = gnss::GnssTime::fromGpsWeekSeconds(2300, 0.0);
  e.week = 2300;
  e.sqrt_semi_major_axis_sqrt_m = 5153.6;
  e.eccentricity = 0.02;
  e.inclination_rad = 0.96;
  e.mean_anomaly_rad = 0.3;
  for (double t = 0.0; t < 7200.0; t += 900.0) {
    const gnss::SatelliteState state = gnss::keplerSatelliteState(e, e.toe + t);
    EXPECT_NEAR(gnss::relativisticClockTermS(state.position_m, state.velocity_m_per_s), state.relativistic_correction_s,
                1e-11) << t;
  }
}

}  // namespace
}  // namespace rfgo::estimator
