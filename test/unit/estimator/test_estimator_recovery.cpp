// The estimator's state machine on an exact synthetic drive with faults injected: receiver clock jumps,
// GNSS outages, IMU gaps, and epochs out of order.
#include <gtest/gtest.h>

#include "rfgo/app/offline_replay.h"
#include "rfgo/estimator/sliding_window_estimator.h"
#include "synthetic_drive.h"

namespace rfgo::estimator {
namespace {
using app::ReplayResult;
using app::runReplay;

EstimatorOptions exactOptions(const test::SyntheticDrive& drive) {
  EstimatorOptions options;
  options.spp.measurement.apply_ionosphere = false;
  options.spp.measurement.apply_troposphere = false;
  options.gravity_m_per_s2 = drive.gravity_m_per_s2;
  options.window_size = 10;
  return options;
}

double positionError(const test::SyntheticDrive& drive, const EpochSolution& solution, double t) {
  const geodesy::LocalEnuFrame truth(drive.origin);
  return (truth.ecefToEnu(solution.position_ecef_m) - drive.positionEnu(t)).norm();
}

gnss::NavigationData navigationOf(const test::SyntheticDrive& drive) {
  gnss::NavigationData navigation;
  navigation.kepler = drive.ephemerides;
  return navigation;
}

TEST(EstimatorRecovery, MillisecondClockJumpIsAbsorbedWithoutReinitializing) {
  test::SyntheticDrive drive;
  drive.clock_step_at_s = 30.0;
  drive.clock_step_m = 299792.458;  // 1 ms
  drive.generate();
  const ReplayResult result = runReplay(drive.epochs, navigationOf(drive), drive.imu, exactOptions(drive));
  for (std::size_t e = 1; e < result.solutions.size(); ++e) {
    EXPECT_EQ(result.solutions[e].state, EstimatorState::kRunning) << e << ": " << result.solutions[e].state_reason;
    EXPECT_LT(positionError(drive, result.solutions[e], static_cast<double>(e)), 0.05) << "epoch " << e;
  }
}

TEST(EstimatorRecovery, GnssOutageIsBridgedAndReported) {
  test::SyntheticDrive drive;
  drive.generate();
  for (std::size_t e = 30; e < 40; ++e) drive.epochs[e].satellites.clear();  // 10 s without any satellite
  const ReplayResult result = runReplay(drive.epochs, navigationOf(drive), drive.imu, exactOptions(drive));
  for (std::size_t e = 30; e < 40; ++e) {
    EXPECT_EQ(result.solutions[e].state, EstimatorState::kDegraded) << result.solutions[e].state_reason;
    EXPECT_TRUE(result.solutions[e].valid);
    EXPECT_EQ(result.solutions[e].satellites_used, 0);
    // Exact IMU: the bridged position stays within centimetres.
    EXPECT_LT(positionError(drive, result.solutions[e], static_cast<double>(e)), 0.05) << "epoch " << e;
  }
  EXPECT_NE(result.solutions[39].state_reason.find("outage"), std::string::npos) << result.solutions[39].state_reason;
  EXPECT_EQ(result.solutions[40].state, EstimatorState::kRunning);
  EXPECT_GE(result.solutions[40].satellites_used, 8);
}

TEST(EstimatorRecovery, ImuGapReinitializesAndRecovers) {
  test::SyntheticDrive drive;
  drive.generate();
  const double gap_start = drive.start.gpsSeconds() + 20.2, gap_end = drive.start.gpsSeconds() + 23.6;
  std::vector<imu::ImuSample> with_gap;
  for (const imu::ImuSample& sample : drive.imu) {
    if (sample.time_s < gap_start || sample.time_s > gap_end) with_gap.push_back(sample);
  }
  const ReplayResult result = runReplay(drive.epochs, navigationOf(drive), with_gap, exactOptions(drive));
  bool reinitialized = false;
  for (std::size_t e = 21; e <= 24; ++e) {
    reinitialized = reinitialized || result.solutions[e].state_reason.find("IMU gap") != std::string::npos;
  }
  EXPECT_TRUE(reinitialized) << "the IMU gap must be reported";
  // Every epoch still has a position (GNSS-only while re-aligning), and the fused state comes back.
  for (const EpochSolution& solution : result.solutions) EXPECT_TRUE(solution.valid) << solution.state_reason;
  for (std::size_t e = 30; e < result.solutions.size(); ++e) {
    EXPECT_EQ(result.solutions[e].state, EstimatorState::kRunning) << result.solutions[e].state_reason;
    EXPECT_LT(positionError(drive, result.solutions[e], static_cast<double>(e)), 0.05);
  }
}

TEST(EstimatorRecovery, RejectsRepeatedEpochsAndOldImuSamples) {
  test::SyntheticDrive drive;
  drive.duration_s = 10.0;
  drive.generate();
  SlidingWindowEstimator estimator(exactOptions(drive));
  estimator.addNavigation(navigationOf(drive));
  for (const imu::ImuSample& sample : drive.imu) estimator.addImuSample(sample);
  estimator.addImuSample(drive.imu.front());  // older than the newest: rejected and counted
  EXPECT_EQ(estimator.rejectedImuSamples(), 1u);
  for (const gnss::ObservationEpoch& epoch : drive.epochs) estimator.processEpoch(epoch);
  const EpochSolution repeated = estimator.processEpoch(drive.epochs.back());
  EXPECT_FALSE(repeated.valid);
  EXPECT_NE(repeated.state_reason.find("not after"), std::string::npos) << repeated.state_reason;
  EXPECT_EQ(estimator.state(), EstimatorState::kRunning);
}

TEST(EstimatorRecovery, WaitsForEphemerisThenAligns) {
  test::SyntheticDrive drive;
  drive.duration_s = 10.0;
  drive.generate();
  SlidingWindowEstimator estimator(exactOptions(drive));
  std::size_t next_imu = 0;
  auto feed = [&](const gnss::ObservationEpoch& epoch) {
    while (next_imu < drive.imu.size() && drive.imu[next_imu].time_s <= epoch.time.gpsSeconds() + 0.05) {
      estimator.addImuSample(drive.imu[next_imu++]);
    }
    return estimator.processEpoch(epoch);
  };
  for (std::size_t e = 0; e < 3; ++e) {
    const EpochSolution solution = feed(drive.epochs[e]);
    EXPECT_EQ(solution.state, EstimatorState::kWaitingForEphemeris);
    EXPECT_FALSE(solution.valid);
    EXPECT_NE(solution.state_reason.find("ephemeris"), std::string::npos) << solution.state_reason;
  }
  for (const gnss::KeplerEphemeris& ephemeris : drive.ephemerides) estimator.addEphemeris(ephemeris);
  EXPECT_EQ(feed(drive.epochs[3]).state, EstimatorState::kAligning);
  EXPECT_EQ(feed(drive.epochs[4]).state, EstimatorState::kRunning);
  EXPECT_LT(positionError(drive, feed(drive.epochs[5]), 5.0), 0.05);
}

}  // namespace
}  // namespace rfgo::estimator
