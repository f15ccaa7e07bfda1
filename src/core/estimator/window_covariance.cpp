#include "window_covariance.h"

#include "window_cluster_effects.h"
#include "window_information.h"
#include "window_variance_factor.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace rfgo::estimator::internal {
namespace {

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
/// expectation under the model is (1 - h_c)^2 ratio^2 + F / s^T s, h_c = s^T H_cc s / s^T s the share of such a
/// bias the fit absorbs, F the residuals' variance factor (1: the model's noise); pooled with the weights s^T s, at
/// least 0.
double estimatedSharedBiasRatio2(const SharedBiasProjection& projection, double variance_factor) {
  double numerator = 0.0, denominator = 0.0;
  for (Eigen::Index c = 0; c < projection.response_energy.size(); ++c) {
    const double energy = projection.response_energy(c);
    if (!(energy > 0.0)) continue;
    const double absorbed = std::min(projection.absorbed(c, c) / energy, 1.0 - 1e-3);
    const double remainder2 = (1.0 - absorbed) * (1.0 - absorbed);
    numerator +=
        (projection.response_residual(c) * projection.response_residual(c) / energy - variance_factor) / remainder2;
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

/// The cluster-robust (sandwich) correction of the marginal, from the rows' effects v_k (clusterEffects):
///   P = sum_c a_c a_c^T - sum_k p_k^2 v_k v_k^T  (the persistent errors, CovarianceOptions::
///       persistent_satellite_errors: the model's independent part made one shared error per cluster), with
///       a_c = sum_{k in c} p_k v_k + X^T d_c, d_c the marginalization prior's gradient change for the cluster's
///       persistent errors in the measurements it holds (WindowInformation::prior_shared_error_gradients),
///     + sum_c m_c m_c^T + l l^T + r r^T - sum_k q_k^2 v_k v_k^T  (the multipath errors, CovarianceOptions::
///       correlated_multipath: one shared error per cluster over the window, independent of the persistent one),
///       m_c = sum_{k in c} sqrt(1 - s_k^2) q_k v_k, l (r) = sum_k |s_k| q_k v_k over the rows whose satellite is on the
///       left (right) of the heading, s_k = sin(azimuth - heading) (CovarianceOptions::multipath_street_sides; else 0),
///       each plus X^T of the prior's record of the same error (faded, CovarianceOptions::
///       multipath_correlation_time_s; none with 0),
///   B = ratio^2 sum_c g_c g_c^T,  g_c = sum_{k in c} s_k v_k  (the shared bias, CovarianceOptions::SatelliteBias),
///   D = G / (G - 1) sum_c (sum_{k in c} r_k v_k)(...)^T - sum_k v_k v_k^T,
/// i.e. the clustered residuals' empirical information in place of the model's. Returned: C + (B - C)_+ with
/// C = P_+ + (D - P_+)_+ (X_+: the positive part), which is at least P_+, at least D and at least B, so the
/// covariance is never below the model's, the shared errors', the sandwich's or the shared bias's. With the
/// pseudorange variance factor F (`variance_factor`, 1: none; the caller scales the model's marginal by it), P and
/// the model's sum_k v_k v_k^T in D are F times as large and B's ratio takes F as the residuals' noise: the terms
/// sized by the variance model grow with it, and those read from the residuals are measured against them. G: the
/// number of clusters; s_k (p_k, q_k) the row's response to a bias of one sigma (of the persistent, the multipath
/// sigma) on its measurement. The prior's own independent share of the persistent (and the carried multipath)
/// variance is not taken out of the model's part (it is 1/N of the shared one after N epochs), which leaves the sum
/// slightly conservative.
/// With `sensitivity`, also the window's satellite-bias sensitivity (protection levels).
TangentCovariance clusteredCorrection(const WindowInformation& window, const Factor& factor, const Eigen::VectorXd& scale,
                                      const CovarianceOptions& options, double variance_factor,
                                      SatelliteBiasSensitivity* sensitivity) {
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
  persistent += effects.left_side * effects.left_side.transpose() + effects.right_side * effects.right_side.transpose();
  persistent -= effects.shared_independent;
  // The shared biases the model does not have: a bias of ratio x sigma on all of a cluster's rows moves the
  // newest state by ratio x sum_k bias_response_k v_k.
  Eigen::Matrix<double, 9, 9> shared = Eigen::Matrix<double, 9, 9>::Zero();
  double ratio2 = 0.0;
  if (options.satellite_bias == CovarianceOptions::SatelliteBias::kFixed) {
    ratio2 = options.satellite_bias_sigma_ratio * options.satellite_bias_sigma_ratio;
  } else if (options.satellite_bias == CovarianceOptions::SatelliteBias::kEstimated) {
    ratio2 = estimatedSharedBiasRatio2(projectSharedBiases(window, factor, scale, &ClusteredRow::bias_response),
                                       variance_factor);
  }
  if (sensitivity) {
    *sensitivity = satelliteBiasSensitivity(
        window, projectSharedBiases(window, factor, scale, &ClusteredRow::metre_response), effects.metre_effects);
  }
  if (ratio2 > 0.0) {
    for (const auto& [cluster, effect] : effects.bias_effects) shared += ratio2 * effect * effect.transpose();
  }
  const Eigen::Matrix<double, 9, 9> persistent_part = variance_factor * positivePart(persistent);
  const Eigen::Matrix<double, 9, 9> correction =
      persistent_part + positivePart(empirical - variance_factor * effects.model - persistent_part);
  return correction + positivePart(shared - correction);  // at least the sandwich's excess and the shared bias's
}

/// The marginal from the normal equations: H = J^T J in the tangent space, accumulated residual block by
/// residual block (Problem::EvaluateResidualBlock applies the manifolds and the robust losses, as the solver's
/// last linearization), scaled to unit diagonal, factored by a simplicial LDL^T in the window's (banded) order
/// with the newest keyframe's [p, d, v] last, whose marginal is the inverse of the factor's trailing 9 x 9:
/// Cov = S (L22 D2 L22^T)^-1 S; with `clusters`, plus the cluster-robust correction. With
/// CovarianceOptions::pseudorange_variance_factor the model's marginal and the correction's terms sized by the
/// variance model are F times as large (`variance_factor`), and the correction's residual-based terms are measured
/// against them (clusteredCorrection).
bool tangentCovarianceByNormalEquations(ceres::Problem* problem, const std::vector<double*>& blocks,
                                        KeyframeBlocks* newest, const CovarianceOptions& options,
                                        const ResidualClusters* clusters, TangentCovariance* tangent,
                                        SatelliteBiasSensitivity* sensitivity, double* variance_factor) {
  WindowInformation window;
  if (!buildInformation(problem, blocks, newest, clusters, options, &window)) return false;
  Factor factor;
  Eigen::VectorXd scale;
  if (!factorScaled(window, options.minimum_relative_pivot, &factor, &scale)) return false;
  *tangent = trailingMarginal(window, factor, scale);
  double factor_of_model = 1.0;
  if (clusters && options.pseudorange_variance_factor) {
    factor_of_model = pseudorangeVarianceFactor(window, factor, scale);
    *variance_factor = factor_of_model;
    *tangent *= factor_of_model;
    if (sensitivity) sensitivity->residual_variance_factor = factor_of_model;
  }
  // Also without GNSS rows in the window (an outage): the prior still holds the persistent errors of the epochs
  // it marginalized.
  if (clusters && (!window.clustered_rows.empty() || !window.prior_shared_error_gradients.empty())) {
    *tangent += clusteredCorrection(window, factor, scale, options, factor_of_model, sensitivity);
  }
  return true;
}

}  // namespace

bool newestKeyframeCovariance(ceres::Problem* problem, const std::vector<double*>& blocks_in_window_order,
                              KeyframeBlocks* newest, const CovarianceOptions& options,
                              Eigen::Matrix<double, 9, 9>* covariance, const ResidualClusters* clusters,
                              SatelliteBiasSensitivity* satellite_bias_sensitivity,
                              double* pseudorange_variance_factor) {
  TangentCovariance tangent;
  if (satellite_bias_sensitivity) *satellite_bias_sensitivity = SatelliteBiasSensitivity{};
  double variance_factor = std::numeric_limits<double>::quiet_NaN();
  const bool computed = options.algorithm == CovarianceOptions::Algorithm::kSparseQr
                            ? tangentCovarianceBySparseQr(problem, newest, &tangent)
                            : tangentCovarianceByNormalEquations(problem, blocks_in_window_order, newest, options,
                                                                 clusters, &tangent, satellite_bias_sensitivity,
                                                                 &variance_factor);
  if (pseudorange_variance_factor) {
    *pseudorange_variance_factor = computed ? variance_factor : std::numeric_limits<double>::quiet_NaN();
  }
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
