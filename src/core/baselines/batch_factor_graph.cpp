#include "rfgo/baselines/batch_factor_graph.h"

#include <ceres/ceres.h>
#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <memory>
#include <sstream>

#include "rfgo/estimator/clock_factors.h"
#include "rfgo/estimator/doppler_factor.h"
#include "rfgo/estimator/imu_prediction.h"
#include "rfgo/estimator/keyframe.h"
#include "rfgo/estimator/marginalization.h"
#include "rfgo/estimator/measurement_gate.h"
#include "rfgo/estimator/pseudorange_factor.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/measurement_model.h"
#include "rfgo/gnss/observation_model.h"
#include "rfgo/imu/imu_buffer.h"
#include "rfgo/imu/imu_factor.h"
#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/imu/preintegration.h"
#include "rfgo/robust/robust_loss.h"

namespace rfgo::baselines {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct Node {
  gnss::GnssTime time;
  const gnss::ObservationEpoch* epoch = nullptr;
  const estimator::EpochSolution* initial = nullptr;  ///< the initial run's state at the node
  estimator::KeyframeBlocks blocks;
  std::vector<std::unique_ptr<estimator::PseudorangeFactor>> pseudoranges;
  std::vector<int> pseudorange_clock;
  std::vector<std::unique_ptr<estimator::DopplerFactor>> dopplers;
  std::array<bool, gnss::kConstellationCount> observes{};
  std::shared_ptr<imu::Preintegration> preintegration;  ///< from the previous node (null: segment start)
  std::unique_ptr<imu::ImuFactor> imu_factor;
  std::unique_ptr<estimator::MarginalizationPrior> prior;  ///< segment start
  int satellites_received = 0;
};

/// What every step of the batch shares.
struct BatchContext {
  const estimator::EstimatorOptions& options;
  gnss::EphemerisStore store;
  imu::ImuBuffer body_samples;
  std::optional<geodesy::LocalEnuFrame> frame;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  robust::RobustLoss pseudorange_loss, doppler_loss;
  imu::OrientationManifold manifold;
  std::vector<std::unique_ptr<Node>> nodes;
};

std::unique_ptr<estimator::MarginalizationPrior> segmentPrior(Node* node, const estimator::EpochSolution& solution,
                                                              const estimator::InitializationOptions& init,
                                                              const imu::OrientationManifold* manifold) {
  estimator::LinearizedPrior prior;
  std::vector<double> inverse_sigmas;
  auto add = [&](double* data, int ambient, const ceres::Manifold* block_manifold, int tangent, double sigma) {
    prior.blocks.push_back({data, ambient, block_manifold});
    prior.linearization_points.emplace_back(data, data + ambient);
    for (int i = 0; i < tangent; ++i) inverse_sigmas.push_back(1.0 / sigma);
  };
  const double position_sigma = std::max(init.position_std_floor_m, solution.position_std_enu_m.head<2>().maxCoeff());
  add(node->blocks.position_enu_m, 3, nullptr, 3, std::isfinite(position_sigma) ? position_sigma : init.position_std_floor_m);
  add(node->blocks.orientation_xyzw, 4, manifold, 3, std::max(init.roll_pitch_std_rad, init.yaw_std_floor_rad));
  add(node->blocks.velocity_enu_m_per_s, 3, nullptr, 3, init.velocity_std_m_per_s);
  prior.blocks.push_back({node->blocks.imu_biases, 6, nullptr});
  prior.linearization_points.emplace_back(node->blocks.imu_biases, node->blocks.imu_biases + 6);
  for (int i = 0; i < 3; ++i) inverse_sigmas.push_back(1.0 / init.accelerometer_bias_std_m_per_s2);
  for (int i = 0; i < 3; ++i) inverse_sigmas.push_back(1.0 / init.gyro_bias_std_rad_per_s);
  add(node->blocks.clock_drift_m_per_s, 1, nullptr, 1, init.clock_drift_std_m_per_s);
  const int size = static_cast<int>(inverse_sigmas.size());
  prior.jacobian = Eigen::Map<Eigen::VectorXd>(inverse_sigmas.data(), size).asDiagonal();
  prior.residual = Eigen::VectorXd::Zero(size);
  return std::make_unique<estimator::MarginalizationPrior>(std::move(prior));
}


// The initial run's fused states by epoch time [ms].
std::map<long long, const estimator::EpochSolution*> fusedStates(const std::vector<estimator::EpochSolution>& initial) {
  std::map<long long, const estimator::EpochSolution*> fused;
  for (const estimator::EpochSolution& solution : initial) {
    const bool tracked = solution.state == estimator::EstimatorState::kRunning || solution.state == estimator::EstimatorState::kDegraded;
    if (solution.valid && !solution.gnss_only && tracked) fused[std::llround(solution.time.gpsSeconds() * 1e3)] = &solution;
  }
  return fused;
}

// One node per epoch the initial run fused, at its state.
void createNodes(const std::vector<gnss::ObservationEpoch>& epochs,
                 const std::map<long long, const estimator::EpochSolution*>& fused, BatchContext* batch) {
  for (const gnss::ObservationEpoch& epoch : epochs) {
    const auto found = fused.find(std::llround(epoch.time.gpsSeconds() * 1e3));
    if (found == fused.end()) continue;
    const estimator::EpochSolution& solution = *found->second;
    auto node = std::make_unique<Node>();
    node->time = epoch.time;
    node->epoch = &epoch;
    node->initial = &solution;
    node->satellites_received = static_cast<int>(epoch.satellites.size());
    Eigen::Map<Eigen::Vector3d>(node->blocks.position_enu_m) = solution.position_enu_m;
    Eigen::Map<Eigen::Quaterniond>(node->blocks.orientation_xyzw) = solution.orientation_body_to_enu;
    Eigen::Map<Eigen::Vector3d>(node->blocks.velocity_enu_m_per_s) = solution.velocity_enu_m_per_s;
    Eigen::Map<Eigen::Vector3d>(node->blocks.imu_biases) = solution.accelerometer_bias_m_per_s2;
    Eigen::Map<Eigen::Vector3d>(node->blocks.imu_biases + 3) = solution.gyro_bias_rad_per_s;
    node->blocks.clock_drift_m_per_s[0] = solution.receiver_clock_drift_m_per_s;
    for (int s = 0; s < gnss::kConstellationCount; ++s) {
      node->blocks.clock_bias_m[s] = std::isfinite(solution.receiver_clock_bias_m[s]) ? solution.receiver_clock_bias_m[s] : 0.0;
    }
    batch->nodes.push_back(std::move(node));
  }
}

// The IMU link from node k-1 to node k where the IMU bridges the interval; the samples around node k.
std::vector<imu::ImuSample> linkToPrevious(std::size_t k, BatchContext* batch, BatchResult* result) {
  Node& node = *batch->nodes[k];
  const estimator::HealthOptions& health = batch->options.health;
  const double t = node.time.gpsSeconds();
  if (k == 0) return batch->body_samples.between(t - 0.05, t);
  const double start_s = batch->nodes[k - 1]->time.gpsSeconds();
  std::vector<imu::ImuSample> samples = batch->body_samples.between(start_s, t);
  const bool bridged = imu::samplesBridgeInterval(samples, start_s, t, health.maximum_imu_gap_s, health.maximum_imu_gap_s) &&
                       t - start_s <= health.maximum_outage_s;
  if (bridged) {
    node.preintegration = imu::preintegrateBuffer(samples, start_s, t, batch->options.preintegration, batch->options.imu_noise,
                                                  imu::ImuBias::fromBlock(batch->nodes[k - 1]->blocks.imu_biases));
    node.imu_factor = std::make_unique<imu::ImuFactor>(node.preintegration, batch->gravity);
    ++result->imu_links;
  }
  return samples;
}

// The node's pseudorange and Doppler factors: the shared gate at the initial state (a clock the initial run
// did not estimate is warm-started; no jump detection: the initial clocks are estimates, not predictions).
void attachMeasurements(Node* node, const std::vector<imu::ImuSample>& samples, BatchContext* batch, BatchResult* result) {
  const estimator::EstimatorOptions& options = batch->options;
  const Eigen::Vector3d antenna_enu = Eigen::Map<const Eigen::Vector3d>(node->blocks.position_enu_m) +
                                      Eigen::Map<const Eigen::Quaterniond>(node->blocks.orientation_xyzw) * options.antenna_lever_arm_body_m;
  const Eigen::Vector3d antenna_ecef = batch->frame->enuToEcef(antenna_enu);
  std::vector<gnss::PreparedMeasurement> prepared = gnss::computeSatellites(*node->epoch, batch->store, options.spp.measurement);
  gnss::applyReceiverGeometry(antenna_ecef, node->time, batch->store.ionosphere(), options.spp.measurement, &prepared);
  estimator::ClockContinuity continuity;
  for (int s = 0; s < gnss::kConstellationCount; ++s) continuity.continued[s] = std::isfinite(node->initial->receiver_clock_bias_m[s]);
  estimator::MeasurementGateOptions gate = estimator::measurementGateOptions(options);
  gate.detect_clock_jumps = false;
  std::vector<estimator::SatelliteResidualReport> reports;
  const estimator::MeasurementGateResult gated =
      estimator::gateMeasurements(prepared, antenna_ecef, continuity, gate, &node->blocks.clock_bias_m, &reports);
  const Eigen::Vector3d rate = imu::angularRateAt(samples, node->time.gpsSeconds());
  for (const estimator::GatedMeasurement& accepted : gated.accepted) {
    const estimator::GnssMeasurement& measurement = accepted.measurement;
    node->pseudoranges.push_back(
        std::make_unique<estimator::PseudorangeFactor>(measurement, *batch->frame, options.antenna_lever_arm_body_m));
    node->pseudorange_clock.push_back(accepted.clock_index);
    node->observes[accepted.clock_index] = true;
    if (measurement.hasRangeRate()) {
      node->dopplers.push_back(
          std::make_unique<estimator::DopplerFactor>(measurement, *batch->frame, options.antenna_lever_arm_body_m, rate));
    }
  }
  result->pseudoranges += node->pseudoranges.size();
  result->dopplers += node->dopplers.size();
}

// The factors of all nodes; the clock random walks are made anew (their links depend on the current clocks).
class BatchProblemBuilder {
 public:
  explicit BatchProblemBuilder(BatchContext* batch) : batch_(batch) {}
  void build(ceres::Problem* problem) {
    clock_factors_.clear();
    drift_factors_.clear();
    for (std::size_t k = 0; k < batch_->nodes.size(); ++k) addNode(k, problem);
  }

