#include "window_covariance.h"

#include "rfgo/estimator/marginalization.h"
#include "rfgo/robust/robust_loss.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace rfgo::estimator::internal {
namespace {

using TangentCovariance = Eigen::Matrix<double, 9, 9, Eigen::RowMajor>;  // [p (3), d (3), v (3)]
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Factor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>;

/// Ceres Covariance, sparse QR of the window Jacobian (robust weights applied, as the solver saw them); rank
/// deficiency (an unobservable direction) makes Compute fail rather than return a pseudo-inverse.
bool tangentCovarianceBySparseQr(ceres::Problem* problem, KeyframeBlocks* newest, TangentCovariance* tangent) {
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::SPARSE_QR;
  options.apply_loss_function = true;
  ceres::Covariance estimator(options);
  double* position = newest->position_enu_m;
  double* orientation = newest->orientation_xyzw;
  double* velocity = newest->velocity_enu_m_per_s;
  const std::vector<std::pair<const double*, const double*>> pairs = {
      {position, position}, {position, velocity}, {position, orientation},
      {velocity, velocity}, {velocity, orientation}, {orientation, orientation}};
  if (!estimator.Compute(pairs, problem)) return false;
  return estimator.GetCovarianceMatrixInTangentSpace({position, orientation, velocity}, tangent->data());
}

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
  std::vector<std::pair<int, double>> jacobian;  ///< (column, value), non-zero entries
};

/// J^T J of the window in the tangent space, with the newest keyframe's [p, d, v] in the last 9 columns.
struct WindowInformation {
  int columns = 0, first_requested_column = 0;
  RowMajorMatrix information;  ///< lower triangle by blocks (block row >= block column)
  std::vector<std::pair<Column, Column>> touched;  ///< the blocks written, each once
  std::vector<ClusteredRow> clustered_rows;        ///< rows of the residual blocks that `clusters` names
  std::map<int, gnss::SatelliteId> cluster_satellites;
  /// Per cluster, the gradient's change (J^T dr, in the columns) for the persistent errors of one sigma that the
  /// marginalization prior holds of the cluster's marginalized measurements (LinearizedPrior::shared_error_residuals).
  std::map<int, Eigen::VectorXd> prior_shared_error_gradients;
};

/// The columns: every block but the requested ones in window order (banded), then [p, d, v] of the newest.
bool assignColumns(ceres::Problem* problem, const std::vector<double*>& blocks, KeyframeBlocks* newest,
                   std::unordered_map<const double*, Column>* column_of, WindowInformation* window) {
  const std::array<const double*, 3> requested = {newest->position_enu_m, newest->orientation_xyzw,
                                                  newest->velocity_enu_m_per_s};
  const auto add_column = [&](double* block) {
    if (problem->IsParameterBlockConstant(block)) return;  // held fixed: no column
    const int size = problem->ParameterBlockTangentSize(block);
    (*column_of)[block] = {window->columns, size};
    window->columns += size;
  };
  for (double* block : blocks) {
    if (std::find(requested.begin(), requested.end(), block) == requested.end()) add_column(block);
  }
  window->first_requested_column = window->columns;
  for (const double* block : requested) {
    if (std::find(blocks.begin(), blocks.end(), block) == blocks.end()) return false;
    add_column(const_cast<double*>(block));
  }
  return window->columns - window->first_requested_column == 9;  // else a requested block is held constant
}

/// The cluster's multipath σ with what a robust down-weighting adds to its variance (CovarianceOptions::
/// correlated_downweighting), √(σ_m² + σ² x) [m] with x = (1/w − 1/w̄)₊ (downweightingExcess): the rows, scaled by
/// √w, then respond to it by √(w σ_m²/σ² + 1 − w/w̄) of one σ, at most all of it.
double multipathWithDownweightingSigma(const ResidualCluster& cluster, double excess) {
  return std::sqrt(cluster.multipath_sigma * cluster.multipath_sigma + cluster.bias_sigma * cluster.bias_sigma * excess);
}

