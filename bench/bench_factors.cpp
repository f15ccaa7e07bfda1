// Timing of one evaluation (residual + every Jacobian) of each estimator factor, of the marginalization
// prior, and of one marginalization (10 satellites' pseudorange + Doppler factors and the clock links of
// one keyframe removed onto the next). The IMU factor is in bench_imu_preintegration.
// Run: .build/bench/bench_factors --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <ceres/loss_function.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/body_origin_antenna_factors.h"
#include "rfgo/estimator/clock_factors.h"
#include "rfgo/estimator/doppler_factor.h"
#include "rfgo/estimator/marginalization.h"
#include "rfgo/estimator/pseudorange_factor.h"
#include "rfgo/estimator/zero_velocity_factor.h"
#include "rfgo/imu/orientation_manifold.h"

namespace {

using namespace rfgo;
using namespace rfgo::estimator;

const geodesy::LocalEnuFrame& frame() {
  static const geodesy::LocalEnuFrame kFrame(geodesy::Geodetic{geodesy::degToRad(22.3), geodesy::degToRad(114.17), 10.0});
  return kFrame;
}

/// A satellite 20200 km up, `index` spreading the lines of sight; range and rate consistent with a receiver
/// at the origin, plus a few metres.
GnssMeasurement measurement(int index) {
  GnssMeasurement m;
  const double azimuth = 0.7 * index, elevation = 0.3 + 0.1 * (index % 8);
  const Eigen::Vector3d line_enu(std::sin(azimuth) * std::cos(elevation), std::cos(azimuth) * std::cos(elevation),
                                 std::sin(elevation));
  m.satellite_position_ecef_m = frame().enuToEcef(2.02e7 * line_enu);
  m.satellite_velocity_ecef_m_per_s = frame().rotateEnuToEcef(Eigen::Vector3d(3000.0, -1000.0 * (index % 3), 500.0));
  m.corrected_pseudorange_m = 2.02e7 + 3.0 + index;
  m.corrected_range_rate_m_per_s = -200.0 + 10.0 * index;
  m.elevation_rad = elevation;
  m.azimuth_rad = azimuth;
  return m;
}

/// Evaluates `factor` at `parameters` with every Jacobian, once per iteration.
void evaluateWithJacobians(benchmark::State& state, const ceres::CostFunction& factor,
                           const std::vector<double*>& parameters) {
  std::vector<std::vector<double>> jacobian_storage;
  std::vector<double*> jacobians;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    jacobian_storage.emplace_back(factor.num_residuals() * factor.parameter_block_sizes()[i]);
    jacobians.push_back(jacobian_storage.back().data());
  }
  std::vector<double> residuals(factor.num_residuals());
  for (auto _ : state) {
    factor.Evaluate(parameters.data(), residuals.data(), jacobians.data());
    benchmark::DoNotOptimize(residuals.data());
    benchmark::DoNotOptimize(jacobians.data());
  }
}

struct KeyframeBlocks {
  std::array<double, 3> position{1.0, 2.0, 0.5};
  std::array<double, 4> orientation{0.0, 0.0, std::sin(0.2), std::cos(0.2)};  // x y z w
  std::array<double, 3> velocity{5.0, 1.0, 0.0};
  std::array<double, 6> biases{0.01, -0.02, 0.03, 1e-4, -2e-4, 3e-4};
  std::array<double, 1> clock_bias{3.0};
  std::array<double, 1> clock_drift{0.1};
};

void BM_PseudorangeFactor(benchmark::State& state) {
  KeyframeBlocks k;
  const PseudorangeFactor factor(measurement(3), frame(), Eigen::Vector3d(0.2, 0.0, 1.0));
  evaluateWithJacobians(state, factor, {k.position.data(), k.orientation.data(), k.clock_bias.data()});
}
BENCHMARK(BM_PseudorangeFactor);

void BM_DopplerFactor(benchmark::State& state) {
  KeyframeBlocks k;
  const DopplerFactor factor(measurement(3), frame(), Eigen::Vector3d(0.2, 0.0, 1.0), Eigen::Vector3d(0.0, 0.0, 0.3));
  evaluateWithJacobians(state, factor, {k.position.data(), k.orientation.data(), k.velocity.data(), k.biases.data(),
                                        k.clock_drift.data()});
}
BENCHMARK(BM_DopplerFactor);

// Without a lever arm (body_origin_antenna_factors.h): the same models on fewer blocks.
void BM_BodyOriginPseudorangeFactor(benchmark::State& state) {
  KeyframeBlocks k;
  const PseudorangeFactor full(measurement(3), frame(), Eigen::Vector3d::Zero());
  const BodyOriginPseudorangeFactor factor(&full);
  evaluateWithJacobians(state, factor, {k.position.data(), k.clock_bias.data()});
}
BENCHMARK(BM_BodyOriginPseudorangeFactor);

void BM_BodyOriginDopplerFactor(benchmark::State& state) {
  KeyframeBlocks k;
  const DopplerFactor full(measurement(3), frame(), Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 0.3));
  const BodyOriginDopplerFactor factor(&full);
  evaluateWithJacobians(state, factor, {k.position.data(), k.velocity.data(), k.clock_drift.data()});
}
BENCHMARK(BM_BodyOriginDopplerFactor);