 private:
  void addNode(std::size_t k, ceres::Problem* problem);
  void addLink(std::size_t k, ceres::Problem* problem);

  BatchContext* batch_;
  std::vector<std::unique_ptr<estimator::ClockBiasRandomWalkFactor>> clock_factors_;
  std::vector<std::unique_ptr<estimator::ClockDriftRandomWalkFactor>> drift_factors_;
};

void BatchProblemBuilder::addNode(std::size_t k, ceres::Problem* problem) {
  Node& node = *batch_->nodes[k];
  estimator::KeyframeBlocks& b = node.blocks;
  problem->AddParameterBlock(b.position_enu_m, 3);
  problem->AddParameterBlock(b.orientation_xyzw, 4, &batch_->manifold);
  problem->AddParameterBlock(b.velocity_enu_m_per_s, 3);
  problem->AddParameterBlock(b.imu_biases, 6);
  problem->AddParameterBlock(b.clock_drift_m_per_s, 1);
  if (node.prior) {
    std::vector<double*> blocks;
    for (const estimator::MarginalizationBlock& block : node.prior->prior().blocks) blocks.push_back(block.data);
    problem->AddResidualBlock(node.prior.get(), nullptr, blocks);
  }
  for (std::size_t i = 0; i < node.pseudoranges.size(); ++i) {
    problem->AddResidualBlock(node.pseudoranges[i].get(), &batch_->pseudorange_loss, b.position_enu_m, b.orientation_xyzw,
                              &b.clock_bias_m[node.pseudorange_clock[i]]);
  }
  for (auto& doppler : node.dopplers) {
    problem->AddResidualBlock(doppler.get(), &batch_->doppler_loss, b.position_enu_m, b.orientation_xyzw, b.velocity_enu_m_per_s,
                              b.imu_biases, b.clock_drift_m_per_s);
  }
  if (node.imu_factor) addLink(k, problem);
}

void BatchProblemBuilder::addLink(std::size_t k, ceres::Problem* problem) {
  Node& node = *batch_->nodes[k];
  estimator::KeyframeBlocks& b = node.blocks;
  estimator::KeyframeBlocks& p = batch_->nodes[k - 1]->blocks;
  problem->AddResidualBlock(node.imu_factor.get(), nullptr, p.position_enu_m, p.orientation_xyzw, p.velocity_enu_m_per_s,
                            p.imu_biases, b.position_enu_m, b.orientation_xyzw, b.velocity_enu_m_per_s, b.imu_biases);
  const double dt = node.time - batch_->nodes[k - 1]->time;
  const estimator::EstimatorOptions& options = batch_->options;
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    if (!node.observes[s] || !batch_->nodes[k - 1]->observes[s]) continue;
    const double jump = b.clock_bias_m[s] - p.clock_bias_m[s] - p.clock_drift_m_per_s[0] * dt;
    if (std::abs(jump) > options.health.clock_jump_threshold_m) continue;
    clock_factors_.push_back(std::make_unique<estimator::ClockBiasRandomWalkFactor>(dt, options.clock));
    problem->AddResidualBlock(clock_factors_.back().get(), nullptr, &p.clock_bias_m[s], p.clock_drift_m_per_s, &b.clock_bias_m[s]);
  }
  drift_factors_.push_back(std::make_unique<estimator::ClockDriftRandomWalkFactor>(dt, options.clock));
  problem->AddResidualBlock(drift_factors_.back().get(), nullptr, p.clock_drift_m_per_s, b.clock_drift_m_per_s);
}