/// What the residual block's robust weight w = ρ'(s) at the current parameters (s its squared norm) adds to its
/// variance beyond what the loss gives a residual that follows the model: (1/w − 1/w̄)₊ in units of σ², 0 without
/// a loss; w̄ = E[ρ'(z²)], z ~ N(0, 1) (robust::expectedWeightOfModelResiduals), per loss in `expected_weights`.
double downweightingExcess(ceres::Problem* problem, ceres::ResidualBlockId id,
                           std::unordered_map<const ceres::LossFunction*, double>* expected_weights) {
  const ceres::LossFunction* loss = problem->GetLossFunctionForResidualBlock(id);
  double cost = 0.0;
  if (!loss || !problem->EvaluateResidualBlock(id, false, &cost, nullptr, nullptr)) return 0.0;
  auto [entry, inserted] = expected_weights->emplace(loss, 0.0);
  if (inserted) entry->second = robust::expectedWeightOfModelResiduals(*loss);
  double rho[3] = {0.0, 1.0, 0.0};
  loss->Evaluate(2.0 * cost, rho);
  if (!std::isfinite(rho[1]) || !(entry->second > 0.0)) return 0.0;
  return std::max(1.0 / std::max(rho[1], 1e-12) - 1.0 / entry->second, 0.0);
}

/// Adds one evaluated residual block to J^T J (lower block triangle) and, when clustered, keeps its rows.
/// `downweighting_excess`: downweightingExcess of the block; with `correlated_downweighting` (CovarianceOptions)
/// the variance it adds counts as multipath.
void accumulateResidualBlock(const std::vector<Column>& parameter_columns, const std::vector<double*>& jacobians,
                             const std::vector<double>& residuals, const ResidualCluster& cluster,
                             double downweighting_excess, bool correlated_downweighting, std::unordered_set<long long>* seen,
                             WindowInformation* window) {
  const int rows = static_cast<int>(residuals.size());
  for (std::size_t i = 0; i < parameter_columns.size(); ++i) {
    if (!jacobians[i]) continue;
    const Column row_block = parameter_columns[i];
    for (std::size_t j = 0; j < parameter_columns.size(); ++j) {
      if (!jacobians[j] || parameter_columns[j].first > row_block.first) continue;
      const Column column_block = parameter_columns[j];
      for (int r = 0; r < rows; ++r) {
        for (int a = 0; a < row_block.size; ++a) {
          const double value = jacobians[i][r * row_block.size + a];
          if (value == 0.0) continue;
          double* target = &window->information(row_block.first + a, column_block.first);
          for (int c = 0; c < column_block.size; ++c) target[c] += value * jacobians[j][r * column_block.size + c];
        }
      }
      if (seen->insert(static_cast<long long>(row_block.first) * window->columns + column_block.first).second) {
        window->touched.push_back({row_block, column_block});
      }
    }
  }
  if (cluster.id < 0) return;
  window->cluster_satellites.emplace(cluster.id, cluster.satellite);
  const int bias = cluster.bias_parameter;
  const bool has_bias = bias >= 0 && static_cast<std::size_t>(bias) < jacobians.size() && jacobians[bias] &&
                        parameter_columns[bias].size == 1;
  const double multipath_sigma = correlated_downweighting && has_bias
                                     ? multipathWithDownweightingSigma(cluster, downweighting_excess)
                                     : cluster.multipath_sigma;
  for (int r = 0; r < rows; ++r) {
    const double response = has_bias ? jacobians[bias][r] : 0.0;
    ClusteredRow row{cluster.id, residuals[static_cast<std::size_t>(r)], response * cluster.bias_sigma, response,
                     response * cluster.persistent_sigma, response * multipath_sigma, {}};
    for (std::size_t i = 0; i < parameter_columns.size(); ++i) {
      if (!jacobians[i]) continue;
      for (int a = 0; a < parameter_columns[i].size; ++a) {
        const double value = jacobians[i][r * parameter_columns[i].size + a];
        if (value != 0.0) row.jacobian.emplace_back(parameter_columns[i].first + a, value);
      }
    }
    window->clustered_rows.push_back(std::move(row));
  }
}

