#include "rfgo/estimator/marginalization.h"

#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/imu/so3.h"
#include "rfgo/robust/robust_loss.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace rfgo::estimator {
namespace {

int tangentSizeOf(const MarginalizationBlock& block) {
  return block.manifold ? block.manifold->TangentSize() : block.ambient_size;
}

// Jacobian of the residual w.r.t. the block's tangent space: J_ambient * PlusJacobian(x).
Eigen::MatrixXd toTangent(const Eigen::MatrixXd& ambient_jacobian, const MarginalizationBlock& block) {
  if (!block.manifold) return ambient_jacobian;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> plus_jacobian(
      block.ambient_size, block.manifold->TangentSize());
  block.manifold->PlusJacobian(block.data, plus_jacobian.data());
  return ambient_jacobian * plus_jacobian;
}

// d (x [-] x_lin) / d x_ambient at x, with `delta` = x [-] x_lin (tangent). For the orientation manifold,
// Log(q_lin^-1 q Exp(d)) = delta + Jr^-1(delta) d to first order, so the ambient jacobian is Jr^-1(delta) M(q),
// M the Minus jacobian at q: exact at every x. The yaw of a window aligned at rest moves far from the prior's
// linearization point (by the whole heading when the vehicle first moves); M(q) alone, exact only at x = x_lin,
// then gave a gradient that was no descent direction and stalled the solve. Other manifolds: M(x) (exact at x_lin).
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
RowMajorMatrix priorMinusJacobian(const MarginalizationBlock& block, const double* x, const double* delta) {
  RowMajorMatrix minus_jacobian(block.manifold->TangentSize(), block.ambient_size);
  block.manifold->MinusJacobian(x, minus_jacobian.data());
  if (dynamic_cast<const imu::OrientationManifold*>(block.manifold)) {
    minus_jacobian = imu::rightJacobianInverse(Eigen::Map<const Eigen::Vector3d>(delta)) * minus_jacobian;
  }
  return minus_jacobian;
}

}  // namespace

bool addScalarRandomWalk(LinearizedPrior* prior, const double* block, double variance) {
  int column = 0;
  const MarginalizationBlock* found = nullptr;
  for (const MarginalizationBlock& candidate : prior->blocks) {
    if (candidate.data == block) {
      found = &candidate;
      break;
    }
    column += tangentSizeOf(candidate);
  }
  if (!found || found->manifold || found->ambient_size != 1) return false;
  if (prior->jacobian.rows() == 0 || !(variance > 0.0)) return true;
  const Eigen::VectorXd u = prior->jacobian.col(column);
  const double information = u.squaredNorm();  // e^T H e
  if (information <= 0.0) return true;
  const double kept = std::isinf(variance) ? 0.0 : (1.0 / variance) / (information + 1.0 / variance);  // 1 - Hdd gamma
  const double beta = (1.0 - std::sqrt(kept)) / information;
  const Eigen::RowVectorXd u_t_jacobian = u.transpose() * prior->jacobian;
  const double u_t_residual = u.dot(prior->residual);
  prior->jacobian -= beta * u * u_t_jacobian;
  prior->residual -= beta * u_t_residual * u;
  for (auto& shared : prior->shared_error_residuals) shared.residual -= beta * u.dot(shared.residual) * u;
  return true;
}

void decayTimeCorrelatedSharedErrors(LinearizedPrior* prior, double correlation) {
  const double kept = std::clamp(correlation, 0.0, 1.0);
  auto& shared = prior->shared_error_residuals;
  for (auto& entry : shared) {
    if (entry.kind != SharedErrorKind::kPersistent) entry.residual *= kept;
  }
  // A record faded below 1e-9 of one whitened residual (a satellite set long ago) moves nothing any more.
  shared.erase(std::remove_if(shared.begin(), shared.end(),
                              [](const LinearizedPrior::SharedErrorResidual& entry) {
                                return entry.kind != SharedErrorKind::kPersistent &&
                                       !(entry.residual.norm() >= 1e-9);
                              }),
               shared.end());
}

