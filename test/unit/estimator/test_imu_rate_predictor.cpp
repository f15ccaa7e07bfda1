// The IMU-rate predictor (off the solver thread) and the window's predict() are one propagator: on the exact
// synthetic drive, the predictor's output at every IMU sample after a keyframe equals the estimator's
// predict() at that time, its covariance grows from the keyframe's, the outage rule marks a long span
// DEGRADED, and jumped or old samples give no output.
#include <gtest/gtest.h>

#include <cmath>

#include "rfgo/estimator/epoch_sequencer.h"
#include "rfgo/estimator/imu_rate_predictor.h"
#include "synthetic_drive.h"

namespace rfgo::estimator {
namespace {

class ImuRatePredictorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    drive_.duration_s = 20.0;
    drive_.generate();
    options_.spp.measurement.apply_ionosphere = false;
    options_.spp.measurement.apply_troposphere = false;
    options_.gravity_m_per_s2 = drive_.gravity_m_per_s2;
    options_.window_size = 10;
    options_.solver.max_solver_time_s = 1e9;
    estimator_ = std::make_unique<SlidingWindowEstimator>(options_);
    gnss::NavigationData navigation;
    navigation.kepler = drive_.ephemerides;
    estimator_->addNavigation(navigation);
  }
  /// Feeds the IMU up to `time_s` + lead and processes the epochs up to `time_s`.
  void runUntil(double time_s) {
    while (next_imu_ < drive_.imu.size() && drive_.imu[next_imu_].time_s <= time_s + 0.05) {
      estimator_->addImuSample(drive_.imu[next_imu_++]);
    }
    while (next_epoch_ < drive_.epochs.size() && drive_.epochs[next_epoch_].time.gpsSeconds() <= time_s) {
      estimator_->processEpoch(drive_.epochs[next_epoch_++]);
    }
  }

  test::SyntheticDrive drive_;
  EstimatorOptions options_;
  std::unique_ptr<SlidingWindowEstimator> estimator_;
  std::size_t next_imu_ = 0, next_epoch_ = 0;
};