/// The marginalization prior's shared-error residuals as gradients in the window's columns.
void addPriorSharedErrors(const MarginalizationPrior& prior, const std::vector<Column>& parameter_columns,
                          const std::vector<double*>& jacobians, WindowInformation* window) {
  const int rows = prior.num_residuals();
  for (const auto& [group, residual] : prior.prior().shared_error_residuals) {
    auto [entry, inserted] =
        window->prior_shared_error_gradients.emplace(group, Eigen::VectorXd::Zero(window->columns));
    for (std::size_t i = 0; i < parameter_columns.size(); ++i) {
      if (!jacobians[i]) continue;
      const Eigen::Map<const RowMajorMatrix> jacobian(jacobians[i], rows, parameter_columns[i].size);
      entry->second.segment(parameter_columns[i].first, parameter_columns[i].size) += jacobian.transpose() * residual;
    }
  }
}

/// J^T J of every residual block, evaluated as the solver's last linearization (manifolds and robust losses).
bool buildInformation(ceres::Problem* problem, const std::vector<double*>& blocks, KeyframeBlocks* newest,
                      const ResidualClusters* clusters, bool correlated_downweighting, WindowInformation* window) {
  std::unordered_map<const double*, Column> column_of;
  if (!assignColumns(problem, blocks, newest, &column_of, window)) return false;
  window->information = RowMajorMatrix::Zero(window->columns, window->columns);
  std::unordered_set<long long> seen;
  std::unordered_map<const ceres::LossFunction*, double> expected_weights;
  std::vector<ceres::ResidualBlockId> residual_blocks;
  problem->GetResidualBlocks(&residual_blocks);
  std::vector<double*> parameters, jacobian_pointers;
  std::vector<Column> parameter_columns;
  std::vector<std::vector<double>> jacobians;  // row-major rows x tangent size, per parameter block
  std::vector<double> residuals;
  for (const ceres::ResidualBlockId id : residual_blocks) {
    problem->GetParameterBlocksForResidualBlock(id, &parameters);
    const ceres::CostFunction* cost = problem->GetCostFunctionForResidualBlock(id);
    const int rows = cost->num_residuals();
    jacobians.resize(parameters.size());
    jacobian_pointers.assign(parameters.size(), nullptr);
    parameter_columns.assign(parameters.size(), Column{});
    residuals.assign(static_cast<std::size_t>(rows), 0.0);
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      const auto found = column_of.find(parameters[i]);
      if (found == column_of.end()) {
        if (problem->IsParameterBlockConstant(parameters[i])) continue;  // held fixed: no column
        return false;  // a block not in the list: the order is incomplete
      }
      parameter_columns[i] = found->second;
      jacobians[i].resize(static_cast<std::size_t>(rows * found->second.size));
      jacobian_pointers[i] = jacobians[i].data();
    }
    double block_cost = 0.0;
    if (!problem->EvaluateResidualBlock(id, true, &block_cost, residuals.data(), jacobian_pointers.data())) return false;
    ResidualCluster cluster;
    if (clusters) {
      const auto found = clusters->find(cost);
      if (found != clusters->end()) cluster = found->second;
    }
    const double excess =
        cluster.id >= 0 && correlated_downweighting ? downweightingExcess(problem, id, &expected_weights) : 0.0;
    accumulateResidualBlock(parameter_columns, jacobian_pointers, residuals, cluster, excess, correlated_downweighting,
                            &seen, window);
    if (const auto* prior = dynamic_cast<const MarginalizationPrior*>(cost)) {
      addPriorSharedErrors(*prior, parameter_columns, jacobian_pointers, window);
    }
  }
  return true;
}

/// Factors the Jacobi-scaled information H_s = S H S (S = diag(H)^-1/2) by a simplicial LDL^T.
bool factorScaled(const WindowInformation& window, double minimum_relative_pivot, Factor* factor, Eigen::VectorXd* scale) {
  const Eigen::VectorXd diagonal = window.information.diagonal();
  if (!diagonal.allFinite() || (diagonal.array() <= 0.0).any()) return false;  // a direction without information
  *scale = diagonal.cwiseSqrt().cwiseInverse();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(window.columns) * 48);
  for (const auto& [rows, columns] : window.touched) {
    for (int a = 0; a < rows.size; ++a) {
      const int i = rows.first + a;
      for (int c = 0; c < columns.size; ++c) {
        const int j = columns.first + c;
        if (j > i || window.information(i, j) == 0.0) continue;  // the upper part of a diagonal block
        entries.emplace_back(i, j, window.information(i, j) * (*scale)(i) * (*scale)(j));
      }
    }
  }
  Eigen::SparseMatrix<double> scaled(window.columns, window.columns);
  scaled.setFromTriplets(entries.begin(), entries.end());
  factor->compute(scaled);
  if (factor->info() != Eigen::Success) return false;
  const Eigen::VectorXd pivots = factor->vectorD();
  return pivots.allFinite() && pivots.minCoeff() >= minimum_relative_pivot;
}

