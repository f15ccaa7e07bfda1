#pragma once
/// @file replay_outputs.h
/// The files rfgo_replay writes from its solutions (formats in docs/formats.md):
///   PREFIX.csv (rfgo trajectory), PREFIX.pos (RTKLIB), PREFIX.tum, PREFIX_status.csv (one row per output)
///   and, on request, PREFIX_residuals.csv (every satellite of every epoch).
/// Every file but the solve_time_s column of the status file depends on the data only (offline replay is
/// deterministic: offline_replay.h).

#include <ostream>
#include <string>
#include <vector>

#include "rfgo/app/offline_replay.h"
#include "rfgo/estimator/epoch_solution.h"

namespace rfgo::app {

/// One row per solution: state, solve statistics, satellites, loss.
void writeStatusCsv(std::ostream& stream, const std::vector<estimator::EpochSolution>& solutions);

/// One row per satellite signal of every solution.
void writeResidualsCsv(std::ostream& stream, const std::vector<estimator::EpochSolution>& solutions);

/// The valid solutions as RTKLIB .pos records; Q = 5 GNSS-only fix, 4 fused GNSS/IMU, 3 IMU-only (DEGRADED).
void writePosFile(std::ostream& stream, const std::vector<estimator::EpochSolution>& solutions,
                  const std::string& loss_name);

struct ReplaySummary {
  std::size_t outputs = 0, valid = 0;
  double solve_time_median_s = 0.0, solve_time_p99_s = 0.0;  ///< fused (RUNNING/DEGRADED) solves; NaN if none
};
ReplaySummary summarizeReplay(const ReplayResult& result);

/// Writes PREFIX.csv, .pos, .tum (if any valid solution), _status.csv and, if `residuals`, _residuals.csv.
/// Throws rfgo::InputError when a file cannot be written.
void writeReplayOutputs(const std::string& prefix, const ReplayResult& result, const std::string& loss_name,
                        bool residuals);

}  // namespace rfgo::app
