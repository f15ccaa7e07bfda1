#pragma once
/// @file protection_levels.h
/// Horizontal and vertical protection levels of the newest keyframe, at an integrity risk P per epoch, from its
/// position covariance (the window's, covariance.uncertainty: clustered_sandwich accounts for the persistent
/// GNSS errors) and, RAIM-style, from how well the window's residuals would show biases on its satellites.
/// Fault-free:
///   HPL_0 = k_H sigma_major,  k_H = sqrt(-2 ln P)     (P(|e_EN| > k sigma_major) <= exp(-k^2 / 2) for any
///                                                      horizontal Gaussian, whatever its ellipse)
///   VPL_0 = k_V sigma_up,     k_V = Phi^-1(1 - P / 2)
/// sigma_major^2 the largest eigenvalue of the east-north covariance. At P = 1e-3: k_H = 3.72, k_V = 3.29.
///
/// Satellite faults (Baarda's reliability, for every set S of up to `simultaneous_satellite_faults` satellites):
/// a bias b [m] shared by all pseudoranges of the satellites in S over the window moves the newest position by
/// G_S b and raises the window's whitened residual sum of squares by b^T E_S b (SatelliteBiasSensitivity). A
/// chi-square test of |S| degrees of freedom at false-alarm P detects it with probability 1 - P once
/// b^T E_S b >= lambda_|S| (the non-centrality: 40.7 for one satellite and 45.0 for two at 1e-3), so the largest
/// shift left undetected is
///   H_S = sqrt(lambda_|S| lambda_max(G_S,EN E_S^-1 G_S,EN^T)),   V_S = sqrt(lambda_|S| g_S,up^T E_S^-1 g_S,up)
/// (for one satellite: its minimal detectable bias sqrt(lambda_1 / E_c) times |g_c|), and
///   HPL = HPL_0 + sqrt(F) max_S H_S,   VPL = VPL_0 + sqrt(F) max_S V_S
/// (F: SatelliteBiasSensitivity::residual_variance_factor, 1 when the residuals follow their model).
/// A set whose bias the window cannot see (E_S singular: e.g. more satellites than the residuals have
/// dimensions) makes the level large, as it should. The levels are only as good as the covariance and the
/// linearization, and hold only if no more than that many satellites are biased at once: rfgo_eval counts the
/// epochs whose error exceeds them (misleading information) against a reference.
/// A level above its alert limit raises EpochSolution::protection_level_alert (FusionStatus, diagnostics).

#include <Eigen/Core>

#include <string>
#include <vector>

#include "rfgo/gnss/satellite_id.h"

namespace rfgo::estimator {

struct ProtectionLevelOptions {
  bool enabled = true;
  double integrity_risk = 1e-3;              ///< P per epoch, in (0, 0.5)
  double horizontal_alert_limit_m = 40.0;    ///< HAL [m]
  double vertical_alert_limit_m = 50.0;      ///< VAL [m]
  /// Satellites biased at once that the levels protect against: 0 (fault-free levels only), 1 or 2.
  int simultaneous_satellite_faults = 2;
};

/// How biases on the window's satellites show, for b [m] with one entry per satellite, shared by all of that
/// satellite's pseudoranges in the window (computed with the window covariance, linearized at the solution with
/// its robust weights): the newest position moves by G b, the whitened residual sum of squares grows by b^T E b.
struct SatelliteBiasSensitivity {
  std::vector<gnss::SatelliteId> satellites;
  Eigen::Matrix3Xd position_shift_enu;  ///< G, 3 x m: column c per metre of bias on satellites[c] [m/m]
  Eigen::MatrixXd residual_energy_per_m2;  ///< E, m x m, symmetric positive semi-definite [1/m^2]
  /// F >= 1: the window's pseudorange residuals are sqrt(F) wider than their variance model
  /// (CovarianceOptions::pseudorange_variance_factor), so a bias b shows against the residuals' own scatter as
  /// b^T E b / F and the undetected shifts grow by sqrt(F). 1: as the model says.
  double residual_variance_factor = 1.0;
};

struct ProtectionLevels {
  double horizontal_m = 0.0, vertical_m = 0.0;
  double horizontal_fault_free_m = 0.0, vertical_fault_free_m = 0.0;  ///< HPL_0, VPL_0
  /// The satellites whose undetected bias sets HPL's satellite term (empty without one) and that bias's size
  /// (Euclidean norm over them) [m].
  std::vector<gnss::SatelliteId> horizontal_limiting_satellites;
  double horizontal_limiting_bias_m = 0.0;
  bool alert = false;  ///< a level exceeds its alert limit
};

/// The levels of a 3x3 ENU position covariance [m^2] and the window's satellites (none: fault-free only).
ProtectionLevels computeProtectionLevels(const Eigen::Matrix3d& position_covariance_enu_m2,
                                         const ProtectionLevelOptions& options,
                                         const SatelliteBiasSensitivity& satellites = {});

/// "G05", "G05+C12": the satellites of a limiting set; "" for none.
std::string satelliteSetName(const std::vector<gnss::SatelliteId>& satellites);

/// The non-centrality lambda of a chi-square test of `degrees_of_freedom` (1 or 2) at false-alarm probability
/// `false_alarm` whose missed-detection probability is `missed_detection`.
double detectableNonCentrality(int degrees_of_freedom, double false_alarm, double missed_detection);

}  // namespace rfgo::estimator