/// The model marginal of the trailing 9 columns: (H_s^-1)_22 = (L22 D2 L22^T)^-1, unscaled.
TangentCovariance trailingMarginal(const WindowInformation& window, const Factor& factor, const Eigen::VectorXd& scale) {
  const int first = window.first_requested_column;
  Eigen::Matrix<double, 9, 9> trailing_l = Eigen::Matrix<double, 9, 9>::Identity();
  const Eigen::SparseMatrix<double>& strictly_lower = factor.matrixL().nestedExpression();
  for (int column = first; column < window.columns; ++column) {
    for (Eigen::SparseMatrix<double>::InnerIterator entry(strictly_lower, column); entry; ++entry) {
      if (entry.row() > column) trailing_l(entry.row() - first, column - first) = entry.value();
    }
  }
  const Eigen::Matrix<double, 9, 9> inverse_l =
      trailing_l.triangularView<Eigen::UnitLower>().solve(Eigen::Matrix<double, 9, 9>::Identity());
  const Eigen::Matrix<double, 9, 9> scaled_covariance =
      inverse_l.transpose() * factor.vectorD().tail<9>().cwiseInverse().asDiagonal() * inverse_l;
  TangentCovariance tangent;
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 9; ++j) tangent(i, j) = scale(first + i) * scaled_covariance(i, j) * scale(first + j);
  }
  return tangent;
}

/// The positive semi-definite part of a symmetric matrix (its negative eigenvalues set to 0).
Eigen::Matrix<double, 9, 9> positivePart(const Eigen::Matrix<double, 9, 9>& matrix) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eigen(0.5 * (matrix + matrix.transpose()));
  const Eigen::Matrix<double, 9, 1> positive = eigen.eigenvalues().cwiseMax(0.0);
  return eigen.eigenvectors() * positive.asDiagonal() * eigen.eigenvectors().transpose();
}

/// The clusters' shared biases along their rows' responses u (to one sigma of the model each, or to 1 m), one
/// column per cluster: U^T U (diagonal, as clusters share no row), U^T r, and U^T J H^-1 J^T U, the part of such
/// biases the fit absorbs (its diagonal over U^T U is h_c). One forward solve of the factor per cluster.
struct SharedBiasProjection {
  std::vector<int> clusters;
  Eigen::VectorXd response_energy;    ///< u_c^T u_c
  Eigen::VectorXd response_residual;  ///< u_c^T r_c
  Eigen::MatrixXd absorbed;           ///< U^T J H^-1 J^T U
};

SharedBiasProjection projectSharedBiases(const WindowInformation& window, const Factor& factor,
                                         const Eigen::VectorXd& scale, double ClusteredRow::*response) {
  std::map<int, Eigen::Index> index_of;
  for (const ClusteredRow& row : window.clustered_rows) {
    if (row.*response != 0.0) index_of.emplace(row.cluster, 0);
  }
  SharedBiasProjection projection;
  const Eigen::Index count = static_cast<Eigen::Index>(index_of.size());
  for (auto& [cluster, index] : index_of) {
    index = static_cast<Eigen::Index>(projection.clusters.size());
    projection.clusters.push_back(cluster);
  }
  projection.response_energy = Eigen::VectorXd::Zero(count);
  projection.response_residual = Eigen::VectorXd::Zero(count);
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(window.columns, count);
  for (const ClusteredRow& row : window.clustered_rows) {
    const double u = row.*response;
    if (u == 0.0) continue;
    const Eigen::Index c = index_of.at(row.cluster);
    for (const auto& [column, value] : row.jacobian) y(column, c) += scale(column) * value * u;
    projection.response_energy(c) += u * u;
    projection.response_residual(c) += u * row.residual;
  }
  if (count == 0) return projection;
  factor.matrixL().solveInPlace(y);
  projection.absorbed = y.transpose() * factor.vectorD().cwiseInverse().asDiagonal() * y;
  return projection;
}

