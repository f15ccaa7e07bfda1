#include "window_problem.h"

#include <algorithm>

namespace rfgo::estimator::internal {
namespace {

constexpr int kClockCount = gnss::kConstellationCount;

ceres::LossFunction* pseudorangeLossOf(const Keyframe& keyframe, const SharedLosses& losses) {
  return keyframe.standstill_pseudorange_loss ? keyframe.standstill_pseudorange_loss.get() : losses.pseudorange;
}

bool priorHolds(const MarginalizationPrior* prior, const double* block) {
  if (!prior) return false;
  for (const MarginalizationBlock& kept : prior->prior().blocks) {
    if (kept.data == block) return true;
  }
  return false;
}

struct ClockLink {
  ceres::CostFunction* factor = nullptr;
  std::vector<double*> blocks;
};

// The clock random-walk factors between keyframes index-1 (previous) and index (current) whose blocks are active.
std::vector<ClockLink> clockLinks(Keyframe& current, Keyframe& previous, const ClockActivity& activity,
                                  std::size_t index) {
  std::vector<ClockLink> links;
  const auto active_in_both = [&](int s) { return activity.active[index][s] && activity.active[index - 1][s]; };
  for (int s = 0; s < kClockCount; ++s) {
    if (current.clock_reset[s] || !active_in_both(s)) continue;
    if (current.clock_bias_factors[s]) {
      links.push_back({current.clock_bias_factors[s].get(),
                       {&previous.blocks.clock_bias_m[s], previous.blocks.clock_drift_m_per_s,
                        &current.blocks.clock_bias_m[s]}});
    }
    const int r = activity.reference;
    if (current.inter_system_bias_factors[s] && r >= 0 && r != s && active_in_both(r)) {
      links.push_back({current.inter_system_bias_factors[s].get(),
                       {&previous.blocks.clock_bias_m[s], &previous.blocks.clock_bias_m[r],
                        &current.blocks.clock_bias_m[s], &current.blocks.clock_bias_m[r]}});
    }
  }
  return links;
}

void addImuAndClockLinks(Keyframe& current, Keyframe& previous, const ClockActivity& activity, std::size_t index,
                         ceres::Problem* problem) {
  const Keyframe& keyframe = current;
  if (keyframe.imu_factor) {
    problem->AddResidualBlock(keyframe.imu_factor.get(), nullptr,
                              {previous.blocks.position_enu_m, previous.blocks.orientation_xyzw,
                               previous.blocks.velocity_enu_m_per_s, previous.blocks.imu_biases,
                               current.blocks.position_enu_m, current.blocks.orientation_xyzw,
                               current.blocks.velocity_enu_m_per_s, current.blocks.imu_biases});
  }
  for (const ClockLink& link : clockLinks(current, previous, activity, index)) {
    problem->AddResidualBlock(link.factor, nullptr, link.blocks);
  }
  if (keyframe.clock_drift_factor) {
    problem->AddResidualBlock(keyframe.clock_drift_factor.get(), nullptr,
                              {previous.blocks.clock_drift_m_per_s, current.blocks.clock_drift_m_per_s});
  }
  if (keyframe.zero_rotation_factor) {
    problem->AddResidualBlock(keyframe.zero_rotation_factor.get(), nullptr,
                              {previous.blocks.orientation_xyzw, current.blocks.orientation_xyzw});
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
                  const SharedLosses& losses, ceres::Problem* problem) {
  for (const auto& keyframe_pointer : window) {
    Keyframe& keyframe = *keyframe_pointer;
    problem->AddParameterBlock(keyframe.blocks.position_enu_m, 3);
    problem->AddParameterBlock(keyframe.blocks.orientation_xyzw, 4,
                               losses.orientation_manifold);
    problem->AddParameterBlock(keyframe.blocks.velocity_enu_m_per_s, 3);
    problem->AddParameterBlock(keyframe.blocks.imu_biases, 6);
    problem->AddParameterBlock(keyframe.blocks.clock_drift_m_per_s, 1);
  }
  if (prior && !prior->prior().empty()) {
    std::vector<double*> blocks;
    for (const MarginalizationBlock& block : prior->prior().blocks) blocks.push_back(block.data);
    problem->AddResidualBlock(prior, nullptr, blocks);
  }
  for (std::size_t k = 0; k < window.size(); ++k) {
    Keyframe& keyframe = *window[k];
    for (UsedSignal& signal : keyframe.signals) {
      problem->AddResidualBlock(signal.pseudorange_factor.get(), pseudorangeLossOf(keyframe, losses),
                                {keyframe.blocks.position_enu_m, keyframe.blocks.orientation_xyzw,
                                 &keyframe.blocks.clock_bias_m[signal.clock_index]});
      if (signal.doppler_factor) {
        problem->AddResidualBlock(signal.doppler_factor.get(), losses.doppler,
                                  {keyframe.blocks.position_enu_m, keyframe.blocks.orientation_xyzw,
                                   keyframe.blocks.velocity_enu_m_per_s, keyframe.blocks.imu_biases,
                                   keyframe.blocks.clock_drift_m_per_s});
      }
    }
    if (keyframe.zero_velocity_factor) {
      problem->AddResidualBlock(keyframe.zero_velocity_factor.get(), nullptr, {keyframe.blocks.velocity_enu_m_per_s});
    }
    if (k > 0) addImuAndClockLinks(keyframe, *window[k - 1], activity, k, problem);
  }
}

MarginalizationInput collectOldestKeyframe(const Window& window, const MarginalizationPrior* prior,
                                           const ClockActivity& activity, const SharedLosses& losses) {
  MarginalizationInput input;
  Keyframe& oldest = *window[0];
  Keyframe& next = *window[1];
  auto add_keyframe_blocks = [&](Keyframe& keyframe, std::size_t index, bool removed) {
    auto add = [&](double* data, int size, const ceres::Manifold* manifold) {
      input.known_blocks.push_back({data, size, manifold});
      if (removed) input.removed.push_back(data);
    };
    add(keyframe.blocks.position_enu_m, 3, nullptr);
    add(keyframe.blocks.orientation_xyzw, 4, losses.orientation_manifold);
    add(keyframe.blocks.velocity_enu_m_per_s, 3, nullptr);
    add(keyframe.blocks.imu_biases, 6, nullptr);
    add(keyframe.blocks.clock_drift_m_per_s, 1, nullptr);
    for (int s = 0; s < kClockCount; ++s) {
      if (activity.active[index][s]) add(&keyframe.blocks.clock_bias_m[s], 1, nullptr);
    }
  };
  add_keyframe_blocks(oldest, 0, true);
  add_keyframe_blocks(next, 1, false);

  if (prior && !prior->prior().empty()) {
    MarginalizationFactor factor{prior, nullptr, {}};
    for (const MarginalizationBlock& block : prior->prior().blocks) factor.parameter_blocks.push_back(block.data);
    input.factors.push_back(factor);
  }
  for (UsedSignal& signal : oldest.signals) {
    // Linearized with its robust weight at the final estimate; left out below the floor (an outlier).
    input.factors.push_back({signal.pseudorange_factor.get(), pseudorangeLossOf(oldest, losses),
                             {oldest.blocks.position_enu_m, oldest.blocks.orientation_xyzw,
                              &oldest.blocks.clock_bias_m[signal.clock_index]},
                             losses.pseudorange_prior_minimum_weight});
    if (signal.doppler_factor) {
      input.factors.push_back({signal.doppler_factor.get(), losses.doppler,
                               {oldest.blocks.position_enu_m, oldest.blocks.orientation_xyzw,
                                oldest.blocks.velocity_enu_m_per_s, oldest.blocks.imu_biases,
                                oldest.blocks.clock_drift_m_per_s}});
    }
  }
  if (next.imu_factor) {
    input.factors.push_back({next.imu_factor.get(), nullptr,
                             {oldest.blocks.position_enu_m, oldest.blocks.orientation_xyzw,
                              oldest.blocks.velocity_enu_m_per_s, oldest.blocks.imu_biases,
                              next.blocks.position_enu_m, next.blocks.orientation_xyzw,
                              next.blocks.velocity_enu_m_per_s, next.blocks.imu_biases}});
  }
  for (const ClockLink& link : clockLinks(next, oldest, activity, 1)) {
    input.factors.push_back({link.factor, nullptr, link.blocks});
  }
  if (next.clock_drift_factor) {
    input.factors.push_back({next.clock_drift_factor.get(), nullptr,
                             {oldest.blocks.clock_drift_m_per_s, next.blocks.clock_drift_m_per_s}});
  }
  if (oldest.zero_velocity_factor) {
    input.factors.push_back({oldest.zero_velocity_factor.get(), nullptr, {oldest.blocks.velocity_enu_m_per_s}});
  }
  if (next.zero_rotation_factor) {
    input.factors.push_back({next.zero_rotation_factor.get(), nullptr,
                             {oldest.blocks.orientation_xyzw, next.blocks.orientation_xyzw}});
  }
  return input;
}

}  // namespace rfgo::estimator::internal
