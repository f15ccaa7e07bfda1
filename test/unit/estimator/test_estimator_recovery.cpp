// The estimator's state machine on an exact synthetic drive with faults injected: receiver clock jumps,
// GNSS outages, IMU gaps, and epochs out of order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
  options.solver.max_solver_time_s = 1e9;  // the iteration limit only: no wall time (sanitizer slowdown)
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
  EXPECT_EQ(result.solutions[39].status_reason, StatusReason::kGnssOutage) << result.solutions[39].state_reason;
  EXPECT_EQ(result.solutions[40].state, EstimatorState::kRunning);
  EXPECT_GE(result.solutions[40].satellites_used, 8);
}

/// What the IMU stream offers an epoch at `time_s` whose predecessor is at `previous_s` (runReplay feeds the
/// samples up to 0.05 s past each epoch).
struct ImuAvailability {
  bool reaches_epoch = false;      ///< a sample within maximum_imu_lag_s before the epoch (or just after it)
  bool covers_interval = false;    ///< and no gap longer than maximum_imu_gap_s since the previous epoch
};

ImuAvailability imuAvailability(const std::vector<imu::ImuSample>& imu, double previous_s, double time_s,
                                const EstimatorOptions& options) {
  ImuAvailability availability;
  double newest_fed = -1.0, last_in_interval = previous_s, largest_gap = 0.0;
  for (const imu::ImuSample& sample : imu) {
    if (sample.time_s > time_s + 0.05) break;
    newest_fed = sample.time_s;
    if (sample.time_s >= previous_s) {
      largest_gap = std::max(largest_gap, sample.time_s - last_in_interval);
      last_in_interval = sample.time_s;
    }
  }
  largest_gap = std::max(largest_gap, time_s - last_in_interval);
  availability.reaches_epoch = newest_fed >= time_s - options.initialization.maximum_imu_lag_s;
  availability.covers_interval = availability.reaches_epoch && largest_gap <= options.health.maximum_imu_gap_s;
  return availability;
}

/// Every epoch's state is consistent with the IMU data it had: RUNNING (fused) only with IMU data that
/// reaches the epoch and bridges the interval to the previous one; without IMU data at the epoch, a GNSS-only
/// fix (the satellites are always good here) and never a fused state. Returns the number of fused epochs.
int expectStatesConsistentWithImu(const test::SyntheticDrive& drive, const std::vector<imu::ImuSample>& imu,
                                  const ReplayResult& result, const EstimatorOptions& options) {
  int fused = 0;
  for (std::size_t e = 1; e < result.solutions.size(); ++e) {
    const EpochSolution& solution = result.solutions[e];
    const double t = drive.epochs[e].time.gpsSeconds();
    const ImuAvailability imu_at_epoch = imuAvailability(imu, drive.epochs[e - 1].time.gpsSeconds(), t, options);
    EXPECT_TRUE(solution.valid) << "epoch " << e << ": " << solution.state_reason;
    if (solution.state == EstimatorState::kRunning) {
      ++fused;
      EXPECT_FALSE(solution.gnss_only) << "epoch " << e;
      EXPECT_TRUE(imu_at_epoch.covers_interval) << "epoch " << e << " RUNNING without IMU data: " << solution.state_reason;
    }
    if (!imu_at_epoch.reaches_epoch) {
      EXPECT_TRUE(solution.state == EstimatorState::kReinitializing || solution.state == EstimatorState::kAligning)
          << "epoch " << e << " without IMU data is " << estimatorStateName(solution.state) << ": " << solution.state_reason;
      EXPECT_TRUE(solution.gnss_only) << "epoch " << e << ": " << solution.state_reason;
    }
    if (solution.gnss_only) {
      EXPECT_NE(solution.state, EstimatorState::kRunning) << "epoch " << e;
    }
  }
  return fused;
}