void BM_ClockBiasRandomWalkFactor(benchmark::State& state) {
  KeyframeBlocks i, j;
  const ClockBiasRandomWalkFactor factor(1.0, ClockModelOptions{});
  evaluateWithJacobians(state, factor, {i.clock_bias.data(), i.clock_drift.data(), j.clock_bias.data()});
}
BENCHMARK(BM_ClockBiasRandomWalkFactor);

void BM_ClockDriftRandomWalkFactor(benchmark::State& state) {
  KeyframeBlocks i, j;
  const ClockDriftRandomWalkFactor factor(1.0, ClockModelOptions{});
  evaluateWithJacobians(state, factor, {i.clock_drift.data(), j.clock_drift.data()});
}
BENCHMARK(BM_ClockDriftRandomWalkFactor);

void BM_ZeroVelocityFactor(benchmark::State& state) {
  KeyframeBlocks k;
  const ZeroVelocityFactor factor(0.01);
  evaluateWithJacobians(state, factor, {k.velocity.data()});
}
BENCHMARK(BM_ZeroVelocityFactor);

void BM_ZeroRotationFactor(benchmark::State& state) {
  KeyframeBlocks i, j;
  const ZeroRotationFactor factor(0.001);
  evaluateWithJacobians(state, factor, {i.orientation.data(), j.orientation.data()});
}
BENCHMARK(BM_ZeroRotationFactor);

/// The factors of one keyframe (10 satellites, Cauchy-robust pseudoranges) and its clock links to the next.
struct MarginalizationProblem {
  KeyframeBlocks removed, kept;
  imu::OrientationManifold manifold;
  ceres::CauchyLoss loss{1.0};
  std::vector<std::unique_ptr<ceres::CostFunction>> owned;
  std::vector<MarginalizationFactor> factors;
  std::vector<MarginalizationBlock> blocks;

  MarginalizationProblem() {
    for (KeyframeBlocks* k : {&removed, &kept}) {
      blocks.push_back({k->position.data(), 3, nullptr});
      blocks.push_back({k->orientation.data(), 4, &manifold});
      blocks.push_back({k->velocity.data(), 3, nullptr});
      blocks.push_back({k->biases.data(), 6, nullptr});
      blocks.push_back({k->clock_bias.data(), 1, nullptr});
      blocks.push_back({k->clock_drift.data(), 1, nullptr});
    }
    for (int s = 0; s < 10; ++s) {
      owned.push_back(std::make_unique<PseudorangeFactor>(measurement(s), frame(), Eigen::Vector3d::Zero()));
      factors.push_back({owned.back().get(), &loss,
                         {removed.position.data(), removed.orientation.data(), removed.clock_bias.data()}, 0.0});
      owned.push_back(std::make_unique<DopplerFactor>(measurement(s), frame()));
      factors.push_back({owned.back().get(), nullptr,
                         {removed.position.data(), removed.orientation.data(), removed.velocity.data(),
                          removed.biases.data(), removed.clock_drift.data()}, 0.0});
    }
    owned.push_back(std::make_unique<ClockBiasRandomWalkFactor>(1.0, ClockModelOptions{}));
    factors.push_back({owned.back().get(), nullptr,
                       {removed.clock_bias.data(), removed.clock_drift.data(), kept.clock_bias.data()}, 0.0});
    owned.push_back(std::make_unique<ClockDriftRandomWalkFactor>(1.0, ClockModelOptions{}));
    factors.push_back({owned.back().get(), nullptr, {removed.clock_drift.data(), kept.clock_drift.data()}, 0.0});
    owned.push_back(std::make_unique<ZeroRotationFactor>(0.01));
    factors.push_back({owned.back().get(), nullptr, {removed.orientation.data(), kept.orientation.data()}, 0.0});
  }
  std::vector<double*> removedBlocks() {
    return {removed.position.data(), removed.orientation.data(), removed.velocity.data(), removed.biases.data(),
            removed.clock_bias.data(), removed.clock_drift.data()};
  }
};

void BM_Marginalize(benchmark::State& state) {
  MarginalizationProblem problem;
  for (auto _ : state) {
    LinearizedPrior prior = marginalize(problem.factors, problem.blocks, problem.removedBlocks());
    benchmark::DoNotOptimize(prior.jacobian.data());
  }
}
BENCHMARK(BM_Marginalize);

void BM_MarginalizationPriorFactor(benchmark::State& state) {
  MarginalizationProblem problem;
  const MarginalizationPrior prior(marginalize(problem.factors, problem.blocks, problem.removedBlocks()));
  std::vector<double*> parameters;
  for (const MarginalizationBlock& block : prior.prior().blocks) parameters.push_back(block.data);
  if (parameters.empty()) {
    state.SkipWithError("the marginalization kept no block");
    return;
  }
  evaluateWithJacobians(state, prior, parameters);
}
BENCHMARK(BM_MarginalizationPriorFactor);

}  // namespace

BENCHMARK_MAIN();
