#include "rfgo/app/benchmark_grid_search.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "rfgo/app/offline_replay.h"
#include "rfgo/app/solution_trajectory.h"

namespace rfgo::app {

double meanSquaredPseudorangeResidual(const std::vector<estimator::EpochSolution>& solutions, std::size_t* count) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const estimator::EpochSolution& solution : solutions) {
    if (!solution.valid || solution.gnss_only || solution.state != estimator::EstimatorState::kRunning) continue;
    for (const estimator::SatelliteResidualReport& report : solution.residuals) {
      if (report.usage != estimator::SignalUsage::kUsed || !std::isfinite(report.pseudorange_residual_m)) continue;
      sum += report.pseudorange_residual_m * report.pseudorange_residual_m;
      ++n;
    }
  }
  if (count) *count = n;
  return n == 0 ? std::nan("") : sum / static_cast<double>(n);
}

std::vector<GridPointResult> gridPoints(const robust::GridSearchOptions& grid) {
  std::vector<GridPointResult> points;
  for (double alpha : robust::gridValues(grid.alpha_min, grid.alpha_max, grid.alpha_step)) {
    for (double scale : robust::gridValues(grid.scale_min, grid.scale_max, grid.scale_step)) {
      GridPointResult point;
      point.alpha = alpha;
      point.scale = scale;
      points.push_back(point);
    }
  }
  return points;
}

robust::GridSearchResult selectGridPoint(const std::vector<GridPointResult>& points, const robust::GridSearchOptions& grid) {
  std::map<std::pair<long long, long long>, double> objective;
  for (const GridPointResult& point : points) {
    objective[{std::llround(point.alpha * 1e6), std::llround(point.scale * 1e6)}] = point.mean_squared_residual_m2;
  }
  if (objective.size() != gridPoints(grid).size()) {
    throw std::invalid_argument("selectGridPoint: " + std::to_string(objective.size()) + " of " +
                                std::to_string(gridPoints(grid).size()) + " grid points computed");
  }
  return robust::gridSearchAlphaScale(
      [&](double alpha, double scale) { return objective.at({std::llround(alpha * 1e6), std::llround(scale * 1e6)}); }, grid);
}

namespace {

/// The evaluation order of `points` (the shard's, in grid order): the points with even α and c indices of the
/// whole grid first (a grid of twice the steps), then the rest, so that a search stopped early (grid_partial.csv of
/// rfgo_benchmark) still covers the whole range.
std::vector<std::size_t> evaluationOrder(const std::vector<std::size_t>& grid_indices, std::size_t scale_count) {
  std::vector<std::size_t> order(grid_indices.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto coarse = [&](std::size_t i) {
    const std::size_t g = grid_indices[i];
    return (g / scale_count) % 2 == 0 && (g % scale_count) % 2 == 0;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return coarse(a) && !coarse(b); });
  return order;
}

void evaluateGridPoint(const BenchmarkData& data, const estimator::EstimatorOptions& options, const eval::Trajectory* reference,
                       const eval::MatchOptions& match, GridPointResult* point) {
  BenchmarkMethod method{"grid", MethodKind::kSlidingWindow, "barron", point->alpha, point->scale};
  estimator::EstimatorOptions point_options = methodOptions(method, options);
  point_options.solver.threads = 1;
  const ReplayResult replay = runReplay(data.epochs, data.navigation, data.imu_samples, point_options);
  point->mean_squared_residual_m2 = meanSquaredPseudorangeResidual(replay.solutions, &point->residuals);
  point->rmse_2d_m = std::nan("");
  if (!reference) return;
  const eval::MatchResult matched = eval::matchToReference(toTrajectory(replay.solutions, "grid"), *reference, match);
  const eval::MethodMetrics metrics = eval::computeMetrics("grid", matched);
  point->availability_percent = metrics.availability_percent;
  if (metrics.matched_epochs > 0) point->rmse_2d_m = metrics.horizontal.rmse_m;
}

}  // namespace

GridSearchRun runGridSearch(const BenchmarkData& data, const estimator::EstimatorOptions& options,
                            const robust::GridSearchOptions& grid, const eval::Trajectory* reference,
                            const eval::MatchOptions& match, int threads, const GridProgress& progress,
                            const GridShard& shard) {
  if (shard.parts < 1 || shard.part < 1 || shard.part > shard.parts) {
    throw std::invalid_argument("runGridSearch: shard " + std::to_string(shard.part) + "/" + std::to_string(shard.parts));
  }
  const auto started = std::chrono::steady_clock::now();
  GridSearchRun run;
  const std::vector<GridPointResult> all = gridPoints(grid);
  std::vector<std::size_t> grid_indices;
  for (std::size_t g = 0; g < all.size(); ++g) {
    if (!shard.holds(g)) continue;
    run.points.push_back(all[g]);
    grid_indices.push_back(g);
  }
  const std::size_t scale_count = robust::gridValues(grid.scale_min, grid.scale_max, grid.scale_step).size();
  const std::vector<std::size_t> order = evaluationOrder(grid_indices, scale_count);
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex progress_mutex;
  const auto worker = [&]() {
    for (std::size_t k = next++; k < run.points.size(); k = next++) {
      GridPointResult& point = run.points[order[k]];
      evaluateGridPoint(data, options, reference, match, &point);
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (progress) progress(done, run.points.size(), point);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  for (std::thread& thread : pool) thread.join();
  if (shard.whole()) run.selection = selectGridPoint(run.points, grid);
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return run;
}

}  // namespace rfgo::app