TEST(EstimatorRecovery, ImuGapReinitializesAndRecovers) {
  test::SyntheticDrive drive;
  drive.generate();
  const double gap_start = drive.start.gpsSeconds() + 20.2, gap_end = drive.start.gpsSeconds() + 23.6;
  std::vector<imu::ImuSample> with_gap;
  for (const imu::ImuSample& sample : drive.imu) {
    if (sample.time_s < gap_start || sample.time_s > gap_end) with_gap.push_back(sample);
  }
  const EstimatorOptions options = exactOptions(drive);
  const ReplayResult result = runReplay(drive.epochs, navigationOf(drive), with_gap, options);
  bool reinitialized = false;
  for (std::size_t e = 21; e <= 24; ++e) {
    reinitialized = reinitialized || result.solutions[e].status_reason == StatusReason::kReinitializedImuGap;
  }
  EXPECT_TRUE(reinitialized) << "the IMU gap must be reported";
  // Every epoch inside and after the gap: GNSS-only fixes while the IMU data does not reach the epoch
  // (21, 22, 23), never a fused state on the samples from before the gap, and the fused state back after it.
  expectStatesConsistentWithImu(drive, with_gap, result, options);
  for (std::size_t e = 21; e <= 23; ++e) {
    EXPECT_TRUE(result.solutions[e].gnss_only) << "epoch " << e << ": " << result.solutions[e].state_reason;
  }
  for (std::size_t e = 26; e < result.solutions.size(); ++e) {
    EXPECT_EQ(result.solutions[e].state, EstimatorState::kRunning) << e << ": " << result.solutions[e].state_reason;
  }
  for (std::size_t e = 30; e < result.solutions.size(); ++e) {
    EXPECT_LT(positionError(drive, result.solutions[e], static_cast<double>(e)), 0.05);
  }
}

TEST(EstimatorRecovery, ImuStreamEndingBeforeTheGnssLeavesGnssOnlyFixes) {
  test::SyntheticDrive drive;
  drive.generate();
  const double imu_end = drive.start.gpsSeconds() + 30.5;
  std::vector<imu::ImuSample> truncated;
  for (const imu::ImuSample& sample : drive.imu) {
    if (sample.time_s <= imu_end) truncated.push_back(sample);
  }
  const EstimatorOptions options = exactOptions(drive);
  const ReplayResult result = runReplay(drive.epochs, navigationOf(drive), truncated, options);
  const int fused = expectStatesConsistentWithImu(drive, truncated, result, options);
  for (std::size_t e = 1; e <= 30; ++e) {
    EXPECT_EQ(result.solutions[e].state, EstimatorState::kRunning) << e << ": " << result.solutions[e].state_reason;
  }
  // After the IMU stream ended: every epoch a GNSS-only fix, no re-alignment on the stale samples.
  for (std::size_t e = 31; e < result.solutions.size(); ++e) {
    const EpochSolution& solution = result.solutions[e];
    EXPECT_TRUE(solution.valid && solution.gnss_only) << "epoch " << e << ": " << solution.state_reason;
    EXPECT_EQ(solution.state, EstimatorState::kReinitializing) << "epoch " << e << ": " << solution.state_reason;
  }
  EXPECT_EQ(fused, 30) << "fused exactly the epochs 1..30 that the IMU reaches (epoch 0 measures the acceleration)";
}

TEST(EstimatorRecovery, StandingReceiverIsFusedFromTheSecondEpoch) {
  test::SyntheticDrive drive;
  drive.speed_m_per_s = 0.0;  // at rest at the origin for the whole minute
  drive.generate();
  const ReplayResult result = runReplay(drive.epochs, navigationOf(drive), drive.imu, exactOptions(drive));
  EXPECT_TRUE(result.solutions[0].gnss_only) << "the first epoch measures the acceleration";
  for (std::size_t e = 1; e < result.solutions.size(); ++e) {
    const EpochSolution& solution = result.solutions[e];
    EXPECT_EQ(solution.state, EstimatorState::kRunning) << e << ": " << solution.state_reason;
    EXPECT_FALSE(solution.gnss_only) << e;
    EXPECT_TRUE(solution.status_reason == StatusReason::kTrackingHeadingUnknown ||
                (e == 1 && solution.status_reason == StatusReason::kAligned))
        << e << ": " << solution.state_reason;
    EXPECT_LT(positionError(drive, solution, static_cast<double>(e)), 0.05) << "epoch " << e;
    EXPECT_LT(solution.velocity_enu_m_per_s.norm(), 0.01) << "epoch " << e;
    // Roll and pitch from gravity: the body z axis stays up.
    EXPECT_GT((solution.orientation_body_to_enu * Eigen::Vector3d::UnitZ()).z(), std::cos(0.01)) << "epoch " << e;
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
  EXPECT_EQ(repeated.status_reason, StatusReason::kEpochNotAfterPrevious) << repeated.state_reason;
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
    EXPECT_EQ(solution.status_reason, StatusReason::kWaitingForEphemeris) << solution.state_reason;
  }
  for (const gnss::KeplerEphemeris& ephemeris : drive.ephemerides) estimator.addEphemeris(ephemeris);
  EXPECT_EQ(feed(drive.epochs[3]).state, EstimatorState::kAligning);
  EXPECT_EQ(feed(drive.epochs[4]).state, EstimatorState::kRunning);
  EXPECT_LT(positionError(drive, feed(drive.epochs[5]), 5.0), 0.05);
}

}  // namespace
}  // namespace rfgo::estimator
