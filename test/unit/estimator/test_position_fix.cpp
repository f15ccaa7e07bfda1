// Position fixes (NavSatFix-style) in the core: the checks of makePositionFix by field, the default
// covariance, raw epochs winning in the sequencer, and the loosely coupled fusion of noisy fixes with the
// IMU on the exact synthetic drive (aligned while moving, from the fixes' displacement).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rfgo/estimator/epoch_sequencer.h"
#include "rfgo/estimator/position_fix.h"
#include "synthetic_drive.h"

namespace rfgo::estimator {
namespace {

PositionFixReading goodReading() {
  PositionFixReading reading;
  reading.time = gnss::GnssTime::fromGpsWeekSeconds(2300, 1000.0);
  reading.latitude_deg = 22.3;
  reading.longitude_deg = 114.17;
  reading.altitude_m = 10.0;
  reading.covariance_enu_m2 = {4.0, 0.5, 0.0, 0.5, 9.0, 0.0, 0.0, 0.0, 16.0};
  return reading;
}

/// The field of the single issue a refused reading gives.
std::string refusedField(const PositionFixReading& reading) {
  PositionFix fix;
  InputReport report;
  EXPECT_FALSE(makePositionFix(reading, PositionFixOptions(), "/gnss/navsatfix", &fix, &report));
  EXPECT_EQ(report.issues.size(), 1u);
  if (report.issues.empty()) return "";
  EXPECT_EQ(report.issues.front().source, "/gnss/navsatfix");
  return report.issues.front().field;
}

TEST(PositionFix, KeepsTheReceiversPositionAndCovariance) {
  PositionFix fix;
  InputReport report;
  ASSERT_TRUE(makePositionFix(goodReading(), PositionFixOptions(), "t", &fix, &report));
  EXPECT_TRUE(report.issues.empty());
  const Eigen::Vector3d expected = geodesy::geodeticToEcef({geodesy::degToRad(22.3), geodesy::degToRad(114.17), 10.0});
  EXPECT_LT((fix.position_ecef_m - expected).norm(), 1e-6);
  EXPECT_DOUBLE_EQ(fix.covariance_enu_m2(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(fix.covariance_enu_m2(1, 1), 9.0);
  EXPECT_DOUBLE_EQ(fix.covariance_enu_m2(2, 2), 16.0);
  EXPECT_FALSE(fix.covariance_from_default);
}

TEST(PositionFix, UnknownCovarianceTakesTheConfiguredDefault) {
  PositionFixReading reading = goodReading();
  reading.covariance_known = false;
  reading.covariance_enu_m2.fill(std::numeric_limits<double>::quiet_NaN());  // not looked at
  PositionFixOptions options;
  options.default_horizontal_std_m = 2.0;
  options.default_vertical_std_m = 3.0;
  PositionFix fix;
  InputReport report;
  ASSERT_TRUE(makePositionFix(reading, options, "t", &fix, &report));
  EXPECT_TRUE(fix.covariance_from_default);
  EXPECT_DOUBLE_EQ(fix.covariance_enu_m2(0, 0), 4.0);
  EXPECT_DOUBLE_EQ(fix.covariance_enu_m2(1, 1), 4.0);
  EXPECT_DOUBLE_EQ(fix.covariance_enu_m2(2, 2), 9.0);
  EXPECT_DOUBLE_EQ(fix.covariance_enu_m2(0, 1), 0.0);
}

TEST(PositionFix, RefusesBadFixesNamingTheField) {
  PositionFixReading reading = goodReading();
  reading.has_fix = false;
  EXPECT_EQ(refusedField(reading), "status");
  reading = goodReading();
  reading.latitude_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusedField(reading), "latitude");
  reading = goodReading();
  reading.longitude_deg = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusedField(reading), "longitude");
  reading = goodReading();
  reading.altitude_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusedField(reading), "altitude");
  reading = goodReading();
  reading.latitude_deg = 91.0;
  EXPECT_EQ(refusedField(reading), "latitude");
  reading = goodReading();
  reading.covariance_enu_m2[0] = -1.0;
  EXPECT_EQ(refusedField(reading), "position_covariance[0]");
  reading = goodReading();
  reading.covariance_enu_m2[8] = 0.0;
  EXPECT_EQ(refusedField(reading), "position_covariance[8]");
  reading = goodReading();
  reading.covariance_enu_m2[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusedField(reading), "position_covariance[1]");
  reading = goodReading();
  reading.covariance_enu_m2[1] = reading.covariance_enu_m2[3] = 10.0;  // |correlation| > 1
  EXPECT_EQ(refusedField(reading), "position_covariance");
}

EstimatorOptions exactOptions(const test::SyntheticDrive& drive) {
  EstimatorOptions options;
  options.gravity_m_per_s2 = drive.gravity_m_per_s2;
  options.window_size = 20;
  options.solver.max_solver_time_s = 1e9;
  return options;
}

/// Fixes of the drive's antenna every epoch time, with white noise of `noise_m` per axis, as a receiver
/// would publish them (covariance known).
std::vector<PositionFix> noisyFixes(const test::SyntheticDrive& drive, double noise_m) {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, noise_m);
  const geodesy::LocalEnuFrame frame(drive.origin);
  std::vector<PositionFix> fixes;
  for (const gnss::ObservationEpoch& epoch : drive.epochs) {
    PositionFix fix;
    fix.time = epoch.time;
    const Eigen::Vector3d truth = drive.antennaPositionEnu(epoch.time - drive.start);
    fix.position_ecef_m = frame.enuToEcef(truth + Eigen::Vector3d(noise(random), noise(random), noise(random)));
    fix.covariance_enu_m2 = Eigen::Matrix3d::Identity() * noise_m * noise_m;
    fixes.push_back(fix);
  }
  return fixes;
}

