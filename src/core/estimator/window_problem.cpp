#include "window_problem.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace rfgo::estimator::internal {
namespace {

constexpr int kClockCount = gnss::kConstellationCount;

ceres::LossFunction* pseudorangeLossOf(const Keyframe& keyframe, const WindowFactorContext& context) {
  return keyframe.standstill_pseudorange_loss ? keyframe.standstill_pseudorange_loss.get() : context.pseudorange;
}

// A keyframe's state blocks (all but the clock biases) in window order, with their ambient sizes.
struct StateBlock {
  double* data;
  int size;
  bool is_orientation;  ///< on the orientation manifold
};
std::vector<StateBlock> stateBlocks(KeyframeBlocks& b, const WindowFactorContext& context) {
  std::vector<StateBlock> blocks{{b.position_enu_m, 3, false},
                                 {b.orientation_xyzw, 4, true},
                                 {b.velocity_enu_m_per_s, 3, false},
                                 {b.imu_biases, 6, false},
                                 {b.clock_drift_m_per_s, 1, false}};
  if (context.odometer_scale_estimated) blocks.push_back({b.odometer_scale, 1, false});
  return blocks;
}

// Every keyframe of the window is at a standstill: rotating the whole window about the vertical changes no factor
// but the prior (heading_gauge_manifold.h).
bool windowAtStandstill(const Window& window) {
  return std::all_of(window.begin(), window.end(),
                     [](const auto& keyframe) { return keyframe->zero_velocity_factor != nullptr; });
}

bool holdsHeading(const Window& window, const WindowFactorContext& context) {
  return context.heading_gauge && window.size() > 1 && windowAtStandstill(window);
}

bool priorHolds(const MarginalizationPrior* prior, const double* block) {
  if (!prior) return false;
  for (const MarginalizationBlock& kept : prior->prior().blocks) {
    if (kept.data == block) return true;
  }
  return false;
}

// One factor of the window with its loss and parameter blocks (the form both the problem and the
// marginalization take).
struct WindowFactor {
  ceres::CostFunction* cost = nullptr;
  ceres::LossFunction* loss = nullptr;
  std::vector<double*> blocks;
  double minimum_robust_weight = 0.0;  ///< for the marginalization (marginalization.h)
  int cluster = -1;                    ///< the residual group of a GNSS factor (clusterOf), -1 for the others
  int bias_parameter = -1;             ///< pseudoranges: the clock's index in `blocks` (ResidualCluster)
  double bias_sigma = 0.0;             ///< pseudoranges: the measurement's sigma [m]
  double persistent_sigma = 0.0;       ///< pseudoranges: its persistent part [m] (ResidualCluster)
  double multipath_sigma = 0.0;        ///< pseudoranges: its multipath part [m] (ResidualCluster)
  double street_side = 0.0;            ///< pseudoranges: sin(azimuth − heading) (ResidualCluster)
};

enum class GnssFactorKind { kPseudorange = 0, kDoppler = 1, kCarrierPhase = 2 };
// One group per satellite and kind of measurement: its errors (multipath, NLOS) are correlated over the window.
int clusterOf(const gnss::SatelliteId& satellite, GnssFactorKind kind) {
  return (static_cast<int>(satellite.constellation) * 1000 + satellite.prn) * 3 + static_cast<int>(kind);
}

gnss::SatelliteId satelliteOfCluster(int cluster) {
  const int satellite = cluster / 3;
  return {static_cast<gnss::Constellation>(satellite / 1000), satellite % 1000};
}

// The keyframe's heading [rad, clockwise from north]: its body's forward axis, in the orientation the window
// starts from (the satellites' side of the street, CovarianceOptions::multipath_street_sides).
double headingRad(const KeyframeBlocks& b) {
  const Eigen::Vector3d forward_enu =
      Eigen::Map<const Eigen::Quaterniond>(b.orientation_xyzw).normalized() * Eigen::Vector3d::UnitX();
  return std::atan2(forward_enu.x(), forward_enu.y());
}

// The factors on one keyframe alone: pseudorange and Doppler per used signal, the zero-velocity factor.
std::vector<WindowFactor> ownFactors(Keyframe& keyframe, const WindowFactorContext& context) {
  std::vector<WindowFactor> factors;
  KeyframeBlocks& b = keyframe.blocks;
  if (keyframe.position_velocity_factor) {
    factors.push_back({keyframe.position_velocity_factor.get(),
                       keyframe.from_position_fix ? context.position_fix : context.pseudorange,
                       {b.position_enu_m, b.orientation_xyzw, b.velocity_enu_m_per_s}, context.pseudorange_prior_minimum_weight});
  }
  const double heading_rad = context.multipath_street_sides ? headingRad(b) : 0.0;
  for (UsedSignal& signal : keyframe.signals) {
    if (keyframe.loosely_coupled) break;  // LC: the signals are reported, not fused
    const int pseudorange_cluster = clusterOf(signal.measurement.satellite, GnssFactorKind::kPseudorange);
    const int doppler_cluster = clusterOf(signal.measurement.satellite, GnssFactorKind::kDoppler);
    const double sigma = signal.measurement.pseudorange_sigma_m;
    const double persistent =
        context.persistent_satellite_errors ? signal.measurement.pseudorange_persistent_sigma_m : 0.0;
    const double multipath = context.correlated_multipath ? signal.measurement.pseudorange_multipath_sigma_m : 0.0;
    // sin(azimuth − heading), positive to the right; 0 without the street sides.
    const double side = context.multipath_street_sides ? std::sin(signal.measurement.azimuth_rad - heading_rad) : 0.0;
    if (context.time_offset_s && signal.shifted_pseudorange_factor) {
      factors.push_back({signal.shifted_pseudorange_factor.get(), pseudorangeLossOf(keyframe, context),
                         {b.position_enu_m, b.orientation_xyzw, &b.clock_bias_m[signal.clock_index], b.velocity_enu_m_per_s,
                          context.time_offset_s},
                         context.pseudorange_prior_minimum_weight, pseudorange_cluster, 2, sigma, persistent, multipath, side});
      if (signal.shifted_doppler_factor) {
        factors.push_back({signal.shifted_doppler_factor.get(), context.doppler,
                           {b.position_enu_m, b.orientation_xyzw, b.velocity_enu_m_per_s, b.imu_biases,
                            b.clock_drift_m_per_s, context.time_offset_s}, 0.0, doppler_cluster});
      }
      continue;
    }
    if (signal.body_origin_pseudorange_factor) {  // zero lever arm: only the blocks the factors depend on
      factors.push_back({signal.body_origin_pseudorange_factor.get(), pseudorangeLossOf(keyframe, context),
                         {b.position_enu_m, &b.clock_bias_m[signal.clock_index]}, context.pseudorange_prior_minimum_weight,
                         pseudorange_cluster, 1, sigma, persistent, multipath, side});
      if (signal.body_origin_doppler_factor) {
        factors.push_back({signal.body_origin_doppler_factor.get(), context.doppler,
                           {b.position_enu_m, b.velocity_enu_m_per_s, b.clock_drift_m_per_s}, 0.0, doppler_cluster});
      }
      continue;
    }
    factors.push_back({signal.pseudorange_factor.get(), pseudorangeLossOf(keyframe, context),
                       {b.position_enu_m, b.orientation_xyzw, &b.clock_bias_m[signal.clock_index]},
                       context.pseudorange_prior_minimum_weight, pseudorange_cluster, 2, sigma, persistent, multipath, side});
    if (signal.doppler_factor) {
      factors.push_back({signal.doppler_factor.get(), context.doppler,
                         {b.position_enu_m, b.orientation_xyzw, b.velocity_enu_m_per_s, b.imu_biases,
                          b.clock_drift_m_per_s}, 0.0, doppler_cluster});
    }
  }
  if (keyframe.zero_velocity_factor) factors.push_back({keyframe.zero_velocity_factor.get(), nullptr, {b.velocity_enu_m_per_s}});
  if (keyframe.wheel_speed_factor && context.odometer_scale_estimated) {
    factors.push_back({keyframe.wheel_speed_factor.get(), nullptr,
                       {b.orientation_xyzw, b.velocity_enu_m_per_s, b.imu_biases, b.odometer_scale}});
  }
  if (keyframe.non_holonomic_factor) {
    factors.push_back({keyframe.non_holonomic_factor.get(), context.non_holonomic,
                       {b.orientation_xyzw, b.velocity_enu_m_per_s, b.imu_biases}});
  }
  return factors;
}

// The factors that link keyframe `index` (current) to `index - 1` (previous) and whose blocks are active:
// IMU preintegration, clock random walks (bias, inter-system bias, drift), zero rotation, carrier-phase changes.
void addCarrierPhaseLinks(Keyframe& current, Keyframe& previous, const WindowFactorContext& context,
                          std::vector<WindowFactor>* factors) {
  KeyframeBlocks& p = previous.blocks;
  KeyframeBlocks& c = current.blocks;
  for (CarrierPhaseLink& link : current.carrier_phase_links) {
    double* clock_i = &p.clock_bias_m[link.clock_index];
    double* clock_j = &c.clock_bias_m[link.clock_index];
    const int cluster = clusterOf(link.factor->satellite(), GnssFactorKind::kCarrierPhase);
    if (link.body_origin_factor) {
      factors->push_back({link.body_origin_factor.get(), context.carrier_phase,
                          {p.position_enu_m, clock_i, c.position_enu_m, clock_j},
                          context.carrier_phase_prior_minimum_weight, cluster});
    } else {
      factors->push_back({link.factor.get(), context.carrier_phase,
                          {p.position_enu_m, p.orientation_xyzw, clock_i, c.position_enu_m, c.orientation_xyzw, clock_j},
                          context.carrier_phase_prior_minimum_weight, cluster});
    }
  }
}

std::vector<WindowFactor> linkFactors(Keyframe& current, Keyframe& previous, const ClockActivity& activity,
                                      std::size_t index, const WindowFactorContext& context) {
  std::vector<WindowFactor> factors;
  KeyframeBlocks& p = previous.blocks;
  KeyframeBlocks& c = current.blocks;
  if (current.imu_factor) {
    factors.push_back({current.imu_factor.get(), nullptr,
                       {p.position_enu_m, p.orientation_xyzw, p.velocity_enu_m_per_s, p.imu_biases,
                        c.position_enu_m, c.orientation_xyzw, c.velocity_enu_m_per_s, c.imu_biases}});
  }
  const auto active_in_both = [&](int s) { return activity.active[index][s] && activity.active[index - 1][s]; };
  const int r = activity.reference;
  for (int s = 0; s < kClockCount; ++s) {
    if (current.clock_reset[s] || !active_in_both(s)) continue;
    if (current.clock_bias_factors[s]) {
      factors.push_back({current.clock_bias_factors[s].get(), nullptr,
                         {&p.clock_bias_m[s], p.clock_drift_m_per_s, &c.clock_bias_m[s]}});
    }
    if (current.inter_system_bias_factors[s] && r >= 0 && r != s && active_in_both(r)) {
      factors.push_back({current.inter_system_bias_factors[s].get(), nullptr,
                         {&p.clock_bias_m[s], &p.clock_bias_m[r], &c.clock_bias_m[s], &c.clock_bias_m[r]}});
    }
  }
  if (current.clock_drift_factor) {
    factors.push_back({current.clock_drift_factor.get(), nullptr, {p.clock_drift_m_per_s, c.clock_drift_m_per_s}});
  }
  if (current.zero_rotation_factor) {
    factors.push_back({current.zero_rotation_factor.get(), nullptr, {p.orientation_xyzw, c.orientation_xyzw}});
  }
  if (current.odometer_scale_factor && context.odometer_scale_estimated) {
    factors.push_back({current.odometer_scale_factor.get(), nullptr, {p.odometer_scale, c.odometer_scale}});
  }
  addCarrierPhaseLinks(current, previous, context, &factors);
  return factors;
}

void addToProblem(const std::vector<WindowFactor>& factors, ceres::Problem* problem, ResidualClusters* clusters) {
  for (const WindowFactor& factor : factors) {
    problem->AddResidualBlock(factor.cost, factor.loss, factor.blocks);
    if (clusters && factor.cluster >= 0) {
      (*clusters)[factor.cost] = {factor.cluster,          factor.bias_parameter,  factor.bias_sigma,
                                  factor.persistent_sigma, factor.multipath_sigma, factor.street_side,
                                  satelliteOfCluster(factor.cluster)};
    }
  }
}

// The errors a pseudorange shares with other measurements in the prior: its satellite's persistent error, and
// with multipath_in_prior its multipath error (√(1 − s²) of it its satellite's own, |s| its side's, as in the
// covariance's window terms).
std::vector<SharedError> sharedErrorsOf(const WindowFactor& factor, bool multipath_in_prior) {
  std::vector<SharedError> errors;
  if (factor.bias_parameter < 0) return errors;
  if (factor.persistent_sigma > 0.0) {
    errors.push_back({SharedErrorKind::kPersistent, factor.cluster, factor.persistent_sigma});
  }
  if (multipath_in_prior && factor.multipath_sigma > 0.0) {
    const StreetSideSplit split = streetSideSplit(factor.street_side);
    errors.push_back({SharedErrorKind::kMultipath, factor.cluster, split.own * factor.multipath_sigma});
    errors.push_back({SharedErrorKind::kStreetSideMultipath, split.side, split.shared * factor.multipath_sigma});
  }
  return errors;
}

void addToMarginalization(const std::vector<WindowFactor>& factors, bool multipath_in_prior,
                          MarginalizationInput* input) {
  for (const WindowFactor& factor : factors) {
    // A pseudorange's shared errors stay in the prior (the covariance's shared-error terms see the marginalized
    // epochs too).
    std::vector<SharedError> shared = sharedErrorsOf(factor, multipath_in_prior);
    input->factors.push_back({factor.cost, factor.loss, factor.blocks, factor.minimum_robust_weight,
                              shared.empty() ? -1 : factor.bias_parameter, std::move(shared)});
  }
}

}  // namespace

