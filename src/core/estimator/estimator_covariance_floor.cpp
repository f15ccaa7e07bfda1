// EstimatorCore: the satellite-bias floor of the newest keyframe's position covariance.
//
// Errors that persist longer than the window (NLOS, multipath of a slow reflection, orbit) do not average out
// over its keyframes, and the part of them that a position shift explains never shows in the residuals. Per
// satellite s used at the newest keyframe, the mean residual over the window, robust-weighted, r_s, estimates
// what persists, less what N_s independent errors of the variance model sigma_s would leave in a mean
// (sigma_s^2 / N_s); the residuals show m - n of the m dimensions of independent biases per satellite (n
// unknowns: 3 position, one clock per constellation), so sigma_b^2 = max(0, sum w_s (r_s^2 - sigma_s^2 / N_s))
// / sum w_s * m / (m - n). The
// position error such biases leave in a single epoch's weighted least squares,
//   P_floor = S (sigma_b^2 I) S^T,   S = (G^T W G)^-1 G^T W,  W = diag(w_s / sigma_s^2),
// (G the epoch's geometry: line of sight and clock columns) is the floor: only the part of P_floor above the
// window's position covariance is added.
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <map>

#include "estimator_core.h"
#include "rfgo/robust/robust_loss.h"

namespace rfgo::estimator::internal {
namespace {

struct SatelliteTrack {
  double weighted_residual_m = 0.0, weight = 0.0;  ///< sum of w r, sum of w over the window
  double weighted_variance_m2 = 0.0;               ///< sum of w sigma^2
  int epochs = 0;
  double newest_weight = 0.0;                      ///< w at the newest keyframe
};

}  // namespace

void EstimatorCore::applySatelliteBiasFloor() {
  if (!newest_covariance_valid_ || window_.size() < 2) return;
  std::map<gnss::SatelliteId, SatelliteTrack> tracks;
  for (const auto& keyframe : window_) {
    if (keyframe->loosely_coupled) continue;
    for (const UsedSignal& signal : keyframe->signals) {
      const double residual = pseudorangeResidualMetres(*keyframe, signal);
      const double whitened = residual / signal.measurement.pseudorange_sigma_m;
      const double weight = robust::relativeWeight(pseudorange_loss_, whitened * whitened);
      SatelliteTrack& track = tracks[signal.measurement.satellite];
      track.weighted_residual_m += weight * residual;
      track.weight += weight;
      track.weighted_variance_m2 += weight * signal.measurement.pseudorange_sigma_m * signal.measurement.pseudorange_sigma_m;
      ++track.epochs;
      if (keyframe == window_.back()) track.newest_weight = weight;
    }
  }
  const Keyframe& newest = *window_.back();
  const Eigen::Vector3d antenna_ecef = frame_->enuToEcef(
      Eigen::Map<const Eigen::Vector3d>(newest.blocks.position_enu_m) +
      Eigen::Map<const Eigen::Quaterniond>(newest.blocks.orientation_xyzw) * options_.antenna_lever_arm_body_m);
  std::map<int, int> clock_column;
  for (const UsedSignal& signal : newest.signals) clock_column.emplace(signal.clock_index, 3 + static_cast<int>(clock_column.size()));
  const int m = static_cast<int>(newest.signals.size()), n = 3 + static_cast<int>(clock_column.size());
  if (m <= n) return;
  Eigen::MatrixXd geometry = Eigen::MatrixXd::Zero(m, n);
  Eigen::VectorXd weights(m);
  double persistent_sum = 0.0, weight_sum = 0.0;
  for (int i = 0; i < m; ++i) {
    const UsedSignal& signal = newest.signals[static_cast<std::size_t>(i)];
    const Eigen::Vector3d line_of_sight =
        frame_->rotateEcefToEnu((signal.measurement.satellite_position_ecef_m - antenna_ecef).normalized());
    geometry.row(i).head<3>() = -line_of_sight.transpose();
    geometry(i, clock_column.at(signal.clock_index)) = 1.0;
    const SatelliteTrack& track = tracks.at(signal.measurement.satellite);
    const double mean_residual_m = track.weight > 0.0 ? track.weighted_residual_m / track.weight : 0.0;
    const double noise_in_mean_m2 = track.weight > 0.0 ? track.weighted_variance_m2 / track.weight / track.epochs : 0.0;
    const double weight = track.newest_weight;
    weights(i) = weight / (signal.measurement.pseudorange_sigma_m * signal.measurement.pseudorange_sigma_m);
    persistent_sum += weight * (mean_residual_m * mean_residual_m - noise_in_mean_m2);
    weight_sum += weight;
  }
  if (!(weight_sum > 0.0) || !(persistent_sum > 0.0)) return;
  const double bias_variance_m2 = static_cast<double>(m) / (m - n) * persistent_sum / weight_sum;
  const Eigen::MatrixXd normal = geometry.transpose() * weights.asDiagonal() * geometry;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(normal);
  if (!lu.isInvertible()) return;
  const Eigen::MatrixXd projection = lu.inverse() * geometry.transpose() * weights.asDiagonal();  // S
  const Eigen::Matrix3d floor = bias_variance_m2 * projection.topRows<3>() * projection.topRows<3>().transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> excess(floor - newest_covariance_.topLeftCorner<3, 3>());
  const Eigen::Vector3d positive = excess.eigenvalues().cwiseMax(0.0);
  newest_covariance_.topLeftCorner<3, 3>() += excess.eigenvectors() * positive.asDiagonal() * excess.eigenvectors().transpose();
}

}  // namespace rfgo::estimator::internal
