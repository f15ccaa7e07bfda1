#pragma once
/// @file protection_levels.h
/// Horizontal and vertical protection levels from the newest keyframe's position covariance (the window's,
/// covariance.uncertainty: clustered_sandwich accounts for the persistent GNSS errors), at an integrity risk P
/// per epoch:
///   HPL = k_H sigma_major,  k_H = sqrt(-2 ln P)       (P(|e_EN| > k sigma_major) <= exp(-k^2 / 2) for any
///                                                      horizontal Gaussian, whatever its ellipse)
///   VPL = k_V sigma_up,     k_V = Phi^-1(1 - P / 2)
/// sigma_major^2 the largest eigenvalue of the east-north covariance. At P = 1e-3: k_H = 3.72, k_V = 3.29.
/// A level above its alert limit raises EpochSolution::protection_level_alert (FusionStatus, diagnostics).
/// These bounds are only as good as the covariance: rfgo_eval counts the epochs whose error exceeds them
/// (misleading information) against a reference.

#include <Eigen/Core>

namespace rfgo::estimator {

struct ProtectionLevelOptions {
  bool enabled = true;
  double integrity_risk = 1e-3;              ///< P per epoch, in (0, 0.5)
  double horizontal_alert_limit_m = 40.0;    ///< HAL [m]
  double vertical_alert_limit_m = 50.0;      ///< VAL [m]
};

struct ProtectionLevels {
  double horizontal_m = 0.0, vertical_m = 0.0;
  bool alert = false;  ///< a level exceeds its alert limit
};

/// The levels of a 3x3 ENU position covariance [m^2].
ProtectionLevels computeProtectionLevels(const Eigen::Matrix3d& position_covariance_enu_m2,
                                         const ProtectionLevelOptions& options);

}  // namespace rfgo::estimator
