#pragma once
// Internal: the marginal covariance of the newest keyframe's position, velocity and orientation from the
// information of the whole window problem (every factor with its robust weight, and the marginalization
// prior): by the window's normal equations (default) or by Ceres Covariance (sparse QR, the reference).
#include <ceres/ceres.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "rfgo/estimator/estimator_options.h"
#include "rfgo/estimator/keyframe.h"
#include "rfgo/estimator/protection_levels.h"
#include "rfgo/gnss/satellite_id.h"

namespace rfgo::estimator::internal {

/// The residual blocks whose errors may be correlated within a group (one satellite's pseudoranges across the
/// window, its Dopplers, its carrier-phase changes): cost function -> group. With it the normal-equation
/// covariance adds the cluster-robust (sandwich) correction (CovarianceOptions::Uncertainty).
struct ResidualCluster {
  int id = -1;  ///< the group
  /// The parameter (index into the residual block's blocks) whose Jacobian column is the rows' response to a
  /// shift of the measurement (the receiver clock for a pseudorange), and the measurement's σ: a bias of
  /// `bias_sigma` on it moves the whitened row by (that column) × bias_sigma. -1: no shared-bias model.
  int bias_parameter = -1;
  double bias_sigma = 0.0;
  /// The part of `bias_sigma` the variance model says persists over minutes (GnssMeasurement), which the
  /// normal equations count as independent per epoch: with it the correction treats it as one error shared by
  /// the cluster's rows. 0 (no persistent term) unless CovarianceOptions::persistent_satellite_errors is on.
  double persistent_sigma = 0.0;
  /// The part of `bias_sigma` from multipath (GnssMeasurement), one error shared by the cluster's rows in the
  /// window (and faded through the prior: CovarianceOptions::multipath_correlation_time_s). 0 unless
  /// CovarianceOptions::correlated_multipath is on.
  double multipath_sigma = 0.0;
  /// sin(azimuth − heading) of the satellite from its keyframe's heading (positive: to the right), whose size is
  /// the share of the multipath error that the satellites on that side have in common
  /// (CovarianceOptions::multipath_street_sides). 0: none, the satellite's own.
  double street_side = 0.0;
  gnss::SatelliteId satellite;  ///< whose measurements the group holds
};
using ResidualClusters = std::unordered_map<const ceres::CostFunction*, ResidualCluster>;

/// A pseudorange's multipath error split by its street side s = sin(azimuth − heading) (ResidualCluster::
/// street_side, clamped to [−1, 1]): `own` = √(1 − s²) of it is its satellite's own, `shared` = |s| of it the error
/// of the satellites on its side, `side` −1 (left, s < 0) or +1 (right). The window's multipath terms and the
/// prior's records use the same split.
struct StreetSideSplit {
  double own = 1.0;
  double shared = 0.0;
  int side = 1;
};
inline StreetSideSplit streetSideSplit(double street_side) {
  const double s = std::clamp(street_side, -1.0, 1.0);
  return {std::sqrt(1.0 - s * s), std::abs(s), s < 0.0 ? -1 : 1};
}

/// Fills `covariance` in the EpochSolution convention: [p ENU (m), v ENU (m/s), orientation error (rad)] with
/// the orientation error a rotation vector in the ENU frame (q_true = Exp(e) q_estimate). The problem's
/// orientation tangent is the right (body) perturbation q Exp(d) (imu/orientation_manifold.h), so e = R d.
/// `blocks_in_window_order`: every parameter block of the problem, keyframe by keyframe from the oldest (then
/// the blocks of no keyframe): the information matrix is then banded and factored without a fill-reducing
/// ordering (normal_equations). Returns false when the information is rank deficient or the computation fails
/// (the covariance is then not filled).
/// `satellite_bias_sensitivity` (normal_equations with clusters only; else left empty): how biases on the
/// window's satellites move the newest position and show in the residuals (protection levels).
/// `pseudorange_variance_factor`: the factor that scaled the covariance (CovarianceOptions::
/// pseudorange_variance_factor, normal_equations with clusters), NaN when none was computed.
bool newestKeyframeCovariance(ceres::Problem* problem, const std::vector<double*>& blocks_in_window_order,
                              KeyframeBlocks* newest, const CovarianceOptions& options,
                              Eigen::Matrix<double, 9, 9>* covariance, const ResidualClusters* clusters = nullptr,
                              SatelliteBiasSensitivity* satellite_bias_sensitivity = nullptr,
                              double* pseudorange_variance_factor = nullptr);

}  // namespace rfgo::estimator::internal
