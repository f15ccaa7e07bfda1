// The shared measurement gate: reports, the clock warm start (a clock not continued restarts at the median
// innovation), receiver clock jumps (shared: one common step; independent: a restart), the gross-error test
// and non-finite inputs, on hand-made measurements around a known receiver.
#include <gtest/gtest.h>

#include <cmath>

#include "rfgo/estimator/measurement_gate.h"
#include "rfgo/gnss/observation_model.h"

namespace rfgo::estimator {
namespace {

const Eigen::Vector3d kReceiver(-2418000.0, 5385000.0, 2405000.0);

// A usable GPS (or `constellation`) measurement whose corrected pseudorange is the modelled range + `clock_m`
// + `error_m`.
gnss::PreparedMeasurement measurement(int prn, double clock_m, double error_m,
                                      gnss::Constellation constellation = gnss::Constellation::kGps) {
  gnss::PreparedMeasurement m;
  m.satellite = {constellation, prn};
  m.satellite_valid = m.usable = true;
  const double angle = 0.7 * prn;
  m.satellite_state.position_m = kReceiver.normalized() * 2.6e7 + Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.3) * 6e6;
  m.corrected_pseudorange_m = gnss::modelledRangeM(m.satellite_state.position_m, kReceiver) + clock_m + error_m;
  m.pseudorange_variance_m2 = 4.0;
  m.corrected_range_rate_m_per_s = 1.0;
  m.range_rate_variance_m2_per_s2 = 0.01;
  return m;
}

struct Gated {
  MeasurementGateResult result;
  std::vector<SatelliteResidualReport> reports;
  std::array<double, gnss::kConstellationCount> clocks{};
};

Gated gate(const std::vector<gnss::PreparedMeasurement>& prepared, const ClockContinuity& continuity,
           const MeasurementGateOptions& options, std::array<double, gnss::kConstellationCount> clocks) {
  Gated out;
  out.clocks = clocks;
  out.result = gateMeasurements(prepared, kReceiver, continuity, options, &out.clocks, &out.reports);
  return out;
}

constexpr int kGps = static_cast<int>(gnss::Constellation::kGps);
constexpr int kGalileo = static_cast<int>(gnss::Constellation::kGalileo);

TEST(MeasurementGate, ANewClockRestartsAtTheMedianInnovation) {
  std::vector<gnss::PreparedMeasurement> prepared;
  for (int prn = 1; prn <= 5; ++prn) prepared.push_back(measurement(prn, 1234.0, 0.1 * prn));
  const Gated g = gate(prepared, ClockContinuity{}, MeasurementGateOptions{}, {});
  EXPECT_TRUE(g.result.clock_restarted[kGps]);
  EXPECT_NEAR(g.clocks[kGps], 1234.0 + 0.3, 1e-6);  // the upper median of 0.1 ... 0.5
  EXPECT_EQ(g.result.accepted.size(), 5u);
  ASSERT_EQ(g.reports.size(), 5u);
  for (const GatedMeasurement& accepted : g.result.accepted) {
    EXPECT_EQ(accepted.clock_index, kGps);
    EXPECT_EQ(g.reports[accepted.report_index].usage, SignalUsage::kUsed);
    EXPECT_DOUBLE_EQ(accepted.measurement.pseudorange_sigma_m, 2.0);
  }
}

TEST(MeasurementGate, AContinuedClockKeepsItsPredictionAndGrossErrorsAreRejected) {
  std::vector<gnss::PreparedMeasurement> prepared;
  for (int prn = 1; prn <= 5; ++prn) prepared.push_back(measurement(prn, 500.0, 0.0));
  prepared.push_back(measurement(6, 500.0, 1500.0));  // beyond the 1000 m gross-error threshold
  ClockContinuity continuity;
  continuity.continued[kGps] = true;
  std::array<double, gnss::kConstellationCount> clocks{};
  clocks[kGps] = 480.0;  // the prediction is 20 m off: within the jump threshold
  const Gated g = gate(prepared, continuity, MeasurementGateOptions{}, clocks);
  EXPECT_FALSE(g.result.clock_restarted[kGps]);
  EXPECT_DOUBLE_EQ(g.clocks[kGps], 480.0);
  EXPECT_EQ(g.result.accepted.size(), 5u);
  EXPECT_EQ(g.reports[5].usage, SignalUsage::kRejected);
  EXPECT_NE(g.reports[5].reason.find("gross error"), std::string::npos) << g.reports[5].reason;
}

TEST(MeasurementGate, IndependentClockJumpRestartsOnlyWithJumpDetection) {
  std::vector<gnss::PreparedMeasurement> prepared;
  for (int prn = 1; prn <= 5; ++prn) prepared.push_back(measurement(prn, 299792.458, 0.0));  // a 1 ms step
  ClockContinuity continuity;
  continuity.continued[kGps] = true;
  const Gated detected = gate(prepared, continuity, MeasurementGateOptions{}, {});
  EXPECT_TRUE(detected.result.clock_restarted[kGps]);
  EXPECT_NEAR(detected.clocks[kGps], 299792.458, 1e-6);
  EXPECT_EQ(detected.result.accepted.size(), 5u);
  MeasurementGateOptions no_detection;
  no_detection.detect_clock_jumps = false;
  const Gated kept = gate(prepared, continuity, no_detection, {});
  EXPECT_FALSE(kept.result.clock_restarted[kGps]);
  EXPECT_DOUBLE_EQ(kept.clocks[kGps], 0.0);  // the prediction is kept: the solve moves the clock
  // The gross-error test is against the clock's common step, not the prediction: all five agree with it.
  EXPECT_EQ(kept.result.accepted.size(), 5u);
  prepared.push_back(measurement(6, 299792.458, 2000.0));
  EXPECT_EQ(gate(prepared, continuity, no_detection, {}).result.accepted.size(), 5u);  // 2 km off the step
}

TEST(MeasurementGate, SharedClockJumpMovesEveryClockAlike) {
  std::vector<gnss::PreparedMeasurement> prepared;
  for (int prn = 1; prn <= 4; ++prn) prepared.push_back(measurement(prn, 299792.458 + 10.0, 0.0));
  for (int prn = 1; prn <= 4; ++prn) prepared.push_back(measurement(prn, 299792.458 + 40.0, 0.0, gnss::Constellation::kGalileo));
  ClockContinuity continuity;
  continuity.shared_reference = kGps;
  continuity.continued[kGps] = continuity.continued[kGalileo] = true;
  std::array<double, gnss::kConstellationCount> clocks{};
  clocks[kGps] = 10.0;
  clocks[kGalileo] = 40.0;
  const Gated g = gate(prepared, continuity, MeasurementGateOptions{}, clocks);
  ASSERT_TRUE(g.result.shared_clock_jumped);
  EXPECT_NEAR(g.result.shared_clock_jump_m, 299792.458, 1e-6);
  EXPECT_NEAR(g.clocks[kGps], 10.0 + 299792.458, 1e-6);
  EXPECT_NEAR(g.clocks[kGalileo], 40.0 + 299792.458, 1e-6);  // the inter-system bias is kept
  EXPECT_FALSE(g.result.clock_restarted[kGps]);
  EXPECT_FALSE(g.result.clock_restarted[kGalileo]);
  EXPECT_EQ(g.result.accepted.size(), 8u);
}

TEST(MeasurementGate, UnusableAndNonFiniteMeasurementsAreReportedNotUsed) {
  std::vector<gnss::PreparedMeasurement> prepared;
  for (int prn = 1; prn <= 4; ++prn) prepared.push_back(measurement(prn, 0.0, 0.0));
  prepared[1].usable = false;
  prepared[1].rejection = gnss::MeasurementRejection::kBelowElevationMask;
  prepared[2].corrected_pseudorange_m = std::numeric_limits<double>::quiet_NaN();
  MeasurementGateOptions no_doppler;
  no_doppler.use_doppler = false;
  const Gated g = gate(prepared, ClockContinuity{}, no_doppler, {});
  ASSERT_EQ(g.reports.size(), 4u);
  EXPECT_EQ(g.reports[1].usage, SignalUsage::kBelowElevationMask);
  EXPECT_EQ(g.reports[2].usage, SignalUsage::kRejected);
  EXPECT_NE(g.reports[2].reason.find("non-finite"), std::string::npos);
  ASSERT_EQ(g.result.accepted.size(), 2u);
  for (const GatedMeasurement& accepted : g.result.accepted) EXPECT_FALSE(accepted.measurement.hasRangeRate());
  EXPECT_TRUE(std::isfinite(g.clocks[kGps]));  // the NaN never reached the clock median
}

TEST(MeasurementGate, QzssUsesTheGpsClockWhenConfigured) {
  const std::vector<gnss::PreparedMeasurement> prepared = {measurement(193, 0.0, 0.0, gnss::Constellation::kQzss)};
  EXPECT_EQ(gate(prepared, {}, MeasurementGateOptions{}, {}).result.accepted.at(0).clock_index, kGps);
  MeasurementGateOptions own_clock;
  own_clock.qzss_shares_gps_clock = false;
  EXPECT_EQ(gate(prepared, {}, own_clock, {}).result.accepted.at(0).clock_index,
            static_cast<int>(gnss::Constellation::kQzss));
}

}  // namespace
}  // namespace rfgo::estimator
