#pragma once
/// @file benchmark_report.h
/// rfgo_benchmark's outputs from the evaluated runs: the paper's accuracy table (RMSE, ME, MaxE, SD of the
/// 2D error, availability, improvement over WLS / EKF / SFGO), the runtime table (per-epoch median and p99,
/// ratio to the EKF of the same run), metrics.csv, the per-epoch CSVs the plotting script reads
/// (errors.csv, trajectories.csv, satellites.csv) and report.md.

#include <iosfwd>
#include <string>
#include <vector>

#include "rfgo/app/benchmark_methods.h"
#include "rfgo/eval/error_metrics.h"
#include "rfgo/eval/trajectory.h"

namespace rfgo::app {

struct MethodEvaluation {
  MethodRun run;
  eval::Trajectory trajectory;
  eval::MatchResult match;
  eval::MethodMetrics metrics;
  double epoch_time_median_s = 0.0, epoch_time_p99_s = 0.0;  ///< NaN without timings
};

/// Scores a run against the reference.
MethodEvaluation evaluateRun(MethodRun run, const eval::Trajectory& reference, const eval::MatchOptions& match);

/// Improvement [%] of `rmse_m` over the row named `baseline` ((baseline − rmse) / baseline · 100); NaN if absent.
double improvementPercent(const std::vector<MethodEvaluation>& evaluations, const std::string& baseline, double rmse_m);

/// Markdown tables (also readable on a terminal).
void printAccuracyTable(std::ostream& stream, const std::vector<MethodEvaluation>& evaluations);
void printRuntimeTable(std::ostream& stream, const std::vector<MethodEvaluation>& evaluations);
/// NEES, the share inside the 95 % ellipse and the protection levels of the methods that report a covariance.
void printConsistencyTable(std::ostream& stream, const std::vector<MethodEvaluation>& evaluations);

/// metrics.csv: method, availability_percent, rmse/mean/max/sd/median/p95 of the 2D error, rmse_3d_m,
/// improvement_vs_wls/ekf/sfgo_percent, epoch_time_median_ms, epoch_time_p99_ms, epoch_time_ratio_to_ekf, total_time_s.
void writeBenchmarkMetricsCsv(std::ostream& stream, const std::vector<MethodEvaluation>& evaluations);
/// satellites.csv: method,gps_tow_s,received,used,downweighted,alpha (every solution with a state).
void writeSatellitesCsv(std::ostream& stream, const std::vector<MethodEvaluation>& evaluations);

struct ReportInfo {
  std::string title;
  std::string data_description;   ///< what the data are (e.g. "real pseudoranges, IMU synthesized from the reference")
  std::string command;            ///< how the report was made
  std::string machine;            ///< CPU and load at the run
  std::vector<std::string> figures;  ///< PNG file names in the output directory, embedded in order
};
/// report.md.
void writeReportMarkdown(std::ostream& stream, const ReportInfo& info, const std::vector<MethodEvaluation>& evaluations);

}  // namespace rfgo::app
