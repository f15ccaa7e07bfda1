#pragma once
// Internal: the window problem's information matrix J^T J in the tangent space, as the solver's last linearization
// saw it (manifolds and robust losses), with the rows of the clustered GNSS residuals kept for the cluster-robust
// correction (window_covariance.cpp); its Jacobi-scaled LDL^T factor and the trailing marginal.
#include <ceres/ceres.h>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "rfgo/estimator/keyframe.h"
#include "rfgo/estimator/marginalization.h"
#include "rfgo/gnss/satellite_id.h"
#include "window_covariance.h"

namespace rfgo::estimator::internal {

using TangentCovariance = Eigen::Matrix<double, 9, 9, Eigen::RowMajor>;  // [p (3), d (3), v (3)]
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Factor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>;

/// A parameter block's columns in the window's information.
struct Column {
  int first = 0, size = 0;
};

/// One row of a GNSS residual block: its cluster, its (robust-corrected) residual and Jacobian row.
struct ClusteredRow {
  int cluster = 0;
  double residual = 0.0;
  double bias_response = 0.0;  ///< the row's change for a shared bias of one σ (ResidualCluster), 0: none
  double metre_response = 0.0;  ///< the row's change for a bias of 1 m on its measurement, 0: none
  double persistent_response = 0.0;  ///< the row's change for its persistent σ (ResidualCluster), 0: none
  double multipath_response = 0.0;   ///< the row's change for its multipath σ (ResidualCluster), 0: none
  double street_side = 0.0;          ///< sin(azimuth − heading) of its satellite (ResidualCluster), 0: none
  /// Its whitened residual without the robust loss (pseudorange rows: the block's norm, ≥ 0), NaN: not evaluated.
  double model_residual = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::pair<int, double>> jacobian;  ///< (column, value), non-zero entries
};

/// J^T J of the window in the tangent space, with the newest keyframe's [p, d, v] in the last 9 columns.
struct WindowInformation {
  int columns = 0, first_requested_column = 0;
  RowMajorMatrix information;  ///< lower triangle by blocks (block row >= block column)
  std::vector<std::pair<Column, Column>> touched;  ///< the blocks written, each once
  std::vector<ClusteredRow> clustered_rows;        ///< rows of the residual blocks that `clusters` names
  std::map<int, gnss::SatelliteId> cluster_satellites;
  /// Per kind and group of shared error (a cluster's persistent or multipath error, a street side's multipath), the
  /// gradient's change (J^T dr, in the columns) for the errors of one sigma that the marginalization prior holds of
  /// the group's marginalized measurements (LinearizedPrior::shared_error_residuals).
  std::map<std::pair<SharedErrorKind, int>, Eigen::VectorXd> prior_shared_error_gradients;
};

/// J^T J of every residual block, evaluated as the solver's last linearization (manifolds and robust losses); the
/// columns in `blocks`' order with the newest keyframe's [p, d, v] last. With CovarianceOptions::
/// correlated_downweighting a clustered pseudorange row's multipath response also carries what its robust weight adds
/// to its variance beyond the loss's weight of a model-conforming residual; with it or with
/// pseudorange_variance_factor the row carries its model residual (one more evaluation of the block, without the loss).
bool buildInformation(ceres::Problem* problem, const std::vector<double*>& blocks, KeyframeBlocks* newest,
                      const ResidualClusters* clusters, const CovarianceOptions& options, WindowInformation* window);

/// Factors the Jacobi-scaled information H_s = S H S (S = diag(H)^-1/2) by a simplicial LDL^T.
bool factorScaled(const WindowInformation& window, double minimum_relative_pivot, Factor* factor, Eigen::VectorXd* scale);

/// The model marginal of the trailing 9 columns: (H_s^-1)_22 = (L22 D2 L22^T)^-1, unscaled.
TangentCovariance trailingMarginal(const WindowInformation& window, const Factor& factor, const Eigen::VectorXd& scale);

}  // namespace rfgo::estimator::internal
