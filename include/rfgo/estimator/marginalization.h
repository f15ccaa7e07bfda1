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

/// What kind of error a shared-error group is (MarginalizationFactor::shared_errors): it decides whether the
/// prior's record of it fades with time (decayTimeCorrelatedSharedErrors).
enum class SharedErrorKind {
  /// A satellite's persistent error (broadcast orbit and clock, code bias, atmosphere models): one error for as
  /// long as the satellite is tracked. group: the satellite's residual cluster.
  kPersistent = 0,
  /// A satellite's own multipath error, a Gauss-Markov error that fades with time. group: its residual cluster.
  kMultipath = 1,
  /// The multipath error the satellites on one side of the vehicle share (the facade across the street), Gauss-
  /// Markov too. group: -1 left, +1 right.
  kStreetSideMultipath = 2,
};

/// One shared error a factor's measurement carries: its residual's response to the error is the Jacobian column
/// of MarginalizationFactor::shared_error_parameter times `sigma`.
struct SharedError {
  SharedErrorKind kind = SharedErrorKind::kPersistent;
  int group = 0;
  double sigma = 0.0;  ///< in the shared-error parameter's unit (metres for a clock bias)
};

/// A factor to linearize. The cost and loss functions must outlive the call only.
struct MarginalizationFactor {
  const ceres::CostFunction* cost_function = nullptr;
  const ceres::LossFunction* loss_function = nullptr;  ///< nullptr = plain squared loss
  std::vector<double*> parameter_blocks;               ///< in the cost function's order
  /// With a loss: the factor is left out when its relative weight rho'(s) / rho'(0) at the current estimate
  /// is below this (0: always kept). The estimator sets its down-weight threshold on pseudorange factors.
  double minimum_robust_weight = 0.0;
  /// A measurement whose error is partly one error shared with other measurements (a satellite's pseudoranges:
  /// CovarianceOptions::persistent_satellite_errors, multipath_correlation_time_s): the parameter (index into
  /// parameter_blocks, a Euclidean block) whose Jacobian column is the residual's response to a shift of the
  /// measurement (-1: none), and the shared errors, each with its group and sigma.
  int shared_error_parameter = -1;
  std::vector<SharedError> shared_errors{};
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
  /// Per kind and group of MarginalizationFactor::shared_errors: the change of r_lin for the group's error of one
  /// sigma on every measurement the prior holds (those removed now and those earlier priors held, the time-
  /// correlated kinds faded by decayTimeCorrelatedSharedErrors), so that the covariance can count it as one error
  /// with the window's measurements of the group, not as independent noise. Entries follow every change of J and
  /// r_lin (addScalarRandomWalk).
  struct SharedErrorResidual {
    SharedErrorKind kind = SharedErrorKind::kPersistent;
    int group = 0;
    Eigen::VectorXd residual;
  };
  std::vector<SharedErrorResidual> shared_error_residuals;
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

/// Fades the prior's time-correlated shared errors (every kind but kPersistent) by `correlation` in [0, 1], the
/// Gauss-Markov correlation exp(-dt / tau) over the time dt between the keyframe just marginalized and the window's
/// new oldest: the prior's record of a multipath error is then sum_j exp(-(t - t_j) / tau) r_j over the marginalized
/// epochs t_j, t the window's start, the share of each epoch's error that is still the error the window sees.
/// (The marginalized epochs' errors are thus correlated through the window's, exp(-(t - t_j) / tau) exp(-(t - t_k) /
/// tau), which is below their own exp(-|t_j - t_k| / tau).) Records faded below 1e-9 (whitened) are removed.
void decayTimeCorrelatedSharedErrors(LinearizedPrior* prior, double correlation);

/// The prior's multipath records split by street side (SharedErrorKind::kStreetSideMultipath, group -1 left, +1
/// right of the heading) were made with the headings before a turn of the window by `angle_rad` about the vertical: a
/// half turn swaps the sides; after any other turn (but a whole one) the split was a wrong heading's, and every
/// time-correlated record is dropped (they would have faded within the correlation time). Persistent records stay.
void turnSharedErrorsAboutVertical(LinearizedPrior* prior, double angle_rad);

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