void turnSharedErrorsAboutVertical(LinearizedPrior* prior, double angle_rad) {
  const double turn = std::abs(std::remainder(angle_rad, 2.0 * M_PI));  // in [0, pi]
  if (turn < 1e-9) return;
  if (std::abs(turn - M_PI) < 1e-9) {
    for (auto& record : prior->shared_error_residuals) {
      if (record.kind == SharedErrorKind::kStreetSideMultipath) record.group = -record.group;
    }
    return;
  }
  decayTimeCorrelatedSharedErrors(prior, 0.0);
}

namespace {

// Jacobi scaling of a symmetric positive semi-definite matrix: s_i = 1 / sqrt(H_ii) (1 where H_ii <= 0).
Eigen::VectorXd jacobiScaling(const Eigen::MatrixXd& matrix) {
  return matrix.diagonal().unaryExpr([](double d) { return d > 0.0 ? 1.0 / std::sqrt(d) : 1.0; });
}

// H^+ from the eigen-decomposition of S H S (S: Jacobi scaling), eigenvalues below threshold * max dropped.
Eigen::MatrixXd scaledPseudoInverse(const Eigen::MatrixXd& matrix, double threshold) {
  const Eigen::VectorXd s = jacobiScaling(matrix);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(s.asDiagonal() * matrix * s.asDiagonal());
  const double largest = std::max(solver.eigenvalues().cwiseAbs().maxCoeff(), 1e-300);
  const Eigen::VectorXd inverse_values = solver.eigenvalues().unaryExpr(
      [&](double value) { return value > threshold * largest ? 1.0 / value : 0.0; });
  return s.asDiagonal() * solver.eigenvectors() * inverse_values.asDiagonal() * solver.eigenvectors().transpose() *
         s.asDiagonal();
}

// The prior's J from the Schur complement A, and the map T with r = T g for a gradient g (J^T J = A, J^T T g = g on
// the retained directions), over the directions of the Jacobi-scaled A whose eigenvalue is above threshold * max.
// With S A S = V L V^T: J = L^1/2 V^T S^-1, T = L^-1/2 V^T S.
Eigen::MatrixXd factorizeSchurComplement(const Eigen::MatrixXd& schur, double threshold, LinearizedPrior* prior) {
  const Eigen::VectorXd s = jacobiScaling(schur);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(s.asDiagonal() * schur * s.asDiagonal());
  const double largest = std::max(solver.eigenvalues().maxCoeff(), 1e-300);
  std::vector<int> retained;
  for (int i = 0; i < schur.rows(); ++i) {
    if (solver.eigenvalues()(i) > threshold * largest) retained.push_back(i);
  }
  const int rows = static_cast<int>(retained.size());
  prior->jacobian.resize(rows, schur.rows());
  Eigen::MatrixXd residual_map(rows, schur.rows());
  for (int k = 0; k < rows; ++k) {
    const double value = solver.eigenvalues()(retained[static_cast<std::size_t>(k)]);
    const Eigen::VectorXd vector = solver.eigenvectors().col(retained[static_cast<std::size_t>(k)]);
    prior->jacobian.row(k) = std::sqrt(value) * vector.cwiseQuotient(s).transpose();
    residual_map.row(k) = vector.cwiseProduct(s).transpose() / std::sqrt(value);
  }
  return residual_map;
}

// A shared-error group: its kind and group number.
using SharedErrorKey = std::pair<SharedErrorKind, int>;

// The Gauss-Newton system of the factors in the marginalization's column layout, with per shared-error group
// the gradient's change for the group's error of one sigma.
struct LinearSystem {
  Eigen::MatrixXd hessian;
  Eigen::VectorXd gradient;
  std::map<SharedErrorKey, Eigen::VectorXd> shared_error_gradients;
  std::size_t factors_left_out = 0;
};

// The factor's residual responses to its shared errors (a measurement's own, or those a prior carries), before
// the robust weight.
std::vector<std::pair<SharedErrorKey, Eigen::VectorXd>> sharedErrorResponses(
    const MarginalizationFactor& factor,
    const std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>& ambient) {
  std::vector<std::pair<SharedErrorKey, Eigen::VectorXd>> responses;
  if (const auto* prior = dynamic_cast<const MarginalizationPrior*>(factor.cost_function)) {
    for (const auto& entry : prior->prior().shared_error_residuals) {
      responses.emplace_back(SharedErrorKey{entry.kind, entry.group}, entry.residual);
    }
    return responses;
  }
  const int parameter = factor.shared_error_parameter;
  if (parameter < 0 || static_cast<std::size_t>(parameter) >= ambient.size() ||
      ambient[static_cast<std::size_t>(parameter)].cols() != 1) {
    return responses;
  }
  for (const SharedError& error : factor.shared_errors) {
    if (!(error.sigma > 0.0)) continue;
    responses.emplace_back(SharedErrorKey{error.kind, error.group},
                           ambient[static_cast<std::size_t>(parameter)].col(0) * error.sigma);
  }
  return responses;
}

// Adds one factor, linearized at the current estimate with its robust weight, to the system.
void accumulateFactor(const MarginalizationFactor& factor,
                      std::unordered_map<const double*, MarginalizationBlock>& known,
                      std::unordered_map<const double*, int>& offset_of, LinearSystem* system) {
  const int residual_size = factor.cost_function->num_residuals();
  const std::vector<int32_t>& sizes = factor.cost_function->parameter_block_sizes();
  Eigen::VectorXd residual(residual_size);
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> ambient(sizes.size());
  std::vector<double*> jacobian_pointers(sizes.size());
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    ambient[b].resize(residual_size, sizes[b]);
    jacobian_pointers[b] = ambient[b].data();
  }
  if (!factor.cost_function->Evaluate(factor.parameter_blocks.data(), residual.data(), jacobian_pointers.data())) {
    return;  // a factor that cannot be evaluated contributes nothing (same as Ceres rejecting the step)
  }
  double weight = 1.0;
  if (factor.loss_function) {
    double rho[3];
    factor.loss_function->Evaluate(residual.squaredNorm(), rho);
    if (robust::relativeWeight(*factor.loss_function, residual.squaredNorm()) < factor.minimum_robust_weight) {
      ++system->factors_left_out;
      return;
    }
    weight = std::sqrt(std::max(rho[1], 0.0));
  }
  residual *= weight;
  std::vector<Eigen::MatrixXd> tangent(sizes.size());
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    tangent[b] = weight * toTangent(ambient[b], known[factor.parameter_blocks[b]]);
  }
  const auto responses = sharedErrorResponses(factor, ambient);
  for (std::size_t a = 0; a < sizes.size(); ++a) {
    const int row = offset_of[factor.parameter_blocks[a]];
    system->gradient.segment(row, tangent[a].cols()) += tangent[a].transpose() * residual;
    for (std::size_t b = 0; b < sizes.size(); ++b) {
      const int column = offset_of[factor.parameter_blocks[b]];
      system->hessian.block(row, column, tangent[a].cols(), tangent[b].cols()) += tangent[a].transpose() * tangent[b];
    }
    for (const auto& [key, response] : responses) {
      auto [entry, inserted] =
          system->shared_error_gradients.emplace(key, Eigen::VectorXd::Zero(system->gradient.size()));
      entry->second.segment(row, tangent[a].cols()) += tangent[a].transpose() * (weight * response);
    }
  }
}

}  // namespace