// Solves until no preintegration needs re-propagation (at most batch_options.passes times).
void solvePasses(const BatchOptions& batch_options, BatchContext* batch, BatchResult* result) {
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = batch_options.max_iterations;
  solver_options.num_threads = batch->options.solver.threads;
  solver_options.logging_type = ceres::SILENT;
  BatchProblemBuilder builder(batch);
  for (int pass = 0; pass < std::max(1, batch_options.passes); ++pass) {
    ceres::Problem problem(problem_options);
    builder.build(&problem);
    ceres::Solver::Summary summary;
    const auto solve_started = Clock::now();
    ceres::Solve(solver_options, &problem, &summary);
    result->solve_time_s += secondsSince(solve_started);
    if (pass == 0) result->initial_cost = summary.initial_cost;
    result->final_cost = summary.final_cost;
    result->iterations += static_cast<int>(summary.iterations.size()) - 1;
    bool repropagated = false;
    for (std::size_t k = 1; k < batch->nodes.size(); ++k) {
      const imu::ImuBias bias = imu::ImuBias::fromBlock(batch->nodes[k - 1]->blocks.imu_biases);
      if (batch->nodes[k]->preintegration && batch->nodes[k]->preintegration->needsRepropagation(bias)) {
        batch->nodes[k]->preintegration->repropagate(bias);
        repropagated = true;
      }
    }
    if (!repropagated) break;
  }
}