ClockActivity computeClockActivity(const Window& window, const MarginalizationPrior* prior, int reference_clock) {
  ClockActivity activity;
  activity.reference = reference_clock;
  activity.active.assign(window.size(), {});
  for (int s = 0; s < kClockCount; ++s) {
    if (s == reference_clock) {
      for (auto& keyframe_activity : activity.active) keyframe_activity[s] = true;
      continue;
    }
    std::size_t segment_start = 0;
    for (std::size_t k = 0; k <= window.size(); ++k) {
      const bool segment_ends = k == window.size() || (k > 0 && window[k]->clock_reset[s]);
      if (!segment_ends) continue;
      bool observed = false;
      for (std::size_t m = segment_start; m < k; ++m) {
        observed = observed || window[m]->observes(static_cast<gnss::Constellation>(s));
      }
      if (segment_start == 0 && !window.empty()) {
        observed = observed || priorHolds(prior, &window[0]->blocks.clock_bias_m[s]);
      }
      for (std::size_t m = segment_start; m < k; ++m) activity.active[m][s] = observed;
      segment_start = k;
    }
  }
  return activity;
}

void buildProblem(const Window& window, MarginalizationPrior* prior, const ClockActivity& activity,
                  const WindowFactorContext& context, ceres::Problem* problem, ResidualClusters* clusters) {
  const bool hold_heading = holdsHeading(window, context);
  for (std::size_t k = 0; k < window.size(); ++k) {
    for (const StateBlock& block : stateBlocks(window[k]->blocks, context)) {
      if (!block.is_orientation) problem->AddParameterBlock(block.data, block.size);
      else if (k == 0 && hold_heading) problem->AddParameterBlock(block.data, block.size, context.heading_gauge);
      else problem->AddParameterBlock(block.data, block.size, context.orientation_manifold);
    }
  }
  if (prior && !prior->prior().empty()) {
    std::vector<double*> blocks;
    for (const MarginalizationBlock& block : prior->prior().blocks) blocks.push_back(block.data);
    problem->AddResidualBlock(prior, nullptr, blocks);
  }
  for (std::size_t k = 0; k < window.size(); ++k) {
    addToProblem(ownFactors(*window[k], context), problem, clusters);
    if (k > 0) addToProblem(linkFactors(*window[k], *window[k - 1], activity, k, context), problem, clusters);
  }
  if (context.time_offset_s) {
    if (context.time_offset_prior) problem->AddResidualBlock(context.time_offset_prior, nullptr, context.time_offset_s);
    if (problem->HasParameterBlock(context.time_offset_s)) {
      problem->SetParameterLowerBound(context.time_offset_s, 0, -context.time_offset_bound_s);
      problem->SetParameterUpperBound(context.time_offset_s, 0, context.time_offset_bound_s);
    }
  }
}

