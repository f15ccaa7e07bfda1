// Protection levels from a covariance: the factors of the integrity risk against their textbook values, the
// major axis of an elongated ellipse, and the alert limits.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rfgo::estimator