/// The shared-bias variance ratio of the window's pseudorange clusters, estimated from their residuals (the
/// projection along the responses s to one sigma): per cluster the least-squares bias b_c = s^T r / s^T s, whose
/// expectation under the model is (1 - h_c)^2 ratio^2 + 1 / s^T s, h_c = s^T H_cc s / s^T s the share of such a
/// bias the fit absorbs; pooled with the weights s^T s, at least 0.
double estimatedSharedBiasRatio2(const SharedBiasProjection& projection) {
  double numerator = 0.0, denominator = 0.0;
  for (Eigen::Index c = 0; c < projection.response_energy.size(); ++c) {
    const double energy = projection.response_energy(c);
    if (!(energy > 0.0)) continue;
    const double absorbed = std::min(projection.absorbed(c, c) / energy, 1.0 - 1e-3);
    const double remainder2 = (1.0 - absorbed) * (1.0 - absorbed);
    numerator += (projection.response_residual(c) * projection.response_residual(c) / energy - 1.0) / remainder2;
    denominator += energy;
  }
  return denominator > 0.0 ? std::max(numerator / denominator, 0.0) : 0.0;
}

/// The window's satellite-bias sensitivity (protection_levels.h) from the projection along the responses to
/// 1 m: E = U^T U - U^T J H^-1 J^T U, G the position part of sum_k u_k v_k per cluster (`metre_effects`).
SatelliteBiasSensitivity satelliteBiasSensitivity(const WindowInformation& window, const SharedBiasProjection& projection,
                                                  const std::map<int, Eigen::Matrix<double, 9, 1>>& metre_effects) {
  SatelliteBiasSensitivity sensitivity;
  const Eigen::Index count = static_cast<Eigen::Index>(projection.clusters.size());
  sensitivity.position_shift_enu.resize(3, count);
  for (Eigen::Index c = 0; c < count; ++c) {
    const int cluster = projection.clusters[static_cast<std::size_t>(c)];
    sensitivity.satellites.push_back(window.cluster_satellites.at(cluster));
    sensitivity.position_shift_enu.col(c) = metre_effects.at(cluster).head<3>();
  }
  sensitivity.residual_energy_per_m2 = Eigen::MatrixXd(projection.response_energy.asDiagonal()) - projection.absorbed;
  return sensitivity;
}

/// Each clustered row's effect on the newest state, v_k = X^T j_k (X = H^-1 E, E the trailing 9 columns, j_k the
/// row's robust-corrected Jacobian), summed as the correction needs it: the model's sum_k v_k v_k^T, and per
/// cluster the score sum r_k v_k and the effects of its shared biases (one sigma, 1 m, the persistent and the
/// multipath sigma).
struct ClusterEffects {
  Eigen::Matrix<double, 9, 9> model = Eigen::Matrix<double, 9, 9>::Zero();
  /// sum_k (p_k^2 + q_k^2) v_k v_k^T: the model's independent count of the persistent and multipath errors
  Eigen::Matrix<double, 9, 9> shared_independent = Eigen::Matrix<double, 9, 9>::Zero();
  std::map<int, Eigen::Matrix<double, 9, 1>> scores, bias_effects, metre_effects, persistent_effects, multipath_effects;
};

ClusterEffects clusterEffects(const WindowInformation& window, const Eigen::MatrixXd& x, bool metre) {
  ClusterEffects effects;
  using Effect = Eigen::Matrix<double, 9, 1>;
  const auto add = [](std::map<int, Effect>* sums, int cluster, const Effect& v) {
    auto [entry, inserted] = sums->emplace(cluster, Effect::Zero());
    entry->second += v;
  };
  for (const ClusteredRow& row : window.clustered_rows) {
    Effect v = Effect::Zero();
    for (const auto& [column, value] : row.jacobian) v += value * x.row(column).transpose();
    effects.model += v * v.transpose();
    add(&effects.scores, row.cluster, row.residual * v);
    if (row.bias_response == 0.0) continue;
    add(&effects.bias_effects, row.cluster, row.bias_response * v);
    if (metre) add(&effects.metre_effects, row.cluster, row.metre_response * v);
    const double shared2 = row.persistent_response * row.persistent_response +
                           row.multipath_response * row.multipath_response;
    if (shared2 == 0.0) continue;
    add(&effects.persistent_effects, row.cluster, row.persistent_response * v);
    add(&effects.multipath_effects, row.cluster, row.multipath_response * v);
    effects.shared_independent += shared2 * v * v.transpose();
  }
  for (const auto& [cluster, gradient] : window.prior_shared_error_gradients) {
    add(&effects.persistent_effects, cluster, x.transpose() * gradient);
  }
  return effects;
}