LinearizedPrior marginalize(const std::vector<MarginalizationFactor>& factors,
                            const std::vector<MarginalizationBlock>& known_blocks,
                            const std::vector<double*>& removed, const MarginalizationOptions& options) {
  std::unordered_map<const double*, MarginalizationBlock> known;
  for (const MarginalizationBlock& block : known_blocks) known[block.data] = block;

  // Column layout: removed blocks first, then every other block the factors touch, in first-seen order.
  std::vector<MarginalizationBlock> ordered;
  std::unordered_map<const double*, int> offset_of;
  int removed_size = 0, total_size = 0;
  auto place = [&](double* data) {
    if (offset_of.count(data)) return;
    const auto found = known.find(data);
    if (found == known.end()) throw std::invalid_argument("marginalize: a factor touches an unknown parameter block");
    offset_of[data] = total_size;
    total_size += tangentSizeOf(found->second);
    ordered.push_back(found->second);
  };
  for (double* data : removed) place(data);
  removed_size = total_size;
  for (const MarginalizationFactor& factor : factors) {
    for (double* data : factor.parameter_blocks) place(data);
  }

  LinearSystem system{Eigen::MatrixXd::Zero(total_size, total_size), Eigen::VectorXd::Zero(total_size), {}, 0};
  for (const MarginalizationFactor& factor : factors) accumulateFactor(factor, known, offset_of, &system);

  const int kept_size = total_size - removed_size;
  LinearizedPrior prior;
  prior.factors_left_out = system.factors_left_out;
  if (kept_size == 0) return prior;
  // Pseudo-inverse of the removed block (it may be rank deficient, e.g. an unobserved clock). Both eigen-
  // decompositions run on the Jacobi-scaled matrix (unit diagonal), so that the relative eigenvalue threshold
  // sees rank deficiency, not units: unscaled, a well-observed orientation (information ~1e8 rad^-2 from a good
  // gyro) would push out a position known to a few metres (~0.1 m^-2) during a GNSS outage.
  const Eigen::MatrixXd& hessian = system.hessian;
  const Eigen::MatrixXd h_mm = 0.5 * (hessian.topLeftCorner(removed_size, removed_size) +
                                      hessian.topLeftCorner(removed_size, removed_size).transpose());
  const Eigen::MatrixXd h_mm_inverse = scaledPseudoInverse(h_mm, options.eigenvalue_threshold);
  const Eigen::MatrixXd h_km = hessian.bottomLeftCorner(kept_size, removed_size);
  const Eigen::MatrixXd schur =
      hessian.bottomRightCorner(kept_size, kept_size) - h_km * h_mm_inverse * h_km.transpose();
  const auto schur_gradient = [&](const Eigen::VectorXd& gradient) -> Eigen::VectorXd {
    return gradient.tail(kept_size) - h_km * (h_mm_inverse * gradient.head(removed_size));
  };
  const Eigen::MatrixXd residual_map =
      factorizeSchurComplement(0.5 * (schur + schur.transpose()), options.eigenvalue_threshold, &prior);
  prior.residual = residual_map * schur_gradient(system.gradient);
  for (const auto& [key, gradient] : system.shared_error_gradients) {
    prior.shared_error_residuals.push_back({key.first, key.second, residual_map * schur_gradient(gradient)});
  }
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    if (offset_of[ordered[i].data] < removed_size) continue;
    prior.blocks.push_back(ordered[i]);
    prior.linearization_points.emplace_back(ordered[i].data, ordered[i].data + ordered[i].ambient_size);
  }
  return prior;
}

