// The estimator on the real datasets in ../shared/data (skipped visibly without them):
//  - UrbanNav TST: real u-blox pseudoranges with an IMU synthesized from the SPAN reference (rfgo_sim
//    --reference-imu; the IMU is SYNTHETIC), scored against SPAN on all 485 reference epochs;
//  - the Boulder walk: real IMU and u-blox data, scored against the RTK reference after removing its
//    constant datum offset (see the data README).
#include <map>
#include <gtest/gtest.h>

#include <filesystem>

#include "rfgo/app/offline_replay.h"
#include "rfgo/app/solution_trajectory.h"
#include "rfgo/app/configuration_loader.h"
#include "rfgo/eval/error_metrics.h"
#include "rfgo/eval/rtklib_pos.h"
#include "rfgo/eval/trajectory_io.h"
#include "rfgo/gnss/gnss_time.h"
#include "rfgo/gnss/ubx/ubx_log_reader.h"
#include "rfgo/imu/imu_csv.h"
#include "live_arrival_order.h"
#include "test_support.h"

namespace rfgo::estimator {
namespace {
using app::ReplayInputs;
using app::ReplayResult;
using app::runReplay;
using app::toTrajectory;

namespace fs = std::filesystem;

// The walk's RTK reference (.pos) as a trajectory.
eval::Trajectory rtkReference(const std::string& path) {
  const eval::RtklibPosFile rtk = eval::readRtklibPos(path);
  eval::Trajectory reference;
  for (const eval::RtklibPosRecord& record : rtk.records) {
    eval::TrajectoryPoint point;
    point.time = record.time;
    point.position_ecef_m = geodesy::geodeticToEcef(
        {geodesy::degToRad(record.latitude_deg), geodesy::degToRad(record.longitude_deg), record.height_m});
    reference.points.push_back(point);
  }
  return reference;
}

eval::MethodMetrics score(const ReplayResult& replay, const eval::Trajectory& reference, bool remove_mean_offset,
                          const std::string& name) {
  eval::MatchOptions options;
  options.remove_mean_offset = remove_mean_offset;
  return eval::computeMetrics(name, eval::matchToReference(toTrajectory(replay.solutions, name), reference, options));
}

TEST(RealData, UrbanNavTstRobustLossesBeatLeastSquares) {
  RFGO_REQUIRE_SHARED_DATA(observations, "urbannav_hk_20190428_tst/rover_ublox_m8t.obs");
  RFGO_REQUIRE_SHARED_DATA(span, "urbannav_hk_20190428_tst/ground_truth_span.csv");
  RFGO_REQUIRE_SHARED_DATA(noise, "urbannav_hk_20190428_tst/xsens_imu_noise.yaml");
  test::SimulateOptions imu_options;
  imu_options.noise_yaml = noise.string();
  imu_options.seed = 1;
  const test::SimulatedDataset synthesized = test::simulateReferenceImu("span:" + span.string(), imu_options);
  ASSERT_TRUE(synthesized.ok()) << synthesized.describe();

  ReplayInputs inputs;
  inputs.observation_path = observations.string();
  inputs.navigation_paths = {test::sharedDataFile("urbannav_hk_20190428_tst/hksc1180.19n").string(),
                             test::sharedDataFile("urbannav_hk_20190428_tst/hksc1180.19b").string()};
  inputs.imu_path = synthesized.imu_file.string();
  inputs.start_time_s = gnss::GnssTime::fromGpsWeekSeconds(2051, 46701.0).gpsSeconds() - 0.5;
  inputs.end_time_s = gnss::GnssTime::fromGpsWeekSeconds(2051, 47185.0).gpsSeconds() + 0.5;
  InputReport report;
  const eval::Trajectory reference = eval::readSpanCsv(span.string(), &report);
  ASSERT_EQ(reference.points.size(), 485u);

  const std::string config_path = std::string(RFGO_SOURCE_DIR) + "/config/urbannav_tst.yaml";
  EstimatorOptions options = app::loadRfgoConfiguration(config_path).estimator;
  options.pseudorange_loss = robust::makeKernelOptions("l2");
  const ReplayResult l2 = runReplay(inputs, options);
  options = app::loadRfgoConfiguration(config_path).estimator;
  const ReplayResult barron = runReplay(inputs, options);
  test::removeSimulatedDataset(synthesized);
  EXPECT_TRUE(barron.observation_report.clean());

  const eval::MethodMetrics l2_metrics = score(l2, reference, false, "l2");
  const eval::MethodMetrics barron_metrics = score(barron, reference, false, "barron");
  std::printf("UrbanNav TST 2D RMSE over %zu/%zu SPAN epochs: L2 %.2f m, Barron %.2f m (paper: SFGO 13.79, RFGO 8.13)\n",
              barron_metrics.matched_epochs, barron_metrics.reference_epochs, l2_metrics.horizontal.rmse_m,
              barron_metrics.horizontal.rmse_m);
  EXPECT_EQ(barron_metrics.matched_epochs, 485u) << "output for every reference epoch";
  EXPECT_EQ(l2_metrics.matched_epochs, 485u);
  EXPECT_LT(barron_metrics.horizontal.rmse_m, 0.75 * l2_metrics.horizontal.rmse_m);
  EXPECT_LT(barron_metrics.horizontal.rmse_m, 8.13) << "at least as good as the paper's RFGO";

  // The published covariance in the canyon (docs/estimator.md, "Covariance"), against the consistency targets:
  // mean 2D NEES at most 3 (2 if consistent), at least 90 % of the epochs inside the reported 95 % ellipse, and
  // the protection levels' misleading information (2D error above the HPL) on at most 0.1 % of the epochs
  // (measured: 1.14, 100 %, none of 483; 1.94 and 96.9 % without the covariance's variance factor).
  const eval::ConsistencyStatistics& consistency = barron_metrics.consistency;
  std::printf("UrbanNav TST covariance: mean 2D NEES %.2f (consistent: 2), %.1f %% inside the 95 %% ellipse over %zu "
              "epochs; HPL median %.2f m, %zu epochs with the 2D error above it\n",
              consistency.nees_2d_mean, consistency.inside_95_percent_2d, consistency.count, consistency.hpl_median_m,
              consistency.misleading_horizontal);
  EXPECT_GT(consistency.count, 470u);
  EXPECT_LE(consistency.nees_2d_mean, 3.0);
  EXPECT_GE(consistency.inside_95_percent_2d, 90.0);
  EXPECT_LE(1000 * consistency.misleading_horizontal, consistency.count);
}

TEST(RealData, BoulderWalkWithTheRealImu) {
  // Every satellite: observations and ephemerides decoded from the u-blox log (rover.nav has only 4).
  RFGO_REQUIRE_SHARED_DATA(ubx_log, "walk_20250828_boulder/rover.ubx");
  RFGO_REQUIRE_SHARED_DATA(reference_file, "walk_20250828_boulder/reference_rtk.pos");
  ReplayInputs inputs;
  inputs.ubx_path = ubx_log.string();
  inputs.imu_path = test::sharedDataFile("walk_20250828_boulder/imu.csv").string();
  const app::RfgoConfiguration configuration =
      app::loadRfgoConfiguration(std::string(RFGO_SOURCE_DIR) + "/config/walk_boulder.yaml");
  inputs.ubx_decoder = configuration.ubx;
  const EstimatorOptions& options = configuration.estimator;
  const ReplayResult replay = runReplay(inputs, options);
  EXPECT_TRUE(replay.imu_report.clean());
  const eval::Trajectory reference = rtkReference(reference_file.string());
  const eval::MethodMetrics metrics = score(replay, reference, true, "rfgo");
  std::size_t fused = 0;
  for (const EpochSolution& solution : replay.solutions) fused += solution.valid && !solution.gnss_only;
  std::printf("Boulder walk: %zu of %zu epochs fused, 2D RMSE %.2f m after removing the RTK datum offset "
              "(rfgo SPP from the same log: 0.84 m with the CNAV satellites, 0.74 m before)\n", fused, replay.solutions.size(), metrics.horizontal.rmse_m);
  EXPECT_EQ(metrics.matched_epochs, metrics.reference_epochs);
  EXPECT_GT(fused, replay.solutions.size() * 8 / 10);
  EXPECT_LT(metrics.horizontal.rmse_m, 0.74) << "the fusion must beat SPP on the same satellites and epochs (0.84 m; bound kept at the 0.74 m of before)";
}

// The online IMU-GNSS time offset on the walk, whose IMU time tags come from a logger without
// a time pulse. Reported (there is no truth for the offset); the estimate must stay inside its bound and the
// walk must stay as accurate as without the estimation.
// Started from no offset at all (not from the config's hand-fitted value), with every satellite of rover.ubx.
TEST(RealData, BoulderWalkTimeOffsetEstimate) {
  RFGO_REQUIRE_SHARED_DATA(ubx_log, "walk_20250828_boulder/rover.ubx");
  RFGO_REQUIRE_SHARED_DATA(reference_file, "walk_20250828_boulder/reference_rtk.pos");
  ReplayInputs inputs;
  inputs.ubx_path = ubx_log.string();
  inputs.imu_path = test::sharedDataFile("walk_20250828_boulder/imu.csv").string();
  const app::RfgoConfiguration configuration =
      app::loadRfgoConfiguration(std::string(RFGO_SOURCE_DIR) + "/config/walk_boulder.yaml");
  inputs.ubx_decoder = configuration.ubx;
  EstimatorOptions options = configuration.estimator;
  options.imu_time_offset_s = 0.0;
  options.time_offset_estimation.enabled = true;
  const ReplayResult replay = runReplay(inputs, options);
  const eval::Trajectory reference = rtkReference(reference_file.string());
  const eval::MethodMetrics metrics = score(replay, reference, true, "rfgo");
  std::vector<double> estimates;
  for (const EpochSolution& solution : replay.solutions) {
    if (solution.valid && !solution.gnss_only && solution.imu_time_offset_estimated) estimates.push_back(solution.imu_time_offset_s);
  }
  ASSERT_FALSE(estimates.empty());
  std::string history;
  for (std::size_t i = estimates.size() / 5; i < estimates.size(); i += std::max<std::size_t>(1, estimates.size() / 5)) {
    history += " " + std::to_string(estimates[i]);
  }
  std::printf("Boulder walk, online IMU-GNSS time offset: final %.4f s (through the walk:%s), 2D RMSE %.2f m\n",
              estimates.back(), history.c_str(), metrics.horizontal.rmse_m);
  EXPECT_TRUE(std::isfinite(estimates.back()));
  EXPECT_LT(std::abs(estimates.back() - options.imu_time_offset_s), options.time_offset_estimation.maximum_abs_s);
  EXPECT_LT(metrics.horizontal.rmse_m, 0.74) << "must beat SPP on the same satellites (0.84 m)";
}


// rfgo_node's arrival order (the IMU at its stamp, each epoch 20 ms after its time, the wall clock) gives the
// offline replay's outputs on the walk, whose start-up calibration restarts the estimator three times (two offsets
// applied, then withdrawn).
TEST(RealData, BoulderWalkLiveArrivalOrderGivesTheOfflineOutputs) {
  RFGO_REQUIRE_SHARED_DATA(ubx_log, "walk_20250828_boulder/rover.ubx");
  const app::RfgoConfiguration configuration =
      app::loadRfgoConfiguration(std::string(RFGO_SOURCE_DIR) + "/config/walk_boulder.yaml");
  gnss::ubx::UbxLogReadOptions ubx_options;
  ubx_options.decoder = configuration.ubx;
  const gnss::ubx::UbxLogContent log = gnss::ubx::readUbxLog(ubx_log.string(), ubx_options);
  InputReport imu_report;
  const std::vector<imu::ImuSample> imu =
      imu::readImuCsv(test::sharedDataFile("walk_20250828_boulder/imu.csv").string(), &imu_report);
  EstimatorOptions options = configuration.estimator;
  options.sequencer.imu_wait_s = 0.55;  // rfgo_node's in test_ros_ublox_live_walk
  ReplayInputs inputs;
  inputs.ubx_path = ubx_log.string();
  inputs.ubx_decoder = configuration.ubx;
  inputs.imu_path = test::sharedDataFile("walk_20250828_boulder/imu.csv").string();
  const ReplayResult offline = runReplay(inputs, options);
  const std::vector<EpochSolution> live = test::liveArrivalOrderRun(log.epochs, log.navigation, imu, 0.0, options);
  const test::LiveAgainstOffline compared = test::compareLiveToOffline(live, offline.solutions);
  std::printf("walk, live arrival order: %zu outputs matched to %zu offline, largest difference %.2e m (first at "
              "GPST %.3f s), offsets %.4f / %.4f s\n", compared.matched, compared.offline_valid,
              compared.largest_difference_m, compared.first_difference_time_s, live.back().imu_time_offset_s,
              offline.solutions.back().imu_time_offset_s);
  EXPECT_GE(compared.matched, compared.offline_valid * 99 / 100);
  EXPECT_LT(compared.largest_difference_m, 1e-3);
}

}  // namespace
}  // namespace rfgo::estimator
