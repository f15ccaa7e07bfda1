#pragma once
// Internal: builds the Ceres problem of the current window, and the list of blocks/factors to marginalize.
#include <ceres/ceres.h>

#include <deque>
#include <memory>
#include <vector>

#include "rfgo/estimator/keyframe.h"
#include "rfgo/estimator/marginalization.h"
#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/robust/robust_loss.h"
#include "window_covariance.h"

namespace rfgo::estimator::internal {

using Window = std::deque<std::unique_ptr<Keyframe>>;

/// Which constellation clock blocks of which keyframe take part in the problem.
struct ClockActivity {
  /// active[k][s]: keyframe k's clock block of constellation s is in the problem.
  std::vector<std::array<bool, gnss::kConstellationCount>> active;
  /// The reference constellation of the shared receiver clock, or -1 (independent clocks).
  int reference = -1;
};

/// A clock block is active when its chain segment (between resets) has a pseudorange of its constellation,
/// or it is the first segment and the prior holds the oldest keyframe's block. With a shared clock
/// (`reference_clock` >= 0) the reference constellation's block is active on every keyframe: it is the
/// receiver clock, which the other constellations' inter-system bias links refer to.
ClockActivity computeClockActivity(const Window& window, const MarginalizationPrior* prior, int reference_clock);

/// What every factor list of the window shares, owned by the estimator: the robust losses, the orientation
/// manifold, the marginalization's robust-weight floor and the online time-offset block with its bound and prior.
struct WindowFactorContext {
  robust::RobustLoss* pseudorange = nullptr;
  robust::RobustLoss* doppler = nullptr;
  imu::OrientationManifold* orientation_manifold = nullptr;
  /// Pseudorange factors whose relative robust weight is below this are left out of the prior.
  double pseudorange_prior_minimum_weight = 0.0;
  /// The loss of the TDCP factors (carrier_phase.enabled), and their floor for the prior.
  robust::RobustLoss* carrier_phase = nullptr;
  double carrier_phase_prior_minimum_weight = 0.0;
  /// The online IMU-GNSS time offset correction block (time_offset_factors.h), or nullptr when not estimated:
  /// then the signals' time-shifted factors are used, the block is bounded to +-time_offset_bound_s, and
  /// `time_offset_prior` (its prior, until a marginalization has taken it into the prior) is added.
  double* time_offset_s = nullptr;
  double time_offset_bound_s = 0.5;
  ceres::CostFunction* time_offset_prior = nullptr;
  /// The heading gauge (heading_gauge_manifold.h), or nullptr: set while the heading is unknown. When every
  /// keyframe of the window is at a standstill (has a zero-velocity factor), the oldest keyframe's orientation
  /// is on it in the problem, so that the unobservable yaw of the whole window is held.
  ceres::Manifold* heading_gauge = nullptr;
  /// The loss of the position-fix factors (position_fix.h); the LC fix factors of raw epochs use `pseudorange`.
  robust::RobustLoss* position_fix = nullptr;
  /// The loss of the non-holonomic factors; whether the keyframes' odometer-scale blocks are estimated
  /// (vehicle.wheel_speed.enabled).
  robust::RobustLoss* non_holonomic = nullptr;
  bool odometer_scale_estimated = false;
  /// Whether the pseudoranges' persistent errors are one error per satellite for the covariance
  /// (CovarianceOptions::persistent_satellite_errors, with the clustered covariance): then their persistent sigma
  /// goes with the residual clusters and into the prior (MarginalizationFactor::shared_errors).
  bool persistent_satellite_errors = false;
  /// Whether their multipath errors are one error per satellite over the window for the covariance
  /// (CovarianceOptions::correlated_multipath, with the clustered covariance): then their multipath sigma goes
  /// with the residual clusters.
  bool correlated_multipath = false;
  /// Whether the multipath errors also go into the prior, as Gauss-Markov errors that fade there
  /// (CovarianceOptions::multipath_correlation_time_s > 0, with correlated_multipath).
  bool multipath_in_prior = false;
  /// Whether the clusters carry their satellite's side of the vehicle (CovarianceOptions::multipath_street_sides).
  bool multipath_street_sides = false;
};

/// Adds every factor of the window (and the prior) to `problem`; with `clusters`, also the GNSS factors by
/// residual group (one per satellite and kind: pseudorange, Doppler, carrier phase), for the cluster-robust
/// covariance (window_covariance.h).
void buildProblem(const Window& window, MarginalizationPrior* prior, const ClockActivity& activity,
                  const WindowFactorContext& context, ceres::Problem* problem, ResidualClusters* clusters = nullptr);

/// Puts the oldest keyframe's orientation back on the full orientation manifold if buildProblem held its heading:
/// the covariance is computed without the gauge (the yaw stays as uncertain as its prior says).
void releaseHeadingGauge(const Window& window, const WindowFactorContext& context, ceres::Problem* problem);

/// Every parameter block of `problem`, keyframe by keyframe from the oldest (position, orientation, velocity,
/// IMU biases, clock drift, odometer scale, the clock biases in the problem), then the blocks of no keyframe (the time offset).
std::vector<double*> parameterBlocksInWindowOrder(const Window& window, const WindowFactorContext& context,
                                                  const ceres::Problem& problem);

/// The factors and blocks that marginalizing the oldest keyframe involves.
struct MarginalizationInput {
  std::vector<MarginalizationFactor> factors;
  std::vector<MarginalizationBlock> known_blocks;
  std::vector<double*> removed;
};
MarginalizationInput collectOldestKeyframe(const Window& window, const MarginalizationPrior* prior,
                                           const ClockActivity& activity, const WindowFactorContext& context);

}  // namespace rfgo::estimator::internal
