#pragma once
// Internal: the window's pseudorange variance factor, how much larger the pseudoranges' residuals are than their
// variance model says (CovarianceOptions::pseudorange_variance_factor). Each residual is studentized by its
// leverage in the window's fit and their scale taken robustly, so the outliers the loss rejects do not set it.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

#include "window_information.h"

namespace rfgo::estimator::internal {

/// The entries of H_s^-1 on the pattern of the factor L D L^T of H_s (L unit lower, its strict lower part stored),
/// by Takahashi's recurrence from the last column: Z_ij = -sum_{k>j} Z_ik L_kj (i > j), Z_jj = 1/D_j -
/// sum_{k>j} L_kj Z_kj. Stored beside L's own entries, with no dense matrix; it costs about
/// sum_j sum_{a in L_:j} |L_:a|. Reads the factor's storage: valid while `factor` lives unchanged.
class InverseOnFactorPattern {
 public:
  explicit InverseOnFactorPattern(const Factor& factor);
  /// Z_ij = Z_ji; 0 off the factor's pattern (not computed).
  double at(Eigen::Index i, Eigen::Index j) const;

 private:
  const Eigen::SparseMatrix<double>& strictly_lower_;
  std::vector<double> values_;  ///< Z on L's entries, in L's storage order
  Eigen::VectorXd diagonal_;
  /// The storage index of L's entry (row, column), -1 when it is not stored (row <= column or off the pattern).
  Eigen::Index find(Eigen::Index row, Eigen::Index column) const;
  void computeColumn(Eigen::Index column, const Eigen::VectorXd& pivots, std::vector<double>* sums);
};

/// The leverage h_k = j_k^T H^-1 j_k of every clustered pseudorange row (a row with a model residual; j_k its
/// robust-corrected Jacobian row, empty at zero robust weight; NaN for the other rows): the share of its own measurement that its fitted value follows. A row's residual has the
/// variance (1 - h_k) of its measurement's under the model.
std::vector<double> clusteredRowLeverages(const WindowInformation& window, const Factor& factor,
                                          const Eigen::VectorXd& scale);

/// F = max(1, (1.4826 median_k |z_k| / sqrt(1 - h_k))^2) over the window's pseudorange rows (ClusteredRow::
/// model_residual z_k, the whitened residual without the loss, also of rows the loss gives zero weight; h_k its
/// leverage; rows with h_k > 0.99 show no scale and are left out): the square of the normalized median absolute
/// studentized residual. Near 1 for residuals that follow the model (the median's sampling scatter), 1 for narrower
/// ones and for a window without pseudoranges. The median stays finite with up to half of the rows outliers, and
/// moves with their share.
double pseudorangeVarianceFactor(const WindowInformation& window, const Factor& factor, const Eigen::VectorXd& scale);

}  // namespace rfgo::estimator::internal
