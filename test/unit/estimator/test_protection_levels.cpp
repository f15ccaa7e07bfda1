// Protection levels from a covariance: the factors of the integrity risk against their textbook values, the
// major axis of an elongated ellipse, the alert limits, and the satellite (minimal detectable bias) term.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rfgo/estimator/protection_levels.h"

namespace rfgo::estimator {
namespace {

TEST(ProtectionLevels, FactorsAtTheDefaultIntegrityRisk) {
  ProtectionLevelOptions options;  // 1e-3 per epoch
  const ProtectionLevels levels = computeProtectionLevels(Eigen::Matrix3d::Identity(), options);
  EXPECT_NEAR(levels.horizontal_m, 3.7169, 1e-4);  // sqrt(-2 ln 1e-3)
  EXPECT_NEAR(levels.vertical_m, 3.2905, 1e-4);    // the normal 0.9995 quantile
  EXPECT_FALSE(levels.alert);
  options.integrity_risk = 1e-7;
  const ProtectionLevels strict = computeProtectionLevels(Eigen::Matrix3d::Identity(), options);
  EXPECT_NEAR(strict.horizontal_m, 5.6777, 1e-4);
  EXPECT_NEAR(strict.vertical_m, 5.3267, 1e-4);
}

TEST(ProtectionLevels, TheHorizontalLevelFollowsTheMajorAxisAndTheAlertLimits) {
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  // sigma 4 m along the north-east diagonal, 1 m across it; 2 m up.
  const double major = 16.0, minor = 1.0;
  covariance(0, 0) = covariance(1, 1) = 0.5 * (major + minor);
  covariance(0, 1) = covariance(1, 0) = 0.5 * (major - minor);
  covariance(2, 2) = 4.0;
  ProtectionLevelOptions options;
  options.horizontal_alert_limit_m = 20.0;
  options.vertical_alert_limit_m = 10.0;
  ProtectionLevels levels = computeProtectionLevels(covariance, options);
  EXPECT_NEAR(levels.horizontal_m, 3.7169 * 4.0, 1e-3);
  EXPECT_NEAR(levels.vertical_m, 3.2905 * 2.0, 1e-3);
  EXPECT_FALSE(levels.alert);
  options.horizontal_alert_limit_m = 10.0;
  EXPECT_TRUE(computeProtectionLevels(covariance, options).alert);
  options.horizontal_alert_limit_m = 20.0;
  options.vertical_alert_limit_m = 5.0;
  EXPECT_TRUE(computeProtectionLevels(covariance, options).alert);
}

// The non-centralities against the textbook values: one degree, (Phi^-1(1 - P/2) + Phi^-1(1 - P))^2 (the far tail
// is below 1e-20); two degrees at P = 1e-3: the threshold -2 ln P = 13.82 and 44.994, found by integrating the
// non-central density 1/2 exp(-(x + lambda)/2) I0(sqrt(lambda x)) over [0, 13.82] (Simpson, 4000 steps) instead
// of the Poisson series the code sums.
TEST(ProtectionLevels, NonCentralitiesOfTheDetectionTests) {
  EXPECT_NEAR(detectableNonCentrality(1, 1e-3, 1e-3), std::pow(3.2905 + 3.0902, 2), 2e-3);
  EXPECT_NEAR(detectableNonCentrality(1, 0.05, 0.2), std::pow(1.95996 + 0.84162, 2), 1e-3);  // Baarda's 7.85
  const double two = detectableNonCentrality(2, 1e-3, 1e-3);
  EXPECT_GT(two, detectableNonCentrality(1, 1e-3, 1e-3));
  EXPECT_NEAR(two, 44.994, 0.01);
}

SatelliteBiasSensitivity twoSatellites(double cross_energy) {
  SatelliteBiasSensitivity sensitivity;
  sensitivity.satellites = {{gnss::Constellation::kGps, 5}, {gnss::Constellation::kGalileo, 11}};
  sensitivity.position_shift_enu.resize(3, 2);
  sensitivity.position_shift_enu.col(0) << 0.3, 0.4, 0.1;  // G05: 0.5 m east-north per metre of bias
  sensitivity.position_shift_enu.col(1) << 0.1, 0.0, 0.9;  // E11: mostly up
  sensitivity.residual_energy_per_m2.resize(2, 2);
  sensitivity.residual_energy_per_m2 << 4.0, cross_energy, cross_energy, 1.0;
  return sensitivity;
}

// One satellite at a time: its minimal detectable bias MDB = sqrt(lambda_1 / E_cc) moves the position by MDB g_c;
// the largest horizontal and vertical shifts (not necessarily of one satellite) add to the fault-free levels,
// and the horizontal one names its satellite.
TEST(ProtectionLevels, TheSatelliteWhoseUndetectedBiasMovesThePositionMostAddsItsShift) {
  ProtectionLevelOptions options;
  options.simultaneous_satellite_faults = 1;
  const ProtectionLevels levels = computeProtectionLevels(Eigen::Matrix3d::Identity(), options, twoSatellites(-0.5));
  const double root = std::sqrt(detectableNonCentrality(1, 1e-3, 1e-3));  // 6.38
  EXPECT_NEAR(levels.horizontal_fault_free_m, 3.7169, 1e-4);
  EXPECT_NEAR(levels.horizontal_m, 3.7169 + std::max(root / 2.0 * 0.5, root * 0.1), 1e-3);  // G05: 1.60 m
  EXPECT_NEAR(levels.vertical_m, 3.2905 + root * 0.9, 1e-3);                                // E11: 5.74 m
  ASSERT_EQ(levels.horizontal_limiting_satellites.size(), 1u);
  EXPECT_EQ(satelliteSetName(levels.horizontal_limiting_satellites), "G05");
  EXPECT_NEAR(levels.horizontal_limiting_bias_m, root / 2.0, 1e-3);
  // Off: the fault-free levels alone.
  options.simultaneous_satellite_faults = 0;
  const ProtectionLevels off = computeProtectionLevels(Eigen::Matrix3d::Identity(), options, twoSatellites(-0.5));
  EXPECT_DOUBLE_EQ(off.horizontal_m, off.horizontal_fault_free_m);
  EXPECT_DOUBLE_EQ(off.vertical_m, off.vertical_fault_free_m);
  EXPECT_TRUE(off.horizontal_limiting_satellites.empty());
}

// Residuals sqrt(F) wider than their model (SatelliteBiasSensitivity::residual_variance_factor, F = 4): the same
// satellite sets a satellite term and an undetected bias twice as large; the fault-free part (from the covariance)
// is unchanged, and F below 1 counts as 1.
TEST(ProtectionLevels, WiderResidualsHideLargerBiases) {
  ProtectionLevelOptions options;
  options.simultaneous_satellite_faults = 1;
  const ProtectionLevels model = computeProtectionLevels(Eigen::Matrix3d::Identity(), options, twoSatellites(-0.5));
  SatelliteBiasSensitivity wide = twoSatellites(-0.5);
  wide.residual_variance_factor = 4.0;
  const ProtectionLevels widened = computeProtectionLevels(Eigen::Matrix3d::Identity(), options, wide);
  EXPECT_DOUBLE_EQ(widened.horizontal_fault_free_m, model.horizontal_fault_free_m);
  EXPECT_NEAR(widened.horizontal_m - widened.horizontal_fault_free_m,
              2.0 * (model.horizontal_m - model.horizontal_fault_free_m), 1e-9);
  EXPECT_NEAR(widened.vertical_m - widened.vertical_fault_free_m, 2.0 * (model.vertical_m - model.vertical_fault_free_m),
              1e-9);
  EXPECT_NEAR(widened.horizontal_limiting_bias_m, 2.0 * model.horizontal_limiting_bias_m, 1e-9);
  EXPECT_EQ(widened.horizontal_limiting_satellites, model.horizontal_limiting_satellites);
  wide.residual_variance_factor = 0.25;
  EXPECT_DOUBLE_EQ(computeProtectionLevels(Eigen::Matrix3d::Identity(), options, wide).horizontal_m, model.horizontal_m);
}

// Two at once: the largest |G_EN b| over b^T E b <= lambda_2, checked against a brute-force search over the
// ellipse's boundary; biases that partly cancel in the residuals (negative cross energy) move the position more.
TEST(ProtectionLevels, APairOfBiasesThatHideEachOtherSetsTheLevelWithTwoFaults) {
  ProtectionLevelOptions options;
  options.simultaneous_satellite_faults = 2;
  const double lambda = detectableNonCentrality(2, 1e-3, 1e-3);
  for (double cross : {0.0, -1.5, 1.5}) {
    const SatelliteBiasSensitivity sensitivity = twoSatellites(cross);
    const ProtectionLevels levels = computeProtectionLevels(Eigen::Matrix3d::Identity(), options, sensitivity);
    double largest = 0.0;
    for (int step = 0; step < 20000; ++step) {
      const double angle = 2.0 * M_PI * step / 20000.0;
      Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
      const double energy = direction.dot(sensitivity.residual_energy_per_m2 * direction);
      const Eigen::Vector2d bias = std::sqrt(lambda / energy) * direction;
      largest = std::max(largest, (sensitivity.position_shift_enu.topRows(2) * bias).norm());
    }
    const double single = std::sqrt(detectableNonCentrality(1, 1e-3, 1e-3)) * 0.25;  // G05 alone
    EXPECT_NEAR(levels.horizontal_m - levels.horizontal_fault_free_m, std::max(largest, single), 1e-3 * largest)
        << "cross energy " << cross;
    EXPECT_EQ(satelliteSetName(levels.horizontal_limiting_satellites), "G05+E11") << "cross energy " << cross;
  }
  // Biases the residuals cannot tell apart from a position shift (E singular) set a level beyond any alert limit.
  SatelliteBiasSensitivity hidden = twoSatellites(2.0);  // E = [4 2; 2 1]: rank 1
  const ProtectionLevels blind = computeProtectionLevels(Eigen::Matrix3d::Identity(), options, hidden);
  EXPECT_GT(blind.horizontal_m, 1e3);
  EXPECT_TRUE(blind.alert);
}

}  // namespace
}  // namespace rfgo::estimator
