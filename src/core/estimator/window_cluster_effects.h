#pragma once
// Internal: each clustered GNSS row's effect on the newest keyframe's state, summed by cluster and by shared error
// as the cluster-robust covariance needs them (window_covariance.cpp), with the marginalization prior's records of
// the same shared errors.
#include <Eigen/Core>

#include <map>

#include "window_information.h"

namespace rfgo::estimator::internal {

/// Each clustered row's effect on the newest state, v_k = X^T j_k (X = H^-1 E, E the trailing 9 columns, j_k the
/// row's robust-corrected Jacobian), summed as the correction needs it: the model's sum_k v_k v_k^T, and per
/// cluster the score sum r_k v_k and the effects of its shared biases (one sigma, 1 m, the persistent and the
/// multipath sigma).
struct ClusterEffects {
  Eigen::Matrix<double, 9, 9> model = Eigen::Matrix<double, 9, 9>::Zero();
  /// sum_k (p_k^2 + q_k^2) v_k v_k^T: the model's independent count of the persistent and multipath errors
  Eigen::Matrix<double, 9, 9> shared_independent = Eigen::Matrix<double, 9, 9>::Zero();
  std::map<int, Eigen::Matrix<double, 9, 1>> scores, bias_effects, metre_effects, persistent_effects, multipath_effects;
  /// The effects of the multipath errors the satellites on the left and on the right share
  /// (CovarianceOptions::multipath_street_sides): sum_k |s_k| q_k v_k over the rows with s_k < 0 and s_k > 0.
  Eigen::Matrix<double, 9, 1> left_side = Eigen::Matrix<double, 9, 1>::Zero();
  Eigen::Matrix<double, 9, 1> right_side = Eigen::Matrix<double, 9, 1>::Zero();
};

/// The window's clustered rows' effects through `x` (columns x 9), the metre responses' only with `metre`. A
/// pseudorange row's multipath error is sqrt(1 - s^2) of its satellite's own and |s| of its side's (s = street_side,
/// clamped to [-1, 1]; s < 0 left). The prior's records (WindowInformation::prior_shared_error_gradients) add
/// x^T g to the same error's effect: a persistent record to its cluster's persistent effect, a multipath record to
/// its cluster's multipath effect, a street side's (group -1 left, +1 right) to that side's.
ClusterEffects clusterEffects(const WindowInformation& window, const Eigen::MatrixXd& x, bool metre);

}  // namespace rfgo::estimator::internal