// The solved node as an epoch solution.
estimator::EpochSolution nodeSolution(const Node& node, const BatchContext& batch, const BatchResult& result) {
  const estimator::EstimatorOptions& options = batch.options;
  estimator::EpochSolution solution;
  solution.time = node.time;
  solution.state = estimator::EstimatorState::kRunning;
  solution.status_reason = estimator::StatusReason::kTracking;
  solution.state_reason = "batch";
  estimator::fillStateOfKeyframe(node.blocks, *batch.frame, options.antenna_lever_arm_body_m, node.observes, &solution);
  solution.satellites_received = node.satellites_received;
  solution.satellites_used = static_cast<int>(node.pseudoranges.size());
  for (std::size_t i = 0; i < node.pseudoranges.size(); ++i) {
    const double residual = node.pseudoranges[i]->residualMetres(node.blocks.position_enu_m, node.blocks.orientation_xyzw,
                                                                 &node.blocks.clock_bias_m[node.pseudorange_clock[i]]);
    const double whitened = residual / node.pseudoranges[i]->measurement().pseudorange_sigma_m;
    if (robust::relativeWeight(batch.pseudorange_loss, whitened * whitened) < options.downweight_threshold) ++solution.satellites_downweighted;
  }
  solution.loss_name = "batch_" + robust::kernelName(options.pseudorange_loss.type);
  solution.solve_time_s = (result.build_time_s + result.solve_time_s) / static_cast<double>(batch.nodes.size());
  solution.iterations = result.iterations;
  solution.window_keyframes = static_cast<int>(batch.nodes.size());
  return solution;
}

}  // namespace