/// The drive's IMU and `fixes` through a sequencer in time order (data time as the clock), then flushed.
std::vector<EpochSolution> runFixes(EpochSequencer* sequencer, const test::SyntheticDrive& drive,
                                    const std::vector<PositionFix>& fixes) {
  std::vector<EpochSolution> outputs;
  std::size_t f = 0;
  for (const imu::ImuSample& sample : drive.imu) {
    while (f < fixes.size() && fixes[f].time.gpsSeconds() <= sample.time_s) {
      sequencer->addPositionFix(fixes[f], fixes[f].time.gpsSeconds());
      ++f;
    }
    sequencer->addImu(sample);
    for (const EpochSolution& s : sequencer->release(sample.time_s)) outputs.push_back(s);
  }
  for (const EpochSolution& s : sequencer->flush()) outputs.push_back(s);
  return outputs;
}

TEST(PositionFixFusion, FusesNoisyFixesWithTheImuBetterThanTheFixes) {
  test::SyntheticDrive drive;
  drive.duration_s = 90.0;
  drive.generate();
  const double noise_m = 2.0;
  const std::vector<PositionFix> fixes = noisyFixes(drive, noise_m);
  EpochSequencer sequencer(exactOptions(drive));
  const std::vector<EpochSolution> outputs = runFixes(&sequencer, drive, fixes);
  EXPECT_EQ(sequencer.processedPositionFixes(), fixes.size());
  const geodesy::LocalEnuFrame frame(drive.origin);
  double fused_sum = 0.0, fix_sum = 0.0;
  std::size_t fused = 0, first_fused = outputs.size();
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const EpochSolution& s = outputs[i];
    if (isPrediction(s)) continue;
    EXPECT_TRUE(s.from_position_fix);
    EXPECT_EQ(s.satellites_used, 0);
    if (!s.valid || s.gnss_only || s.state != EstimatorState::kRunning) continue;
    first_fused = std::min(first_fused, i);
    const Eigen::Vector3d truth = drive.antennaPositionEnu(s.time - drive.start);
    fused_sum += (frame.ecefToEnu(s.position_ecef_m) - drive.positionEnu(s.time - drive.start)).head<2>().squaredNorm();
    for (const PositionFix& fix : fixes) {
      if (fix.time == s.time) fix_sum += (frame.ecefToEnu(fix.position_ecef_m) - truth).head<2>().squaredNorm();
    }
    ++fused;
  }
  ASSERT_GT(fused, fixes.size() * 8 / 10) << "aligned from the fixes' displacement within the first seconds";
  const double fused_rmse = std::sqrt(fused_sum / fused), fix_rmse = std::sqrt(fix_sum / fused);
  std::printf("synthetic circle, fixes with %.1f m noise: fused 2D RMSE %.3f m, fixes %.3f m, %zu fused\n", noise_m,
              fused_rmse, fix_rmse, fused);
  // Measured: 2.20 m against 3.10 m (0.71); fixes echoed unfused would give 1.0.
  EXPECT_LT(fused_rmse, 0.8 * fix_rmse);
  EXPECT_EQ(outputs[first_fused].status_reason, StatusReason::kAlignedFromPositionFix) << outputs[first_fused].state_reason;
}

TEST(PositionFixFusion, RawEpochsWin) {
  test::SyntheticDrive drive;
  drive.duration_s = 20.0;
  drive.generate();
  EstimatorOptions options = exactOptions(drive);
  options.position_fix.raw_epoch_precedence_s = 5.0;
  EpochSequencer sequencer(options);
  const std::vector<PositionFix> fixes = noisyFixes(drive, 1.0);
  // A fix before any raw epoch is queued; the raw epoch at its time takes it out of the queue.
  EXPECT_TRUE(sequencer.addPositionFix(fixes[0], 0.0));
  EXPECT_TRUE(sequencer.addEpoch(drive.epochs[2], 0.0));
  EXPECT_EQ(sequencer.pendingEpochs(), 1u);
  EXPECT_EQ(sequencer.ignoredPositionFixes(), 1u);
  // Fixes within 5 s of the newest raw epoch are ignored; one 6 s later is taken.
  EXPECT_FALSE(sequencer.addPositionFix(fixes[5], 0.0));
  EXPECT_EQ(sequencer.ignoredPositionFixes(), 2u);
  const double interval_s = drive.epochs[1].time - drive.epochs[0].time;
  const std::size_t later = 2 + static_cast<std::size_t>(std::ceil(6.0 / interval_s));
  ASSERT_LT(later, fixes.size());
  EXPECT_TRUE(sequencer.addPositionFix(fixes[later], 0.0));
  EXPECT_EQ(sequencer.pendingEpochs(), 2u);
  // Off: every fix is ignored.
  options.position_fix.enabled = false;
  EpochSequencer off(options);
  EXPECT_FALSE(off.addPositionFix(fixes[0], 0.0));
  EXPECT_EQ(off.ignoredPositionFixes(), 1u);
  EXPECT_EQ(off.pendingEpochs(), 0u);
}

}  // namespace
}  // namespace rfgo::estimator