void releaseHeadingGauge(const Window& window, const WindowFactorContext& context, ceres::Problem* problem) {
  if (!holdsHeading(window, context)) return;
  problem->SetManifold(window.front()->blocks.orientation_xyzw, context.orientation_manifold);
}

std::vector<double*> parameterBlocksInWindowOrder(const Window& window, const WindowFactorContext& context,
                                                  const ceres::Problem& problem) {
  std::vector<double*> ordered;
  ordered.reserve(static_cast<std::size_t>(problem.NumParameterBlocks()));
  for (const auto& keyframe : window) {
    for (const StateBlock& block : stateBlocks(keyframe->blocks, context)) {
      if (problem.HasParameterBlock(block.data)) ordered.push_back(block.data);
    }
    for (double& clock : keyframe->blocks.clock_bias_m) {
      if (problem.HasParameterBlock(&clock)) ordered.push_back(&clock);
    }
  }
  std::vector<double*> all;
  problem.GetParameterBlocks(&all);
  for (double* block : all) {
    if (std::find(ordered.begin(), ordered.end(), block) == ordered.end()) ordered.push_back(block);
  }
  return ordered;
}

MarginalizationInput collectOldestKeyframe(const Window& window, const MarginalizationPrior* prior,
                                           const ClockActivity& activity, const WindowFactorContext& context) {
  MarginalizationInput input;
  Keyframe& oldest = *window[0];
  Keyframe& next = *window[1];
  auto add_keyframe_blocks = [&](Keyframe& keyframe, std::size_t index, bool removed) {
    auto add = [&](double* data, int size, const ceres::Manifold* manifold) {
      input.known_blocks.push_back({data, size, manifold});
      if (removed) input.removed.push_back(data);
    };
    for (const StateBlock& block : stateBlocks(keyframe.blocks, context)) {
      add(block.data, block.size, block.is_orientation ? context.orientation_manifold : nullptr);
    }
    for (int s = 0; s < kClockCount; ++s) {
      if (activity.active[index][s]) add(&keyframe.blocks.clock_bias_m[s], 1, nullptr);
    }
  };
  add_keyframe_blocks(oldest, 0, true);
  add_keyframe_blocks(next, 1, false);
  if (context.time_offset_s) {
    input.known_blocks.push_back({context.time_offset_s, 1, nullptr});  // kept: it stays in the window
    if (context.time_offset_prior) input.factors.push_back({context.time_offset_prior, nullptr, {context.time_offset_s}});
  }

  if (prior && !prior->prior().empty()) {
    MarginalizationFactor factor{prior, nullptr, {}};
    for (const MarginalizationBlock& block : prior->prior().blocks) factor.parameter_blocks.push_back(block.data);
    input.factors.push_back(factor);
  }
  // Pseudorange factors are linearized with their robust weight at the final estimate and left out below
  // context.pseudorange_prior_minimum_weight (outliers).
  addToMarginalization(ownFactors(oldest, context), context.multipath_in_prior, &input);
  addToMarginalization(linkFactors(next, oldest, activity, 1, context), context.multipath_in_prior, &input);
  return input;
}

}  // namespace rfgo::estimator::internal