BatchResult solveBatch(const std::vector<gnss::ObservationEpoch>& epochs, const gnss::NavigationData& navigation,
                       const std::vector<imu::ImuSample>& imu_samples, const std::vector<estimator::EpochSolution>& initial,
                       const estimator::EstimatorOptions& options, const BatchOptions& batch_options) {
  BatchResult result;
  const auto build_started = Clock::now();
  BatchContext batch{options, gnss::EphemerisStore(options.ephemeris), imu::ImuBuffer(options.imu_to_body_rotation), {},
                     Eigen::Vector3d::Zero(), robust::RobustLoss(options.pseudorange_loss),
                     robust::RobustLoss(options.doppler_loss), {}, {}};
  batch.store.add(navigation);
  for (const imu::ImuSample& sample : imu_samples) {
    imu::ImuSample shifted = sample;
    shifted.time_s += options.imu_time_offset_s;
    batch.body_samples.add(shifted);
  }
  const std::map<long long, const estimator::EpochSolution*> fused = fusedStates(initial);
  if (fused.empty()) {
    result.summary = "no fused epoch in the initial run";
    return result;
  }
  batch.frame.emplace(fused.begin()->second->enu_origin);
  batch.gravity = imu::gravityVectorEnu(
      options.gravity_m_per_s2 > 0.0 ? options.gravity_m_per_s2 : imu::defaultGravityMagnitude(batch.frame->originGeodetic()));
  createNodes(epochs, fused, &batch);
  for (std::size_t k = 0; k < batch.nodes.size(); ++k) {
    Node& node = *batch.nodes[k];
    const std::vector<imu::ImuSample> samples = linkToPrevious(k, &batch, &result);
    if (!node.imu_factor) node.prior = segmentPrior(&node, *node.initial, options.initialization, &batch.manifold);
    attachMeasurements(&node, samples, &batch, &result);
  }
  result.build_time_s = secondsSince(build_started);
  solvePasses(batch_options, &batch, &result);
  result.nodes = batch.nodes.size();
  for (const auto& node : batch.nodes) result.solutions.push_back(nodeSolution(*node, batch, result));
  std::ostringstream summary;
  summary << result.nodes << " nodes, " << result.pseudoranges << " pseudoranges, " << result.dopplers << " Dopplers, "
          << result.imu_links << " IMU links; build " << result.build_time_s << " s, solve " << result.solve_time_s << " s ("
          << result.iterations << " iterations)";
  result.summary = summary.str();
  return result;
}

}  // namespace rfgo::baselines
