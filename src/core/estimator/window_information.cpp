#include "window_information.h"

#include "rfgo/estimator/marginalization.h"
#include "rfgo/robust/robust_loss.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace rfgo::estimator::internal {
namespace {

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

/// What the residual block's robust weight w = ρ'(s) at the current parameters (s = 2 `model_cost`, its squared
/// norm without the loss) adds to its variance beyond what the loss gives a residual that follows the model:
/// (1/w − 1/w̄)₊ in units of σ², 0 without a loss; w̄ = E[ρ'(z²)], z ~ N(0, 1)
/// (robust::expectedWeightOfModelResiduals), per loss in `expected_weights`.
double downweightingExcess(ceres::Problem* problem, ceres::ResidualBlockId id, double model_cost,
                           std::unordered_map<const ceres::LossFunction*, double>* expected_weights) {
  const ceres::LossFunction* loss = problem->GetLossFunctionForResidualBlock(id);
  if (!loss) return 0.0;
  auto [entry, inserted] = expected_weights->emplace(loss, 0.0);
  if (inserted) entry->second = robust::expectedWeightOfModelResiduals(*loss);
  double rho[3] = {0.0, 1.0, 0.0};
  loss->Evaluate(2.0 * model_cost, rho);
  if (!std::isfinite(rho[1]) || !(entry->second > 0.0)) return 0.0;
  return std::max(1.0 / std::max(rho[1], 1e-12) - 1.0 / entry->second, 0.0);
}

/// Adds one evaluated residual block to J^T J (lower block triangle) and, when clustered, keeps its rows.
/// `downweighting_excess`: downweightingExcess of the block (0 without CovarianceOptions::correlated_downweighting),
/// the variance its robust weight adds, counted as multipath; `model_residual`: its norm without the loss (NaN: not
/// evaluated).
void accumulateResidualBlock(const std::vector<Column>& parameter_columns, const std::vector<double*>& jacobians,
                             const std::vector<double>& residuals, const ResidualCluster& cluster,
                             double downweighting_excess, double model_residual, std::unordered_set<long long>* seen,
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
  const double multipath_sigma =
      downweighting_excess > 0.0 ? multipathWithDownweightingSigma(cluster, downweighting_excess) : cluster.multipath_sigma;
  for (int r = 0; r < rows; ++r) {
    const double response = has_bias ? jacobians[bias][r] : 0.0;
    ClusteredRow row{cluster.id, residuals[static_cast<std::size_t>(r)], response * cluster.bias_sigma, response,
                     response * cluster.persistent_sigma, response * multipath_sigma, cluster.street_side,
                     model_residual, {}};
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
  for (const auto& shared : prior.prior().shared_error_residuals) {
    const Eigen::VectorXd& residual = shared.residual;
    auto [entry, inserted] = window->prior_shared_error_gradients.emplace(
        std::make_pair(shared.kind, shared.group), Eigen::VectorXd::Zero(window->columns));
    for (std::size_t i = 0; i < parameter_columns.size(); ++i) {
      if (!jacobians[i]) continue;
      const Eigen::Map<const RowMajorMatrix> jacobian(jacobians[i], rows, parameter_columns[i].size);
      entry->second.segment(parameter_columns[i].first, parameter_columns[i].size) += jacobian.transpose() * residual;
    }
  }
}

}  // namespace

bool buildInformation(ceres::Problem* problem, const std::vector<double*>& blocks, KeyframeBlocks* newest,
                      const ResidualClusters* clusters, const CovarianceOptions& options, WindowInformation* window) {
  const bool model_residuals = options.correlated_downweighting || options.pseudorange_variance_factor;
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
    // Only pseudoranges (a cluster with a bias column) carry a multipath error and a model residual.
    double model_cost = std::numeric_limits<double>::quiet_NaN();
    if (model_residuals && cluster.id >= 0 && cluster.bias_parameter >= 0 &&
        !problem->EvaluateResidualBlock(id, false, &model_cost, nullptr, nullptr)) {
      model_cost = std::numeric_limits<double>::quiet_NaN();
    }
    const double excess = options.correlated_downweighting && std::isfinite(model_cost)
                              ? downweightingExcess(problem, id, model_cost, &expected_weights)
                              : 0.0;
    accumulateResidualBlock(parameter_columns, jacobian_pointers, residuals, cluster, excess,
                            std::sqrt(2.0 * model_cost), &seen, window);
    if (const auto* prior = dynamic_cast<const MarginalizationPrior*>(cost)) {
      addPriorSharedErrors(*prior, parameter_columns, jacobian_pointers, window);
    }
  }
  return true;
}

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

}  // namespace rfgo::estimator::internal