/// The cluster-robust (sandwich) correction of the marginal, from the rows' effects v_k (clusterEffects):
///   P = sum_c a_c a_c^T - sum_k p_k^2 v_k v_k^T  (the persistent errors, CovarianceOptions::
///       persistent_satellite_errors: the model's independent part made one shared error per cluster), with
///       a_c = sum_{k in c} p_k v_k + X^T d_c, d_c the marginalization prior's gradient change for the cluster's
///       persistent errors in the measurements it holds (WindowInformation::prior_shared_error_gradients),
///     + sum_c m_c m_c^T - sum_k q_k^2 v_k v_k^T  (the multipath errors, CovarianceOptions::correlated_multipath:
///       one shared error per cluster over the window, independent of the persistent one), m_c = sum_{k in c} q_k v_k,
///   B = ratio^2 sum_c g_c g_c^T,  g_c = sum_{k in c} s_k v_k  (the shared bias, CovarianceOptions::SatelliteBias),
///   D = G / (G - 1) sum_c (sum_{k in c} r_k v_k)(...)^T - sum_k v_k v_k^T,
/// i.e. the clustered residuals' empirical information in place of the model's. Returned: C + (B - C)_+ with
/// C = P_+ + (D - P_+)_+ (X_+: the positive part), which is at least P_+, at least D and at least B, so the
/// covariance is never below the model's, the shared errors', the sandwich's or the shared bias's. G: the
/// number of clusters; s_k (p_k, q_k) the row's response to a bias of one sigma (of the persistent, the multipath
/// sigma) on its measurement. The prior's own independent share of the persistent variance is not taken out of the
/// model's part (it is 1/N of the shared one after N epochs), which leaves the sum slightly conservative.
/// With `sensitivity`, also the window's satellite-bias sensitivity (protection levels).
TangentCovariance clusteredCorrection(const WindowInformation& window, const Factor& factor, const Eigen::VectorXd& scale,
                                      const CovarianceOptions& options, SatelliteBiasSensitivity* sensitivity) {
  const int first = window.first_requested_column;
  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(window.columns, 9);
  for (int i = 0; i < 9; ++i) unit(first + i, i) = scale(first + i);
  const Eigen::MatrixXd x = scale.asDiagonal() * factor.solve(unit);  // H^-1 E
  const ClusterEffects effects = clusterEffects(window, x, sensitivity != nullptr);
  const double clusters = static_cast<double>(effects.scores.size());
  Eigen::Matrix<double, 9, 9> empirical = Eigen::Matrix<double, 9, 9>::Zero();
  for (const auto& [cluster, score] : effects.scores) empirical += score * score.transpose();
  if (clusters > 1.0) empirical *= clusters / (clusters - 1.0);
  // Empty unless the estimator gave the clusters a persistent or a multipath sigma (CovarianceOptions::
  // persistent_satellite_errors, correlated_multipath).
  Eigen::Matrix<double, 9, 9> persistent = Eigen::Matrix<double, 9, 9>::Zero();
  for (const auto& [cluster, effect] : effects.persistent_effects) persistent += effect * effect.transpose();
  for (const auto& [cluster, effect] : effects.multipath_effects) persistent += effect * effect.transpose();
  persistent -= effects.shared_independent;
  // The shared biases the model does not have: a bias of ratio x sigma on all of a cluster's rows moves the
  // newest state by ratio x sum_k bias_response_k v_k.
  Eigen::Matrix<double, 9, 9> shared = Eigen::Matrix<double, 9, 9>::Zero();
  double ratio2 = 0.0;
  if (options.satellite_bias == CovarianceOptions::SatelliteBias::kFixed) {
    ratio2 = options.satellite_bias_sigma_ratio * options.satellite_bias_sigma_ratio;
  } else if (options.satellite_bias == CovarianceOptions::SatelliteBias::kEstimated) {
    ratio2 = estimatedSharedBiasRatio2(projectSharedBiases(window, factor, scale, &ClusteredRow::bias_response));
  }
  if (sensitivity) {
    *sensitivity = satelliteBiasSensitivity(
        window, projectSharedBiases(window, factor, scale, &ClusteredRow::metre_response), effects.metre_effects);
  }
  if (ratio2 > 0.0) {
    for (const auto& [cluster, effect] : effects.bias_effects) shared += ratio2 * effect * effect.transpose();
  }
  const Eigen::Matrix<double, 9, 9> persistent_part = positivePart(persistent);
  const Eigen::Matrix<double, 9, 9> correction =
      persistent_part + positivePart(empirical - effects.model - persistent_part);
  return correction + positivePart(shared - correction);  // at least the sandwich's excess and the shared bias's
}

