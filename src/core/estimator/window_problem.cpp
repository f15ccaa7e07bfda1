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
  for (int s = 0; s < kClockCount; ++s) {
    if (!keyframe.clock_bias_factors[s] || keyframe.clock_reset[s]) continue;
    if (!activity.active[index][s] || !activity.active[index - 1][s]) continue;
    problem->AddResidualBlock(keyframe.clock_bias_factors[s].get(), nullptr,
                              {&previous.blocks.clock_bias_m[s], previous.blocks.clock_drift_m_per_s,
                               &current.blocks.clock_bias_m[s]});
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

ClockActivity computeClockActivity(const Window& window, const MarginalizationPrior* prior) {
  ClockActivity activity;
  activity.active.assign(window.size(), {});
  for (int s = 0; s < kClockCount; ++s) {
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
    for (std::size_t m = 0; m < keyframe.measurements.size(); ++m) {
      const int s = static_cast<int>(keyframe.measurements[m].satellite.constellation);
      problem->AddResidualBlock(keyframe.pseudorange_factors[m].get(), pseudorangeLossOf(keyframe, losses),
                                {keyframe.blocks.position_enu_m, keyframe.blocks.orientation_xyzw,
                                 &keyframe.blocks.clock_bias_m[s]});
      if (keyframe.doppler_factors[m]) {
        problem->AddResidualBlock(keyframe.doppler_factors[m].get(), losses.doppler,
                                  {keyframe.blocks.position_enu_m, keyframe.blocks.velocity_enu_m_per_s,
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
  for (std::size_t m = 0; m < oldest.measurements.size(); ++m) {
    const int s = static_cast<int>(oldest.measurements[m].satellite.constellation);
    input.factors.push_back({oldest.pseudorange_factors[m].get(), pseudorangeLossOf(oldest, losses),
                             {oldest.blocks.position_enu_m, oldest.blocks.orientation_xyzw,
                              &oldest.blocks.clock_bias_m[s]}});
    if (oldest.doppler_factors[m]) {
      input.factors.push_back({oldest.doppler_factors[m].get(), losses.doppler,
                               {oldest.blocks.position_enu_m, oldest.blocks.velocity_enu_m_per_s,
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
  for (int s = 0; s < kClockCount; ++s) {
    if (!next.clock_bias_factors[s] || next.clock_reset[s] || !activity.active[0][s] || !activity.active[1][s]) {
      continue;
    }
    input.factors.push_back({next.clock_bias_factors[s].get(), nullptr,
                             {&oldest.blocks.clock_bias_m[s], oldest.blocks.clock_drift_m_per_s,
                              &next.blocks.clock_bias_m[s]}});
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
