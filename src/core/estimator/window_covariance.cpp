#include "window_covariance.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace rfgo::estimator::internal {
namespace {

using TangentCovariance = Eigen::Matrix<double, 9, 9, Eigen::RowMajor>;  // [p (3), d (3), v (3)]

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

/// The same marginal from the normal equations: H = J^T J in the tangent space, accumulated residual block by
/// residual block (Problem::EvaluateResidualBlock applies the manifolds and the robust losses, as the solver's
/// last linearization), scaled to unit diagonal (H_s = S H S, S = diag(H)^-1/2), factored by a simplicial LDL^T
/// in the window's (banded) order with the newest keyframe's [p, d, v] last, whose marginal is the inverse of
/// the factor's trailing 9 x 9: Cov = S (L22 D2 L22^T)^-1 S.
bool tangentCovarianceByNormalEquations(ceres::Problem* problem, const std::vector<double*>& blocks,
                                        KeyframeBlocks* newest, double minimum_relative_pivot, TangentCovariance* tangent) {
  struct Column {
    int first = 0, size = 0;
  };
  std::unordered_map<const double*, Column> column_of;
  int columns = 0;
  // The requested blocks [p, d, v] of the newest keyframe take the last 9 columns (the rest in window order,
  // banded): their marginal covariance is then the inverse of the trailing 9 x 9 of L D L^T.
  const std::array<const double*, 3> requested = {newest->position_enu_m, newest->orientation_xyzw,
                                                  newest->velocity_enu_m_per_s};
  const auto add_column = [&](double* block) {
    if (problem->IsParameterBlockConstant(block)) return;  // held fixed: no column
    const int size = problem->ParameterBlockTangentSize(block);
    column_of[block] = {columns, size};
    columns += size;
  };
  for (double* block : blocks) {
    if (std::find(requested.begin(), requested.end(), block) == requested.end()) add_column(block);
  }
  const int first_requested_column = columns;
  for (const double* block : requested) {
    if (std::find(blocks.begin(), blocks.end(), block) == blocks.end()) return false;
    add_column(const_cast<double*>(block));
  }
  if (columns - first_requested_column != 9) return false;  // a requested block is held constant
  // J^T J, dense (a few hundred columns), one residual block at a time; only the lower triangle (block
  // row >= block column), which is what the LDL^T reads. The touched block pairs are listed so that the
  // sparse matrix is filled from them instead of a scan of the whole dense matrix.
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajorMatrix information = RowMajorMatrix::Zero(columns, columns);
  struct TouchedBlock {
    Column rows, columns;
  };
  std::vector<TouchedBlock> touched;  // the blocks written, each once
  std::unordered_set<long long> seen;
  std::vector<ceres::ResidualBlockId> residual_blocks;
  problem->GetResidualBlocks(&residual_blocks);
  std::vector<double*> parameters;
  std::vector<Column> parameter_columns;
  std::vector<std::vector<double>> jacobians;  // row-major rows x tangent size, per parameter block
  std::vector<double*> jacobian_pointers;
  for (const ceres::ResidualBlockId id : residual_blocks) {
    problem->GetParameterBlocksForResidualBlock(id, &parameters);
    const int rows = problem->GetCostFunctionForResidualBlock(id)->num_residuals();
    jacobians.resize(parameters.size());
    jacobian_pointers.assign(parameters.size(), nullptr);
    parameter_columns.resize(parameters.size());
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
    double cost = 0.0;
    if (!problem->EvaluateResidualBlock(id, true, &cost, nullptr, jacobian_pointers.data())) return false;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      if (!jacobian_pointers[i]) continue;
      const Column row_block = parameter_columns[i];
      for (std::size_t j = 0; j < parameters.size(); ++j) {
        if (!jacobian_pointers[j] || parameter_columns[j].first > row_block.first) continue;
        const Column column_block = parameter_columns[j];
        const double* left = jacobian_pointers[i];
        const double* right = jacobian_pointers[j];
        for (int r = 0; r < rows; ++r) {
          for (int a = 0; a < row_block.size; ++a) {
            const double value = left[r * row_block.size + a];
            if (value == 0.0) continue;
            double* target = &information(row_block.first + a, column_block.first);
            for (int c = 0; c < column_block.size; ++c) target[c] += value * right[r * column_block.size + c];
          }
        }
        const long long key = static_cast<long long>(row_block.first) * columns + column_block.first;
        if (!seen.insert(key).second) continue;
        touched.push_back({row_block, column_block});
      }
    }
  }
  const Eigen::VectorXd diagonal = information.diagonal();
  if (!diagonal.allFinite() || (diagonal.array() <= 0.0).any()) return false;  // a direction without information
  const Eigen::VectorXd scale = diagonal.cwiseSqrt().cwiseInverse();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(columns) * 48);
  for (const TouchedBlock& block : touched) {
    for (int a = 0; a < block.rows.size; ++a) {
      const int i = block.rows.first + a;
      for (int c = 0; c < block.columns.size; ++c) {
        const int j = block.columns.first + c;
        if (j > i || information(i, j) == 0.0) continue;  // the upper part of a diagonal block
        entries.emplace_back(i, j, information(i, j) * scale(i) * scale(j));
      }
    }
  }
  Eigen::SparseMatrix<double> scaled(columns, columns);
  scaled.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> factor(scaled);
  if (factor.info() != Eigen::Success) return false;
  const Eigen::VectorXd pivots = factor.vectorD();
  if (!pivots.allFinite() || pivots.minCoeff() < minimum_relative_pivot) return false;
  // (H_s^-1) of the trailing 9 columns = (L22 D2 L22^T)^-1 = L22^-T D2^-1 L22^-1 (L22 unit lower triangular).
  Eigen::Matrix<double, 9, 9> trailing_l = Eigen::Matrix<double, 9, 9>::Identity();
  const Eigen::SparseMatrix<double>& strictly_lower = factor.matrixL().nestedExpression();
  for (int column = first_requested_column; column < columns; ++column) {
    for (Eigen::SparseMatrix<double>::InnerIterator entry(strictly_lower, column); entry; ++entry) {
      if (entry.row() > column) trailing_l(entry.row() - first_requested_column, column - first_requested_column) = entry.value();
    }
  }
  const Eigen::Matrix<double, 9, 9> inverse_l =
      trailing_l.triangularView<Eigen::UnitLower>().solve(Eigen::Matrix<double, 9, 9>::Identity());
  const Eigen::Matrix<double, 9, 9> scaled_covariance =
      inverse_l.transpose() * pivots.tail<9>().cwiseInverse().asDiagonal() * inverse_l;
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 9; ++j) {
      (*tangent)(i, j) = scale(first_requested_column + i) * scaled_covariance(i, j) * scale(first_requested_column + j);
    }
  }
  return true;
}

}  // namespace

bool newestKeyframeCovariance(ceres::Problem* problem, const std::vector<double*>& blocks_in_window_order,
                              KeyframeBlocks* newest, const CovarianceOptions& options,
                              Eigen::Matrix<double, 9, 9>* covariance) {
  TangentCovariance tangent;
  const bool computed = options.algorithm == CovarianceOptions::Algorithm::kSparseQr
                            ? tangentCovarianceBySparseQr(problem, newest, &tangent)
                            : tangentCovarianceByNormalEquations(problem, blocks_in_window_order, newest,
                                                                 options.minimum_relative_pivot, &tangent);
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