MarginalizationPrior::MarginalizationPrior(LinearizedPrior prior) : prior_(std::move(prior)) {
  set_num_residuals(static_cast<int>(prior_.jacobian.rows()));
  int offset = 0;
  for (const MarginalizationBlock& block : prior_.blocks) {
    mutable_parameter_block_sizes()->push_back(block.ambient_size);
    tangent_offsets_.push_back(offset);
    offset += tangentSizeOf(block);
  }
}

bool MarginalizationPrior::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const int rows = static_cast<int>(prior_.jacobian.rows());
  Eigen::VectorXd delta(prior_.tangentSize());
  for (std::size_t b = 0; b < prior_.blocks.size(); ++b) {
    const MarginalizationBlock& block = prior_.blocks[b];
    const int size = tangentSizeOf(block);
    if (block.manifold) {
      block.manifold->Minus(parameters[b], prior_.linearization_points[b].data(), delta.data() + tangent_offsets_[b]);
    } else {
      for (int i = 0; i < size; ++i) delta(tangent_offsets_[b] + i) = parameters[b][i] - prior_.linearization_points[b][i];
    }
  }
  Eigen::Map<Eigen::VectorXd>(residuals, rows) = prior_.residual + prior_.jacobian * delta;
  if (!jacobians) return true;
  for (std::size_t b = 0; b < prior_.blocks.size(); ++b) {
    if (!jacobians[b]) continue;
    const MarginalizationBlock& block = prior_.blocks[b];
    const int size = tangentSizeOf(block);
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> out(jacobians[b], rows,
                                                                                            block.ambient_size);
    const Eigen::MatrixXd tangent_part = prior_.jacobian.middleCols(tangent_offsets_[b], size);
    if (block.manifold) {
      out = tangent_part * priorMinusJacobian(block, parameters[b], delta.data() + tangent_offsets_[b]);
    } else {
      out = tangent_part;
    }
  }
  return true;
}

}  // namespace rfgo::estimator
