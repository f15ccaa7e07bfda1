// EstimatorCore: the window's Ceres solve of an epoch (solver options, passes with the adaptive shape,
// re-propagation, termination, the newest keyframe's covariance and residual reports).
#include <chrono>
#include <cmath>
#include <limits>

#include "estimator_core.h"
#include "window_covariance.h"

namespace rfgo::estimator::internal {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ceres::Solver::Options EstimatorCore::solverOptions() const {
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = options_.solver.linear_solver;
  solver_options.sparse_linear_algebra_library_type = options_.solver.sparse_library;
  solver_options.function_tolerance = options_.solver.function_tolerance;
  solver_options.gradient_tolerance = options_.solver.gradient_tolerance;
  solver_options.parameter_tolerance = options_.solver.parameter_tolerance;
  solver_options.initial_trust_region_radius = options_.solver.initial_trust_region_radius;
  solver_options.max_num_iterations = options_.solver.max_iterations;
  solver_options.max_solver_time_in_seconds = options_.solver.max_solver_time_s;
  solver_options.num_threads = options_.solver.threads;
  solver_options.logging_type = ceres::SILENT;
  return solver_options;
}

void EstimatorCore::solveWindow(EpochSolution* solution) {
  solution->satellites_used = 0;
  solution->satellites_downweighted = 0;
  const auto started = std::chrono::steady_clock::now();
  const ceres::Solver::Options solver_options = solverOptions();
  const int solves = 1 + (options_.adaptive_shape.enabled ? options_.adaptive_shape.resolves : 0);
  ceres::Solver::Summary summary;
  for (int pass = 0; pass < solves; ++pass) {
    solvePass(solver_options, pass + 1 == solves, &summary, solution);
    if (pass == 0 && solution->iterations == 0) solution->initial_cost = summary.initial_cost;
    solution->iterations += static_cast<int>(summary.iterations.size()) - 1;
    repropagateMovedPreintegrations();
    if (options_.adaptive_shape.enabled) updateAdaptiveShape();
  }
  recordTermination(summary, solution);
  // The solve alone: the covariance has its own figure.
  solution->solve_time_s = secondsSince(started) - solution->covariance_time_s;
  reportNewestResiduals(solution);
}

void EstimatorCore::solvePass(const ceres::Solver::Options& solver_options, bool last_pass,
                              ceres::Solver::Summary* summary, EpochSolution* solution) {
  WindowFactorContext context = factorContext(0.0);
  // At rest with the heading unknown the window's yaw is unobservable: held by a gauge (heading_gauge_manifold.h).
  if (status_.headingUnknown()) context.heading_gauge = &heading_gauge_manifold_;
  const ClockActivity activity = computeClockActivity(window_, prior_.get(), reference_clock_);
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  const bool clustered_covariance = last_pass && options_.covariance.enabled &&
                                    options_.covariance.uncertainty == CovarianceOptions::Uncertainty::kClusteredSandwich;
  ResidualClusters clusters;
  buildProblem(window_, prior_.get(), activity, context, &problem, clustered_covariance ? &clusters : nullptr);
  ceres::Solve(solver_options, &problem, summary);
  if (!last_pass) return;
  // The covariance at the solution, from the same problem (before any re-propagation moves the factors).
  newest_covariance_valid_ = false;
  newest_pseudorange_variance_factor_ = std::numeric_limits<double>::quiet_NaN();
  if (!options_.covariance.enabled) return;
  const auto covariance_started = std::chrono::steady_clock::now();
  releaseHeadingGauge(window_, context, &problem);
  const bool sensitivity = clustered_covariance && options_.protection_levels.enabled &&
                           options_.protection_levels.simultaneous_satellite_faults > 0;
  newest_covariance_valid_ = newestKeyframeCovariance(&problem, parameterBlocksInWindowOrder(window_, context, problem),
                                                      &window_.back()->blocks, options_.covariance, &newest_covariance_,
                                                      clustered_covariance ? &clusters : nullptr,
                                                      sensitivity ? &newest_satellite_bias_sensitivity_ : nullptr,
                                                      &newest_pseudorange_variance_factor_);
  if (!sensitivity || !newest_covariance_valid_) newest_satellite_bias_sensitivity_ = SatelliteBiasSensitivity{};
  if (newest_covariance_valid_ && options_.covariance.satellite_bias_floor) applySatelliteBiasFloor();
  solution->covariance_time_s = secondsSince(covariance_started);
}

void EstimatorCore::repropagateMovedPreintegrations() {
  for (std::size_t k = 1; k < window_.size(); ++k) {
    const imu::ImuBias bias = imu::ImuBias::fromBlock(window_[k - 1]->blocks.imu_biases);
    if (window_[k]->preintegration && window_[k]->preintegration->needsRepropagation(bias)) {
      window_[k]->preintegration->repropagate(bias);
    }
  }
}

void EstimatorCore::recordTermination(const ceres::Solver::Summary& summary, EpochSolution* solution) {
  solution->final_cost = summary.final_cost;
  solution->converged = summary.termination_type == ceres::CONVERGENCE;
  solve_failure_.clear();
  if (summary.termination_type == ceres::NO_CONVERGENCE) {
    solve_failure_ = "no convergence in " + std::to_string(summary.iterations.size() - 1) + " iterations";
  } else if (summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE) {
    solve_failure_ = "solver failure: " + summary.message;
  } else if (!std::isfinite(summary.final_cost)) {
    solve_failure_ = "non-finite cost";
  }
}

void EstimatorCore::reportNewestResiduals(EpochSolution* solution) const {
  const Keyframe& newest = *window_.back();
  for (const UsedSignal& signal : newest.signals) {
    SatelliteResidualReport& report = solution->residuals.at(signal.report_index);
    const double residual = pseudorangeResidualMetres(newest, signal);
    report.pseudorange_residual_m = residual;
    report.pseudorange_sigma_m = signal.measurement.pseudorange_sigma_m;
    report.whitened_residual = residual / signal.measurement.pseudorange_sigma_m;
    report.robust_weight = robust::relativeWeight(pseudorange_loss_, report.whitened_residual * report.whitened_residual);
    if (signal.doppler_factor) {
      report.doppler_residual_m_per_s = signal.doppler_factor->residualMetresPerSecond(
          newest.blocks.position_enu_m, newest.blocks.orientation_xyzw, newest.blocks.velocity_enu_m_per_s,
          newest.blocks.imu_biases, newest.blocks.clock_drift_m_per_s);
    }
    ++solution->satellites_used;
    if (report.robust_weight < options_.downweight_threshold) ++solution->satellites_downweighted;
  }
  reportNewestCarrierPhases(solution);
  describePseudorangeLoss(solution);
}

}  // namespace rfgo::estimator::internal