/// The marginal from the normal equations: H = J^T J in the tangent space, accumulated residual block by
/// residual block (Problem::EvaluateResidualBlock applies the manifolds and the robust losses, as the solver's
/// last linearization), scaled to unit diagonal, factored by a simplicial LDL^T in the window's (banded) order
/// with the newest keyframe's [p, d, v] last, whose marginal is the inverse of the factor's trailing 9 x 9:
/// Cov = S (L22 D2 L22^T)^-1 S; with `clusters`, plus the cluster-robust correction.
bool tangentCovarianceByNormalEquations(ceres::Problem* problem, const std::vector<double*>& blocks,
                                        KeyframeBlocks* newest, const CovarianceOptions& options,
                                        const ResidualClusters* clusters, TangentCovariance* tangent,
                                        SatelliteBiasSensitivity* sensitivity) {
  WindowInformation window;
  if (!buildInformation(problem, blocks, newest, clusters, options.correlated_downweighting, &window)) return false;
  Factor factor;
  Eigen::VectorXd scale;
  if (!factorScaled(window, options.minimum_relative_pivot, &factor, &scale)) return false;
  *tangent = trailingMarginal(window, factor, scale);
  // Also without GNSS rows in the window (an outage): the prior still holds the persistent errors of the epochs
  // it marginalized.
  if (clusters && (!window.clustered_rows.empty() || !window.prior_shared_error_gradients.empty())) {
    *tangent += clusteredCorrection(window, factor, scale, options, sensitivity);
  }
  return true;
}

}  // namespace

bool newestKeyframeCovariance(ceres::Problem* problem, const std::vector<double*>& blocks_in_window_order,
                              KeyframeBlocks* newest, const CovarianceOptions& options,
                              Eigen::Matrix<double, 9, 9>* covariance, const ResidualClusters* clusters,
                              SatelliteBiasSensitivity* satellite_bias_sensitivity) {
  TangentCovariance tangent;
  if (satellite_bias_sensitivity) *satellite_bias_sensitivity = SatelliteBiasSensitivity{};
  const bool computed = options.algorithm == CovarianceOptions::Algorithm::kSparseQr
                            ? tangentCovarianceBySparseQr(problem, newest, &tangent)
                            : tangentCovarianceByNormalEquations(problem, blocks_in_window_order, newest, options,
                                                                 clusters, &tangent, satellite_bias_sensitivity);
  if (!computed || !tangent.allFinite()) return false;
  // Reorder to [p, v, d] and turn the body perturbation d into the ENU rotation vector e = R d.
  Eigen::Matrix<double, 9, 9> transform = Eigen::Matrix<double, 9, 9>::Zero();
  const Eigen::Matrix3d rotation =
      Eigen::Map<const Eigen::Quaterniond>(newest->orientation_xyzw).normalized().toRotationMatrix();
  transform.block<3, 3>(0, 0).setIdentity();   // p <- p
  transform.block<3, 3>(3, 6).setIdentity();   // v <- v
  transform.block<3, 3>(6, 3) = rotation;      // e <- R d
  *covariance = transform * tangent * transform.transpose();
  *covariance = 0.5 * (*covariance + covariance->transpose());
  return true;
}

}  // namespace rfgo::estimator::internal
