// The sliding-window estimator on an exact synthetic drive: it must align from GNSS alone, then track
// the closed-form trajectory; robust losses must resist biased satellites.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "rfgo/app/offline_replay.h"
#include "rfgo/estimator/sliding_window_estimator.h"
#include "synthetic_drive.h"

namespace rfgo::estimator {
namespace {
using app::ReplayResult;
using app::runReplay;

EstimatorOptions exactModelOptions(const test::SyntheticDrive& drive) {
  EstimatorOptions options;
  options.spp.measurement.apply_ionosphere = false;
  options.spp.measurement.apply_troposphere = false;
  options.spp.measurement.enabled_constellations.fill(false);
  options.spp.measurement.enabled_constellations[static_cast<int>(gnss::Constellation::kGps)] = true;
  options.spp.measurement.enabled_constellations[static_cast<int>(gnss::Constellation::kGalileo)] = true;
  options.gravity_m_per_s2 = drive.gravity_m_per_s2;
  options.window_size = 10;
  return options;
}

struct TrackingErrors {
  int valid = 0;
  double max_position_error_m = 0.0;
  double rms_horizontal_error_m = 0.0;
  double max_velocity_error_m_per_s = 0.0;
  double max_yaw_error_rad = 0.0;
};

TrackingErrors evaluate(const test::SyntheticDrive& drive, const ReplayResult& result, int skip_epochs) {
  TrackingErrors errors;
  const geodesy::LocalEnuFrame truth_frame(drive.origin);
  double sum_squares = 0.0;
  for (std::size_t e = static_cast<std::size_t>(skip_epochs); e < result.solutions.size(); ++e) {
    const EpochSolution& solution = result.solutions[e];
    if (!solution.valid) continue;
    ++errors.valid;
    const double t = static_cast<double>(e);
    const Eigen::Vector3d estimated_enu = truth_frame.ecefToEnu(solution.position_ecef_m);
    const Eigen::Vector3d error = estimated_enu - drive.positionEnu(t);
    errors.max_position_error_m = std::max(errors.max_position_error_m, error.norm());
    sum_squares += error.head<2>().squaredNorm();
    const geodesy::LocalEnuFrame estimate_frame(solution.enu_origin);
    const Eigen::Vector3d velocity = truth_frame.rotateEcefToEnu(estimate_frame.rotateEnuToEcef(solution.velocity_enu_m_per_s));
    if (std::getenv("RFGO_DEBUG")) std::printf("%zu pos %.4f vel %.4f\n", e, error.norm(), (velocity - drive.velocityEnu(t)).norm());
    errors.max_velocity_error_m_per_s = std::max(errors.max_velocity_error_m_per_s, (velocity - drive.velocityEnu(t)).norm());
    const Eigen::Vector3d forward = solution.orientation_body_to_enu * Eigen::Vector3d::UnitX();
    const double yaw = std::atan2(forward.y(), forward.x());
    const double true_yaw = drive.yawRate() * t;
    errors.max_yaw_error_rad = std::max(errors.max_yaw_error_rad, std::abs(std::remainder(yaw - true_yaw, 2 * geodesy::kPi)));
  }
  errors.rms_horizontal_error_m = std::sqrt(sum_squares / std::max(errors.valid, 1));
  return errors;
}

TEST(SlidingWindowEstimator, TracksAnExactDrive) {
  test::SyntheticDrive drive;
  drive.generate();
  gnss::NavigationData navigation;
  navigation.kepler = drive.ephemerides;
  const EstimatorOptions options = exactModelOptions(drive);
  const ReplayResult result = runReplay(drive.epochs, navigation, drive.imu, options);
  ASSERT_EQ(result.solutions.size(), drive.epochs.size());
  // Alignment needs two fixes (the second gives the acceleration that separates gravity).
  // Before that the epoch is reported as the single-point fix, flagged GNSS-only.
  EXPECT_TRUE(result.solutions[0].valid);
  EXPECT_TRUE(result.solutions[0].gnss_only);
  EXPECT_EQ(result.solutions[0].state, EstimatorState::kAligning);
  EXPECT_FALSE(result.solutions[1].gnss_only);
  ASSERT_TRUE(result.solutions[1].valid) << result.solutions[1].state_reason;
  EXPECT_GE(result.solutions[1].satellites_used, 8);
  const TrackingErrors transient = evaluate(drive, result, 1);
  EXPECT_EQ(transient.valid, static_cast<int>(drive.epochs.size()) - 1);
  EXPECT_LT(transient.max_position_error_m, 0.05);
  EXPECT_LT(transient.max_velocity_error_m_per_s, 0.03);
  const TrackingErrors converged = evaluate(drive, result, 10);
  EXPECT_LT(converged.max_position_error_m, 0.01);
  EXPECT_LT(converged.max_velocity_error_m_per_s, 0.01);
  EXPECT_LT(converged.max_yaw_error_rad, 0.005);
  for (std::size_t e = 1; e < result.solutions.size(); ++e) {
    const EpochSolution& solution = result.solutions[e];
    EXPECT_EQ(solution.state, EstimatorState::kRunning) << solution.state_reason;
    EXPECT_LE(solution.window_keyframes, options.window_size);
  }
  // The clock was estimated: 3000 m + 0.8 m/s.
  const EpochSolution& last = result.solutions.back();
  EXPECT_NEAR(last.receiver_clock_bias_m[static_cast<int>(gnss::Constellation::kGps)],
              drive.receiver_clock_m + drive.receiver_clock_drift_m_per_s * drive.duration_s, 0.05);
  EXPECT_NEAR(last.receiver_clock_drift_m_per_s, drive.receiver_clock_drift_m_per_s, 0.01);
}

// A synthetic drive with about a third of the GPS satellites (12 PRNs) biased by 40 m, and its navigation data.
test::SyntheticDrive biasedThirdDrive(gnss::NavigationData* navigation) {
  test::SyntheticDrive drive;
  drive.pseudorange_noise_m = 0.5;
  drive.doppler_noise_hz = 0.1;
  drive.biased_gps_prns = {1, 2, 5, 6, 9, 10, 13, 14, 17, 18, 21, 22};
  drive.bias_m = 40.0;
  drive.generate();
  navigation->kepler = drive.ephemerides;
  return drive;
}

// The biased-third drive, the options every robust test starts from (Dopplers on, the paper's Barron point) and the
// L2 solution's errors that a robust loss must beat.
struct BiasedThirdCase {
  gnss::NavigationData navigation;
  test::SyntheticDrive drive;
  EstimatorOptions options;
  TrackingErrors l2;
};

BiasedThirdCase biasedThirdCase() {
  BiasedThirdCase c;
  c.drive = biasedThirdDrive(&c.navigation);
  c.options = exactModelOptions(c.drive);
  c.options.use_doppler = true;
  c.options.pseudorange_loss = robust::makeKernelOptions("l2");
  c.l2 = evaluate(c.drive, runReplay(c.drive.epochs, c.navigation, c.drive.imu, c.options), 5);
  c.options.pseudorange_loss = robust::makeKernelOptions("barron", -0.75, 1.2);
  return c;
}

TEST(SlidingWindowEstimator, RobustLossResistsBiasedSatellites) {
  BiasedThirdCase c = biasedThirdCase();
  const test::SyntheticDrive& drive = c.drive;
  const TrackingErrors& l2 = c.l2;
  const TrackingErrors barron = evaluate(drive, runReplay(drive.epochs, c.navigation, drive.imu, c.options), 5);
  EXPECT_GT(l2.rms_horizontal_error_m, 1.0) << "the biased satellites must hurt the L2 solution";
  EXPECT_LT(barron.rms_horizontal_error_m, 0.6 * l2.rms_horizontal_error_m)
      << "L2 " << l2.rms_horizontal_error_m << " m, Barron " << barron.rms_horizontal_error_m << " m";
}


// The adaptive shape with its defaults (truncated_likelihood, alpha in [-4, 1], the Huber candidate): where a
// third of the satellites are biased by 40 m the window's likelihood picks a redescending alpha and keeps them
// out; where every satellite behaves as its noise model says it picks the Huber density.
TEST(SlidingWindowEstimator, AdaptiveShapeRedescendsOnBiasedSatellitesAndIsHuberOnCleanOnes) {
  BiasedThirdCase c = biasedThirdCase();
  gnss::NavigationData& navigation = c.navigation;
  const test::SyntheticDrive& biased = c.drive;
  const TrackingErrors& l2 = c.l2;
  EstimatorOptions& options = c.options;
  options.adaptive_shape.enabled = true;
  ASSERT_TRUE(options.adaptive_shape.huber_candidate);
  ASSERT_EQ(options.adaptive_shape.alpha_max, 1.0);
  const ReplayResult replay = runReplay(biased.epochs, navigation, biased.imu, options);
  const TrackingErrors adaptive = evaluate(biased, replay, 5);
  EXPECT_LT(adaptive.rms_horizontal_error_m, 0.6 * l2.rms_horizontal_error_m)
      << "L2 " << l2.rms_horizontal_error_m << " m, adaptive " << adaptive.rms_horizontal_error_m << " m";
  EXPECT_EQ(replay.solutions.back().loss_name, "barron");
  EXPECT_LT(replay.solutions.back().robust_alpha, 0.0);

  test::SyntheticDrive clean;
  clean.pseudorange_noise_m = 0.5;
  clean.doppler_noise_hz = 0.1;
  clean.generate();
  navigation.kepler = clean.ephemerides;
  const ReplayResult clean_replay = runReplay(clean.epochs, navigation, clean.imu, options);
  int huber = 0, running = 0;
  for (const EpochSolution& solution : clean_replay.solutions) {
    if (solution.state != EstimatorState::kRunning) continue;
    ++running;
    if (solution.loss_name == "huber") {
      ++huber;
      EXPECT_TRUE(std::isnan(solution.robust_alpha));
      EXPECT_DOUBLE_EQ(solution.robust_scale, 1.2);
    }
  }
  EXPECT_GT(running, 20);
  EXPECT_GE(huber, 0.9 * running) << huber << " of " << running << " epochs";
}

// The adaptive scale mixture (robust.adaptive.method scale_mixture) from the configured Barron loss (which
// serves until the first fit): it must keep the biased third of the satellites out and report its mixture.
// (From a plain L2 start it does not recover: the L2 window spreads the 40 m biases over every residual, the
// fit then gives the line-of-sight component a share of 0.06, and the error stays at 10 m against 12 m for L2.)
TEST(SlidingWindowEstimator, AdaptiveScaleMixtureResistsBiasedSatellites) {
  BiasedThirdCase c = biasedThirdCase();
  const test::SyntheticDrive& drive = c.drive;
  const TrackingErrors& l2 = c.l2;
  c.options.adaptive_shape.enabled = true;
  c.options.adaptive_shape.method = AdaptiveShapeOptions::Method::kScaleMixture;
  const ReplayResult replay = runReplay(drive.epochs, c.navigation, drive.imu, c.options);
  const TrackingErrors mixture = evaluate(drive, replay, 5);
  EXPECT_LT(mixture.rms_horizontal_error_m, 0.6 * l2.rms_horizontal_error_m)
      << "L2 " << l2.rms_horizontal_error_m << " m, mixture " << mixture.rms_horizontal_error_m << " m";
  const EpochSolution& last = replay.solutions.back();
  EXPECT_EQ(last.loss_name, "scale_mixture");
  EXPECT_TRUE(std::isnan(last.robust_alpha));
  // The whitened inliers have σ 1 in this exact model; the 40 m biases are far outside.
  EXPECT_NEAR(last.robust_scale, 1.0, 0.5);
  EXPECT_GT(last.robust_outlier_scale, 5.0);
  EXPECT_GT(last.robust_inlier_share, 0.5);
  EXPECT_LT(last.robust_inlier_share, 0.95);
}

}  // namespace
}  // namespace rfgo::estimator
