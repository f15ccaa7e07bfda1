#pragma once
/// @file benchmark_grid_search.h
/// The paper's §V-B tuning on any dataset: the sliding window with the Barron loss at every (α, c) of the grid
/// (robust/grid_search.h), run in parallel on `threads` threads; the objective is the paper's mean squared
/// pseudorange residual (of the used pseudoranges of the fused epochs, at each epoch's solution, [m²]); where a
/// reference exists, the 2D RMSE of each point is reported too. The choice is the grid point of least objective
/// (robust::gridSearchAlphaScale over the computed values).

#include <functional>
#include <vector>

#include "rfgo/app/benchmark_methods.h"
#include "rfgo/eval/error_metrics.h"
#include "rfgo/robust/grid_search.h"

namespace rfgo::app {

struct GridPointResult {
  double alpha = 0.0, scale = 0.0;
  double mean_squared_residual_m2 = 0.0;   ///< the objective
  double rmse_2d_m = 0.0;                  ///< NaN without a reference
  double availability_percent = 0.0;
  std::size_t residuals = 0;               ///< pseudoranges in the objective
};

/// One part of a grid spread over machines: part `part` (1..parts) holds the grid points whose index in grid order
/// (α outer, c inner), modulo `parts`, is part − 1. The default is the whole grid.
struct GridShard {
  std::size_t part = 1, parts = 1;
  bool whole() const { return parts == 1; }
  bool holds(std::size_t grid_index) const { return grid_index % parts == part - 1; }
};

struct GridSearchRun {
  std::vector<GridPointResult> points;     ///< grid order (α outer, c inner); only the shard's points
  robust::GridSearchResult selection;      ///< the choice by the objective (whole grids only)
  double wall_time_s = 0.0;
};

/// Every (α, c) of the grid in grid order, with no results yet.
std::vector<GridPointResult> gridPoints(const robust::GridSearchOptions& grid);

/// The choice over the computed objectives of a whole grid, by robust::gridSearchAlphaScale itself.
/// Throws std::invalid_argument when `points` is not the whole grid.
robust::GridSearchResult selectGridPoint(const std::vector<GridPointResult>& points, const robust::GridSearchOptions& grid);

/// The paper's objective of one run: mean of the squared pseudorange residuals [m²] of the used signals of the
/// fused epochs (NaN if there are none); `count` receives their number.
double meanSquaredPseudorangeResidual(const std::vector<estimator::EpochSolution>& solutions, std::size_t* count);

/// (done, total, the point just finished) after every grid point, from any worker thread (calls are serialized).
using GridProgress = std::function<void(std::size_t, std::size_t, const GridPointResult&)>;

/// Runs the grid, or only the points of `shard` (then without a selection). `reference` may be null (no RMSE).
/// `threads` >= 1.
GridSearchRun runGridSearch(const BenchmarkData& data, const estimator::EstimatorOptions& options,
                            const robust::GridSearchOptions& grid, const eval::Trajectory* reference,
                            const eval::MatchOptions& match, int threads, const GridProgress& progress = {},
                            const GridShard& shard = {});

}  // namespace rfgo::app