TEST_F(ImuRatePredictorTest, EqualsTheEstimatorsPredictionAtEverySample) {
  const double keyframe_s = drive_.epochs[12].time.gpsSeconds();
  runUntil(keyframe_s);
  const std::optional<PredictionSnapshot> snapshot = estimator_->predictionSnapshot();
  ASSERT_TRUE(snapshot) << "not tracking";
  ASSERT_TRUE(snapshot->covariance_valid);
  EXPECT_EQ(snapshot->time, drive_.epochs[12].time);
  ImuRatePredictor predictor(options_);
  // The samples up to the handover (as the live node has them) and after it.
  std::size_t i = 0;
  for (; drive_.imu[i].time_s <= keyframe_s + 0.05; ++i) predictor.addSample(drive_.imu[i]);
  predictor.setSnapshot(*snapshot, 1.0);
  std::size_t compared = 0;
  for (; i < drive_.imu.size() && drive_.imu[i].time_s < keyframe_s + 0.9; ++i) {
    const std::optional<EpochSolution> output = predictor.addSample(drive_.imu[i]);
    ASSERT_TRUE(output) << "sample at " << drive_.imu[i].time_s - keyframe_s << " s";
    estimator_->addImuSample(drive_.imu[i]);
    const EpochSolution expected = estimator_->predict(output->time, 1.0);
    ASSERT_TRUE(expected.valid) << expected.state_reason;
    EXPECT_LT((output->position_enu_m - expected.position_enu_m).norm(), 1e-9);
    EXPECT_LT((output->velocity_enu_m_per_s - expected.velocity_enu_m_per_s).norm(), 1e-9);
    EXPECT_LT(output->orientation_body_to_enu.angularDistance(expected.orientation_body_to_enu), 1e-9);
    EXPECT_LT((output->covariance_position_velocity_orientation - expected.covariance_position_velocity_orientation)
                  .cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(output->status_reason, StatusReason::kPredicted);
    EXPECT_EQ(output->state, EstimatorState::kRunning);
    // The error against the truth stays within the propagated uncertainty (exact IMU: a few cm).
    const geodesy::LocalEnuFrame truth(drive_.origin);
    const double error_m = (truth.ecefToEnu(output->position_ecef_m) - drive_.positionEnu(output->time - drive_.start)).norm();
    EXPECT_LT(error_m, 0.1);
    ++compared;
  }
  EXPECT_GT(compared, 150u);  // 200 Hz for 0.85 s
}

TEST_F(ImuRatePredictorTest, CovarianceGrowsAndALongSpanIsAnOutage) {
  const double keyframe_s = drive_.epochs[12].time.gpsSeconds();
  runUntil(keyframe_s);
  ImuRatePredictor predictor(options_);
  predictor.setSnapshot(*estimator_->predictionSnapshot(), 1.0);
  double previous_variance = estimator_->predictionSnapshot()->covariance(0, 0);
  std::size_t i = 0;
  while (drive_.imu[i].time_s <= keyframe_s) ++i;
  std::optional<EpochSolution> last;
  for (; i < drive_.imu.size() && drive_.imu[i].time_s < keyframe_s + 3.0; ++i) {
    last = predictor.addSample(drive_.imu[i]);
    ASSERT_TRUE(last);
    const double variance = last->covariance_position_velocity_orientation(0, 0);
    EXPECT_GE(variance, previous_variance * (1.0 - 1e-12));
    previous_variance = variance;
    const bool beyond = last->time - drive_.epochs[12].time > 1.5;
    EXPECT_EQ(last->status_reason, beyond ? StatusReason::kPredictedThroughOutage : StatusReason::kPredicted);
    EXPECT_EQ(last->state, beyond ? EstimatorState::kDegraded : EstimatorState::kRunning);
  }
  EXPECT_GT(last->position_std_enu_m(0), std::sqrt(estimator_->predictionSnapshot()->covariance(0, 0)));
}

TEST_F(ImuRatePredictorTest, NoOutputWithoutSnapshotOrForOldAndJumpedSamples) {
  ImuRatePredictor predictor(options_);
  EXPECT_FALSE(predictor.addSample(drive_.imu[0]));  // no snapshot yet
  runUntil(drive_.epochs[12].time.gpsSeconds());
  predictor.reset();
  predictor.setSnapshot(*estimator_->predictionSnapshot(), 1.0);
  std::size_t i = 0;
  while (drive_.imu[i].time_s <= drive_.epochs[12].time.gpsSeconds()) ++i;
  ASSERT_TRUE(predictor.addSample(drive_.imu[i]));
  EXPECT_FALSE(predictor.addSample(drive_.imu[i]));       // the same stamp again
  EXPECT_FALSE(predictor.addSample(drive_.imu[i - 1]));   // older
  imu::ImuSample jumped = drive_.imu[i + 1];
  jumped.time_s += 100.0;                                  // beyond the jump threshold
  EXPECT_FALSE(predictor.addSample(jumped));
  EXPECT_TRUE(predictor.addSample(drive_.imu[i + 1]));    // the stream goes on
  EXPECT_EQ(predictor.samplesNotKept(), 3u);
}

TEST(PredictionOutageRule, OneRuleForGapsAndImuRateOutputs) {
  EXPECT_TRUE(predictionThroughOutage(1.0, 1.0, true));     // a gap output: the epoch is missing
  EXPECT_FALSE(predictionThroughOutage(1.4, 1.0, false));   // between epochs, or during the solve
  EXPECT_TRUE(predictionThroughOutage(1.6, 1.0, false));    // epochs stopped coming
  EXPECT_FALSE(predictionThroughOutage(0.4, 0.1, false));   // at 10 Hz: at least 0.5 s
  EXPECT_TRUE(predictionThroughOutage(0.6, 0.1, false));
  EXPECT_TRUE(predictionThroughOutage(0.6, 0.0, false));    // interval unknown
}

}  // namespace
}  // namespace rfgo::estimator
