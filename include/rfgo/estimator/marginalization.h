#pragma once
/// @file marginalization.h
/// Marginalization of the oldest keyframe by the Schur complement, and the prior factor it leaves behind.
///
/// The factors that touch the blocks to remove are linearized at the current estimate (call it after the
/// solve, so that this is the final estimate). Robust losses are applied as the usual sqrt(rho'(s))
/// re-weighting with rho' evaluated there; a factor whose relative weight rho'(s) / rho'(0) is below its
/// MarginalizationFactor::minimum_robust_weight is an outlier at the final estimate and is left out, so
/// that it does not become permanent prior information. In the tangent spaces of all involved blocks this gives
/// the Gauss-Newton system  H dx = -g ; the Schur complement on the removed part leaves
///   S = H_kk - H_km H_mm^+ H_mk,   s = g_k - H_km H_mm^+ g_m
/// on the kept blocks, which the MarginalizationPrior factor represents as a linear residual
///   r(x) = J (x [-] x_lin) + r_lin,   with J^T J = S and J^T r_lin = s,
/// evaluated at the kept blocks' linearization points x_lin forever after (first-estimates Jacobians).

#include <ceres/cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace rfgo::estimator {

/// A parameter block known to the marginalizer.
struct MarginalizationBlock {
  double* data = nullptr;                   ///< the block's storage (its identity)
  int ambient_size = 0;
  const ceres::Manifold* manifold = nullptr;  ///< nullptr = Euclidean
};

/// A factor to linearize. The cost and loss functions must outlive the call only.
struct MarginalizationFactor {
  const ceres::CostFunction* cost_function = nullptr;
  const ceres::LossFunction* loss_function = nullptr;  ///< nullptr = plain squared loss
  std::vector<double*> parameter_blocks;               ///< in the cost function's order
  /// With a loss: the factor is left out when its relative weight rho'(s) / rho'(0) at the current estimate
  /// is below this (0: always kept). The estimator sets its down-weight threshold on pseudorange factors.
  double minimum_robust_weight = 0.0;
  /// A measurement whose error is partly persistent, one error shared by its group's measurements (a
  /// satellite's pseudoranges: CovarianceOptions::persistent_satellite_errors): the group (-1: none), the
  /// parameter (index into parameter_blocks, a Euclidean block) whose Jacobian column is the residual's response
  /// to a shift of the measurement, and the persistent error's sigma in that parameter's unit.
  int shared_error_group = -1;
  int shared_error_parameter = -1;
  double shared_error_sigma = 0.0;
};

/// Options of the Schur-complement step.
struct MarginalizationOptions {
  double eigenvalue_threshold = 1e-8;  ///< eigenvalues below this (relative to the largest) are dropped
};

/// The linear prior on the kept blocks.
struct LinearizedPrior {
  std::size_t factors_left_out = 0;                    ///< robust factors below their minimum_robust_weight
  std::vector<MarginalizationBlock> blocks;            ///< the kept blocks, in column order
  std::vector<std::vector<double>> linearization_points;  ///< a copy of each kept block at linearization
  Eigen::MatrixXd jacobian;       ///< J, rows x (sum of tangent sizes)
  Eigen::VectorXd residual;       ///< r_lin
  /// Per group of MarginalizationFactor::shared_error_group: the change of r_lin for the group's persistent
  /// error of one sigma on every measurement the prior holds (those removed now and those earlier priors held),
  /// so that the covariance can count it as one error with the window's measurements of the group, not as
  /// independent noise. Entries follow every change of J and r_lin (addScalarRandomWalk).
  std::vector<std::pair<int, Eigen::VectorXd>> shared_error_residuals;
  bool empty() const { return blocks.empty() || jacobian.rows() == 0; }
  int tangentSize() const { return static_cast<int>(jacobian.cols()); }
};

/// Linearizes `factors` and marginalizes `removed` (every other block they touch is kept).
/// `known_blocks` gives the size and manifold of every block the factors touch.
/// Throws std::invalid_argument if a factor touches a block that is not in `known_blocks`.
LinearizedPrior marginalize(const std::vector<MarginalizationFactor>& factors,
                            const std::vector<MarginalizationBlock>& known_blocks,
                            const std::vector<double*>& removed, const MarginalizationOptions& options = {});

/// Lets the Euclidean scalar block `block` of `prior` drift as a random walk of `variance` [block unit^2] since
/// the prior was linearized: the information H = J^T J becomes (H^-1 + variance e e^T)^-1 (Woodbury),
///   H' = H - (H e)(H e)^T / (e^T H e + 1 / variance),  b' likewise,
/// applied in square-root form as J' = (I - beta u u^T) J, r' = (I - beta u u^T) r with u = J e and
/// beta = (1 - sqrt(1 - e^T H e / (e^T H e + 1 / variance))) / e^T H e; the shared-error residuals likewise. An
/// infinite variance removes the block's information (and its correlations) from the prior. Returns false if
/// `block` is not a Euclidean size-1 block of it.
bool addScalarRandomWalk(LinearizedPrior* prior, const double* block, double variance);

/// The prior as a Ceres cost function over the kept blocks (in LinearizedPrior::blocks order).
class MarginalizationPrior final : public ceres::CostFunction {
 public:
  explicit MarginalizationPrior(LinearizedPrior prior);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;
  const LinearizedPrior& prior() const { return prior_; }

 private:
  LinearizedPrior prior_;
  std::vector<int> tangent_offsets_;
};

}  // namespace rfgo::estimator
