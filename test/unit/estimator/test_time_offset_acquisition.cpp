// The start-up calibration (startup_calibration.h) on the simulated open-sky drive: IMU stamps offset by
// -1.0 ... +1.0 s are found within 10 ms by the acquisition, and the fused 2D RMSE stays within 5 % of the
// synchronised run; the live arrival order gives the offline outputs, restarts included; an IMU mounted yaw 90, yaw 180 and roll 180 deg off the configured rotation is detected
// within 2 deg, and with mounting.estimate the fused 2D RMSE is within 10 % of the correctly configured run.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>

#include "rfgo/app/configuration_loader.h"
#include "rfgo/app/offline_replay.h"
#include "rfgo/estimator/mounting_detection.h"
#include "rfgo/estimator/startup_calibration.h"
#include "live_arrival_order.h"
#include "simulated_drive.h"
#include "simulated_replay.h"

namespace rfgo::estimator {
namespace {

EstimatorOptions driveOptions() { return test::simulatedDriveOptions(); }
const test::SimulatedDrive& openSky() { return test::openSkyDrive(); }

/// 2D RMSE of every valid output against the truth [m].
double horizontalRmse(const test::SimulatedDrive& drive, const app::ReplayResult& replay) {
  double sum = 0.0;
  int count = 0;
  for (const EpochSolution& solution : replay.solutions) {
    if (!solution.valid) continue;
    const Eigen::Vector3d error = drive.errorEnu(solution);
    if (!error.allFinite()) continue;
    sum += error.head<2>().squaredNorm();
    ++count;
  }
  return count > 0 ? std::sqrt(sum / count) : std::nan("");
}

/// The drive's IMU with stamps = true time - offset_s (GNSS time = stamp + offset_s) and the axes of a sensor
/// mounted with f_body = sensor_to_body f_sensor.
std::vector<imu::ImuSample> sensorImu(double offset_s, const Eigen::Matrix3d& sensor_to_body) {
  std::vector<imu::ImuSample> imu = openSky().imu;
  for (imu::ImuSample& sample : imu) {
    sample.time_s -= offset_s;
    sample.angular_rate_rad_per_s = sensor_to_body.transpose() * sample.angular_rate_rad_per_s;
    sample.specific_force_m_per_s2 = sensor_to_body.transpose() * sample.specific_force_m_per_s2;
  }
  return imu;
}

double synchronisedRmse() {
  EstimatorOptions options = driveOptions();
  options.time_offset_acquisition.enabled = false;
  options.mounting.enabled = false;
  return horizontalRmse(openSky(), app::runReplay(openSky().epochs, openSky().navigation, openSky().imu, options));
}

TEST(TimeOffsetAcquisition, FindsOffsetsUpToOneSecondAndKeepsTheAccuracy) {
  ASSERT_FALSE(openSky().epochs.empty());
  const double reference_m = synchronisedRmse();
  std::printf("| IMU stamp offset [s] | found [s] | error [ms] | sigma [ms] | 2D RMSE [m] (synchronised %.3f) |\n",
              reference_m);
  for (const double offset_s : {-1.0, -0.5, -0.1, 0.0, 0.3, 1.0}) {
    const std::vector<imu::ImuSample> imu = sensorImu(offset_s, Eigen::Matrix3d::Identity());
    const app::ReplayResult replay = app::runReplay(openSky().epochs, openSky().navigation, imu, driveOptions());
    ASSERT_FALSE(replay.solutions.empty());
    const EpochSolution& last = replay.solutions.back();
    const double rmse_m = horizontalRmse(openSky(), replay);
    std::printf("| %+.1f | %+.4f | %+.1f | %.1f | %.3f | %s\n", offset_s, last.imu_time_offset_s,
                1e3 * (last.imu_time_offset_s - offset_s), 1e3 * last.imu_time_offset_std_s, rmse_m,
                last.time_offset_acquisition.c_str());
    EXPECT_NE(last.time_offset_acquisition_state, TimeOffsetAcquisitionState::kKeptConfigured) << offset_s;
    EXPECT_NE(last.time_offset_acquisition_state, TimeOffsetAcquisitionState::kSearching) << offset_s;
    EXPECT_NEAR(last.imu_time_offset_s, offset_s, 0.010) << last.time_offset_acquisition;
    // Until the offset is applied (the drive moves from 30 s; a 1 s error is applied at 45 s) the outputs are
    // those of the stamps as they are, with the IMU factors modelling the undecided offset
    // (searching_offset_std_s); the restart cannot revise them (outputs are not taken back).
    EXPECT_LE(rmse_m, 1.05 * reference_m) << offset_s;
  }
}

// A restart processes the kept inputs again with the change: after the epoch that applied it, the outputs are
// those of a run configured with the applied offset from the start. A correction of -0.5 s moves the IMU half a
// second earlier, so the newest epochs wait in the queue for the IMU (processed again without an output), and
// the output of the epoch that applied it is the old estimator's.
TEST(TimeOffsetAcquisition, ARestartResumesAsTheRunConfiguredWithTheAppliedOffset) {
  ASSERT_FALSE(openSky().epochs.empty());
  const std::vector<imu::ImuSample> imu = sensorImu(-0.5, Eigen::Matrix3d::Identity());
  const app::ReplayResult acquired = app::runReplay(openSky().epochs, openSky().navigation, imu, driveOptions());
  ASSERT_FALSE(acquired.solutions.empty());
  EstimatorOptions configured_options = driveOptions();
  configured_options.imu_time_offset_s = acquired.solutions.back().imu_time_offset_s;
  configured_options.time_offset_acquisition.enabled = false;
  const app::ReplayResult configured = app::runReplay(openSky().epochs, openSky().navigation, imu, configured_options);
  ASSERT_EQ(acquired.solutions.size(), configured.solutions.size());
  std::size_t applied_at = acquired.solutions.size();
  double largest_difference_m = 0.0;
  for (std::size_t i = 0; i < acquired.solutions.size(); ++i) {
    const EpochSolution& solution = acquired.solutions[i];
    if (applied_at == acquired.solutions.size() && solution.imu_time_offset_s == configured_options.imu_time_offset_s) {
      applied_at = i;
    }
    if (i <= applied_at || !solution.valid) continue;
    ASSERT_TRUE(configured.solutions[i].valid) << i;
    ASSERT_EQ(solution.time, configured.solutions[i].time);
    largest_difference_m = std::max(
        largest_difference_m, (solution.position_ecef_m - configured.solutions[i].position_ecef_m).norm());
  }
  std::printf("applied at output %zu of %zu; largest position difference after it %.2e m\n", applied_at,
              acquired.solutions.size(), largest_difference_m);
  ASSERT_LT(applied_at, acquired.solutions.size() / 2);
  EXPECT_LT(largest_difference_m, 1e-3);
}

// The live arrival order (IMU ahead of the epochs, the wall clock) gives the offline replay's outputs, restarts
// included: the search sees the same IMU (CalibrationRecord::setImuHorizon) and the epochs that wait for the
// re-stamped IMU wait long enough (EpochSequencer::imuWait).
TEST(TimeOffsetAcquisition, LiveArrivalOrderGivesTheOfflineOutputs) {
  ASSERT_FALSE(openSky().epochs.empty());
  for (const double offset_s : {-0.5, 0.3}) {
    const std::vector<imu::ImuSample> imu = sensorImu(offset_s, Eigen::Matrix3d::Identity());
    const app::ReplayResult offline = app::runReplay(openSky().epochs, openSky().navigation, imu, driveOptions());
    const std::vector<EpochSolution> live =
        test::liveArrivalOrderRun(openSky().epochs, openSky().navigation, imu, offset_s, driveOptions());
    const test::LiveAgainstOffline compared = test::compareLiveToOffline(live, offline.solutions);
    std::printf("stamps %+.1f s: %zu live outputs matched to %zu offline, largest difference %.2e m, offsets "
                "%.4f / %.4f s\n", offset_s, compared.matched, compared.offline_valid, compared.largest_difference_m,
                live.back().imu_time_offset_s, offline.solutions.back().imu_time_offset_s);
    EXPECT_GE(compared.matched, compared.offline_valid * 99 / 100);
    EXPECT_LT(compared.largest_difference_m, 1e-3) << offset_s;
  }
}

TEST(TimeOffsetAcquisition, KeepsTheConfiguredOffsetWithoutMotion) {
  const test::SimulatedDrive drive = test::simulateDrive("static");
  ASSERT_FALSE(drive.epochs.empty());
  EstimatorOptions options = driveOptions();
  options.time_offset_acquisition.maximum_duration_s = 60.0;
  options.imu_time_offset_s = 0.25;
  const app::ReplayResult replay = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
  ASSERT_FALSE(replay.solutions.empty());
  const EpochSolution& last = replay.solutions.back();
  EXPECT_EQ(last.time_offset_acquisition_state, TimeOffsetAcquisitionState::kKeptConfigured) << last.time_offset_acquisition;
  EXPECT_NE(last.time_offset_acquisition.find("no motion"), std::string::npos) << last.time_offset_acquisition;
  EXPECT_DOUBLE_EQ(last.imu_time_offset_s, 0.25);
}

/// R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotation(double roll_deg, double pitch_deg, double yaw_deg) {
  return (Eigen::AngleAxisd(geodesy::degToRad(yaw_deg), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(geodesy::degToRad(pitch_deg), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(geodesy::degToRad(roll_deg), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// The mounting found by the calibration of the replay with the configured (identity) rotation.
std::optional<Eigen::Matrix3d> detectedMounting(const std::vector<imu::ImuSample>& imu) {
  const EstimatorOptions options = driveOptions();
  StartupCalibration calibration(options);
  gnss::EphemerisStore ephemerides(options.ephemeris);
  ephemerides.add(openSky().navigation);
  std::size_t next = 0;
  for (const gnss::ObservationEpoch& epoch : openSky().epochs) {
    while (next < imu.size() && imu[next].time_s <= epoch.time.gpsSeconds() + 0.05) calibration.addImu(imu[next++]);
    calibration.addEpoch(epoch, ephemerides);
    calibration.evaluate();
    if (calibration.mountingFound()) break;
  }
  return calibration.mountingFound();
}

TEST(MountingDetection, FindsAnUnconfiguredRotationAndEstimatesIt) {
  ASSERT_FALSE(openSky().epochs.empty());
  const double reference_m = synchronisedRmse();
  std::printf("| true mounting (roll, pitch, yaw) | found | error [deg] | 2D RMSE estimated [m] (configured %.3f) |\n",
              reference_m);
  for (const Eigen::Vector3d& rpy : {Eigen::Vector3d(0, 0, 90), Eigen::Vector3d(0, 0, 180), Eigen::Vector3d(180, 0, 0)}) {
    const Eigen::Matrix3d truth = rotation(rpy.x(), rpy.y(), rpy.z());
    const std::vector<imu::ImuSample> imu = sensorImu(0.0, truth);
    const std::optional<Eigen::Matrix3d> found = detectedMounting(imu);
    ASSERT_TRUE(found) << rpy.transpose();
    const double error_deg = rotationDifferenceDeg(*found, truth);
    EstimatorOptions options = driveOptions();
    options.mounting.estimate = true;
    const app::ReplayResult replay = app::runReplay(openSky().epochs, openSky().navigation, imu, options);
    const double rmse_m = horizontalRmse(openSky(), replay);
    const Eigen::Vector3d found_rpy = rollPitchYawDeg(*found);
    std::printf("| %.0f, %.0f, %.0f | %.2f, %.2f, %.2f | %.2f | %.3f | %s\n", rpy.x(), rpy.y(), rpy.z(), found_rpy.x(),
                found_rpy.y(), found_rpy.z(), error_deg, rmse_m, replay.solutions.back().imu_mounting.c_str());
    EXPECT_LT(error_deg, 2.0) << rpy.transpose();
    EXPECT_LE(rmse_m, 1.10 * reference_m) << rpy.transpose();
  }
}

}  // namespace
}  // namespace rfgo::estimator
