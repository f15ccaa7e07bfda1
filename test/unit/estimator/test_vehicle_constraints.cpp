// The vehicle constraints (wheel speed, non-holonomic) on simulated drives with GNSS outages: the tunnel of
// tunnel_outage and a 60 s outage on the open-sky drive, scored against the simulator's truth, and the keyframes
// that bridge the outage saying what they are.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario_variant.h"
#include "simulated_replay.h"
#include "rfgo/app/configuration_loader.h"
#include "rfgo/app/offline_replay.h"
#include "rfgo/app/solution_trajectory.h"
#include "rfgo/eval/error_metrics.h"
#include "rfgo/eval/trajectory_io.h"
#include "test_support.h"

namespace rfgo::estimator {
namespace {
namespace fs = std::filesystem;

enum class Constraints { kNone, kNonHolonomic, kWheelSpeedAndNonHolonomic };

struct OutageRun {
  app::ReplayResult replay;
  eval::MatchResult match;
  double rmse_2d_m = 0.0, max_2d_m = 0.0;
  double error_at_outage_end_m = -1.0;   ///< 2D error at the last outage epoch
  double mean_nees_2d_in_outage = 0.0;   ///< over the outage's epochs with a covariance
  int constrained_outage_keyframes = 0;  ///< solutions with kGnssOutageVehicleConstrained
};

EstimatorOptions driveOptions(Constraints constraints) {
  EstimatorOptions options = test::simulatedDriveOptions();  // with rfgo_sim's odometer (vehicle section)
  options.vehicle.non_holonomic.enabled = constraints != Constraints::kNone;
  options.vehicle.wheel_speed.enabled = constraints == Constraints::kWheelSpeedAndNonHolonomic;
  return options;
}

OutageRun run(const test::SimulatedDataset& dataset, Constraints constraints, double outage_start_s, double outage_end_s,
              const EstimatorOptions& options) {
  OutageRun result;
  result.replay = app::runReplay(test::replayInputsOf(dataset, constraints == Constraints::kWheelSpeedAndNonHolonomic), options);
  result.match = test::matchToTruth(dataset, result.replay.solutions);
  const eval::MethodMetrics metrics = eval::computeMetrics("run", result.match);
  result.rmse_2d_m = metrics.horizontal.rmse_m;
  result.max_2d_m = metrics.horizontal.max_m;
  double nees_sum = 0.0;
  int nees_count = 0;
  for (const eval::MatchedEpoch& epoch : result.match.epochs) {
    const double t = epoch.time.gpsSeconds();
    if (t < outage_start_s - 0.01 || t > outage_end_s + 0.01) continue;
    if (std::abs(t - outage_end_s) < 0.01) result.error_at_outage_end_m = epoch.horizontal_error_m;
    if (epoch.nees_2d && std::isfinite(*epoch.nees_2d)) {
      nees_sum += *epoch.nees_2d;
      ++nees_count;
    }
  }
  result.mean_nees_2d_in_outage = nees_count > 0 ? nees_sum / nees_count : -1.0;
  for (const EpochSolution& solution : result.replay.solutions) {
    result.constrained_outage_keyframes += solution.status_reason == StatusReason::kGnssOutageVehicleConstrained;
  }
  return result;
}

OutageRun run(const test::SimulatedDataset& dataset, Constraints constraints, double outage_start_s, double outage_end_s) {
  return run(dataset, constraints, outage_start_s, outage_end_s, driveOptions(constraints));
}

void print(const char* name, const OutageRun& r) {
  std::printf("%-40s 2D RMSE %.2f m, max %.2f m, at the outage's end %.2f m, outage NEES %.2f, %d constrained outage "
              "keyframes\n", name, r.rmse_2d_m, r.max_2d_m, r.error_at_outage_end_m, r.mean_nees_2d_in_outage,
              r.constrained_outage_keyframes);
}

// tunnel_outage: 30 s without GNSS from 120 s on a straight at 60 km/h.
constexpr double kTunnelStartS = 120.0, kTunnelEndS = 150.0;

TEST(VehicleConstraints, WheelSpeedAndNonHolonomicBridgeTheTunnel) {
  const test::SimulatedDataset dataset = test::simulate("tunnel_outage");
  ASSERT_TRUE(dataset.ok()) << dataset.describe();
  const double start = 352800.0 + 2300 * 604800.0;
  const OutageRun imu_only = run(dataset, Constraints::kNone, start + kTunnelStartS, start + kTunnelEndS);
  const OutageRun both = run(dataset, Constraints::kWheelSpeedAndNonHolonomic, start + kTunnelStartS, start + kTunnelEndS);
  print("tunnel_outage, IMU only", imu_only);
  print("tunnel_outage, wheel speed + NHC", both);
  EXPECT_EQ(imu_only.constrained_outage_keyframes, 0);
  EXPECT_NEAR(both.constrained_outage_keyframes, 30, 1);  // one keyframe per missing epoch, and it says so
  EXPECT_LE(both.rmse_2d_m, 0.85);
  EXPECT_LT(both.error_at_outage_end_m, imu_only.error_at_outage_end_m);
  EXPECT_LT(both.max_2d_m, imu_only.max_2d_m);
  EXPECT_GT(both.mean_nees_2d_in_outage, 0.1);  // the covariance grows with the outage, not far beyond the error
  EXPECT_LT(both.mean_nees_2d_in_outage, 3.0);
}

// With a gyro of the grade config/sim/imu_noise_mems.yaml describes (0.3 deg/sqrt(h)), the heading no longer drifts
// by the simulated gyro's 5 deg/sqrt(h) angle random walk through the tunnel: the wheels and the NHC then hold the
// whole outage to a metre.
TEST(VehicleConstraints, WithAnAutomotiveGyroTheTunnelStaysWithinAMetreAndAHalf) {
  const fs::path noise = test::scratchDirectory("automotive_gyro") / "imu_noise_automotive.yaml";
  std::ofstream(noise) << "gyro_noise_density: 8.7e-5\ngyro_random_walk: 2.0e-5\naccel_noise_density: 3.0e-3\n"
                          "accel_random_walk: 1.0e-4\nrate_hz: 100\n";
  const auto [dataset, scenario] = test::simulateVariant("tunnel_outage", "tunnel_outage_automotive_gyro",
                                                         [&](YAML::Node& s) { s["imu"]["noise_yaml"] = noise.string(); });
  ASSERT_TRUE(dataset.ok());
  const double start = 352800.0 + 2300 * 604800.0;
  // The estimator's noise model is the simulated IMU's.
  const auto with_gyro = [&](Constraints constraints) {
    EstimatorOptions options = driveOptions(constraints);
    options.imu_noise = imu::loadImuNoiseYaml(noise.string());
    return run(dataset, constraints, start + kTunnelStartS, start + kTunnelEndS, options);
  };
  const OutageRun nhc = with_gyro(Constraints::kNonHolonomic);
  const OutageRun both = with_gyro(Constraints::kWheelSpeedAndNonHolonomic);
  print("tunnel_outage (0.3 deg/sqrt(h) gyro), NHC", nhc);
  print("tunnel_outage (0.3 deg/sqrt(h) gyro), wheel + NHC", both);
  EXPECT_LE(both.max_2d_m, 1.5);
  EXPECT_LE(both.rmse_2d_m, 0.85);
  EXPECT_LT(both.error_at_outage_end_m, nhc.error_at_outage_end_m);
}

TEST(VehicleConstraints, SixtySecondOutageOnTheOpenSkyDrive) {
  const auto [dataset, scenario] = test::simulateVariant("open_sky", "open_sky_outage_60s", [](YAML::Node& s) {
    YAML::Node outage;
    outage["start_s"] = 240.0;
    outage["duration_s"] = 60.0;
    s["gnss"]["outages"].push_back(outage);
  });
  ASSERT_TRUE(dataset.ok());
  const double start = 352800.0 + 2300 * 604800.0 + 240.0, end = start + 60.0;
  const OutageRun imu_only = run(dataset, Constraints::kNone, start, end);
  const OutageRun nhc = run(dataset, Constraints::kNonHolonomic, start, end);
  const OutageRun both = run(dataset, Constraints::kWheelSpeedAndNonHolonomic, start, end);
  print("open sky, 60 s outage, IMU only", imu_only);
  print("open sky, 60 s outage, NHC", nhc);
  print("open sky, 60 s outage, wheel speed + NHC", both);
  EXPECT_GT(imu_only.error_at_outage_end_m, 30.0);  // what the constraints are for
  EXPECT_LE(nhc.error_at_outage_end_m, 30.0);
  EXPECT_LE(both.error_at_outage_end_m, 5.0);
  for (const OutageRun* r : {&nhc, &both}) {
    EXPECT_GT(r->mean_nees_2d_in_outage, 0.2);
    EXPECT_LT(r->mean_nees_2d_in_outage, 3.0);
  }
}

}  // namespace
}  // namespace rfgo::estimator
