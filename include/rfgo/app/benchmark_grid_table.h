#pragma once
/// @file benchmark_grid_table.h
/// The grid search's tables and its parts on disk. A grid spread over machines (rfgo_benchmark --grid-search
/// --shard K/N) writes one part file per shard, grid_shard_K_of_N.csv: a first line naming the part and the grid,
///   # rfgo grid shard K/N alpha MIN:MAX:STEP scale MIN:MAX:STEP
/// then the columns of grid.csv at full precision. mergeGridShards() puts the parts together into the run of the
/// whole grid, so the merged grid.csv and summary are byte-equal to those of one unsharded search.

#include <iosfwd>
#include <string>
#include <vector>

#include "rfgo/app/benchmark_grid_search.h"

namespace rfgo::app {

/// One part file read back.
struct GridShardFile {
  std::string path;
  GridShard shard;
  robust::GridSearchOptions grid;
  std::vector<GridPointResult> points;
};

/// grid.csv: alpha,scale,mean_squared_residual_m2,rmse_2d_m,availability_percent,residuals, one row per point.
void writeGridCsv(std::ostream& out, const std::vector<GridPointResult>& points);

/// The choice by the objective, the paper's point (α −0.75, c 1.2) and the point of least 2D RMSE, one line each.
void writeGridSummary(std::ostream& out, const GridSearchRun& run);

/// A part file (see the file comment) of `run`, the points of `shard` of `grid`.
void writeGridShardCsv(std::ostream& out, const GridSearchRun& run, const GridShard& shard,
                       const robust::GridSearchOptions& grid);

/// "grid_shard_K_of_N.csv".
std::string gridShardFileName(const GridShard& shard);

/// Reads a part file. Throws rfgo::InputError naming the file, line and field.
GridShardFile readGridShardCsv(const std::string& path);

/// The whole grid from its parts: every part 1..N exactly once, all of one grid, each holding exactly its points.
/// Throws rfgo::InputError naming the file and what is missing, repeated or inconsistent.
GridSearchRun mergeGridShards(const std::vector<GridShardFile>& parts);

}  // namespace rfgo::app
