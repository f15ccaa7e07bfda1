#include "rfgo/app/benchmark_report.h"

#include "rfgo/estimator/imu_prediction.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "rfgo/app/solution_trajectory.h"

namespace rfgo::app {
namespace {

std::string format(const char* pattern, double value) {
  if (!std::isfinite(value)) return "–";
  char text[64];
  std::snprintf(text, sizeof(text), pattern, value);
  return text;
}

const MethodEvaluation* find(const std::vector<MethodEvaluation>& evaluations, const std::string& name) {
  for (const MethodEvaluation& e : evaluations) {
    if (e.run.method.name == name) return &e;
  }
  return nullptr;
}

bool scored(const MethodEvaluation& e) { return e.metrics.matched_epochs > 0; }

}  // namespace

MethodEvaluation evaluateRun(MethodRun run, const eval::Trajectory& reference, const eval::MatchOptions& match) {
  MethodEvaluation evaluation;
  evaluation.trajectory = toTrajectory(run.solutions, run.method.name);
  evaluation.match = eval::matchToReference(evaluation.trajectory, reference, match);
  evaluation.metrics = eval::computeMetrics(run.method.name, evaluation.match);
  evaluation.epoch_time_median_s = eval::percentile(run.epoch_time_s, 50.0);
  evaluation.epoch_time_p99_s = eval::percentile(run.epoch_time_s, 99.0);
  evaluation.run = std::move(run);
  return evaluation;
}

double improvementPercent(const std::vector<MethodEvaluation>& evaluations, const std::string& baseline, double rmse_m) {
  const MethodEvaluation* base = find(evaluations, baseline);
  if (!base || !scored(*base) || !(base->metrics.horizontal.rmse_m > 0.0)) return std::nan("");
  return 100.0 * (base->metrics.horizontal.rmse_m - rmse_m) / base->metrics.horizontal.rmse_m;
}

void printAccuracyTable(std::ostream& stream, const std::vector<MethodEvaluation>& evaluations) {
  stream << "| method | availability [%] | 2D RMSE [m] | ME [m] | MaxE [m] | SD [m] | vs WLS [%] | vs EKF [%] | vs SFGO [%] |\n"
         << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const MethodEvaluation& e : evaluations) {
    stream << "| " << e.run.method.name << " | ";
    if (!scored(e)) {
      stream << format("%.1f", e.metrics.availability_percent) << " | – | – | – | – | – | – | – | " << e.run.note << " |\n";
      continue;
    }
    const eval::ErrorStatistics& h = e.metrics.horizontal;
    stream << format("%.1f", e.metrics.availability_percent) << " | " << format("%.2f", h.rmse_m) << " | "
           << format("%.2f", h.mean_m) << " | " << format("%.2f", h.max_m) << " | " << format("%.2f", h.standard_deviation_m)
           << " | " << format("%+.1f", improvementPercent(evaluations, "WLS", h.rmse_m)) << " | "
           << format("%+.1f", improvementPercent(evaluations, "EKF", h.rmse_m)) << " | "
           << format("%+.1f", improvementPercent(evaluations, "SFGO", h.rmse_m)) << " |\n";
  }
}

void printRuntimeTable(std::ostream& stream, const std::vector<MethodEvaluation>& evaluations) {
  const MethodEvaluation* ekf = find(evaluations, "EKF");
  const double ekf_median = ekf ? ekf->epoch_time_median_s : std::nan("");
  stream << "| method | epochs timed | per-epoch median [ms] | p99 [ms] | median / EKF | total wall [s] |\n"
         << "| --- | --- | --- | --- | --- | --- |\n";
  for (const MethodEvaluation& e : evaluations) {
    stream << "| " << e.run.method.name << " | " << e.run.epoch_time_s.size() << " | "
           << format("%.3f", 1e3 * e.epoch_time_median_s) << " | " << format("%.3f", 1e3 * e.epoch_time_p99_s) << " | "
           << format("%.2f", e.epoch_time_median_s / ekf_median) << " | " << format("%.2f", e.run.total_time_s) << " |\n";
  }
}

void printConsistencyTable(std::ostream& stream, const std::vector<MethodEvaluation>& evaluations) {
  stream << "| method | epochs with a covariance | 2D NEES mean (2) | median (1.39) | inside the 95 % ellipse [%] | "
            "HPL median [m] | error > HPL [%] |\n"
         << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const MethodEvaluation& e : evaluations) {
    const eval::ConsistencyStatistics& c = e.metrics.consistency;
    if (c.count == 0) continue;
    const double misleading_percent =
        c.protection_level_count > 0 ? 100.0 * static_cast<double>(c.misleading_horizontal) / c.protection_level_count
                                     : std::nan("");
    stream << "| " << e.run.method.name << " | " << c.count << " | " << format("%.2f", c.nees_2d_mean) << " | "
           << format("%.2f", c.nees_2d_median) << " | " << format("%.1f", c.inside_95_percent_2d) << " | "
           << (c.protection_level_count > 0 ? format("%.2f", c.hpl_median_m) : std::string("–")) << " | "
           << format("%.1f", misleading_percent) << " |\n";
  }
}

void writeBenchmarkMetricsCsv(std::ostream& stream, const std::vector<MethodEvaluation>& evaluations) {
  const MethodEvaluation* ekf = find(evaluations, "EKF");
  const double ekf_median = ekf ? ekf->epoch_time_median_s : std::nan("");
  stream << "method,reference_epochs,matched_epochs,availability_percent,rmse_2d_m,mean_2d_m,max_2d_m,sd_2d_m,median_2d_m,"
            "p95_2d_m,rmse_3d_m,improvement_vs_wls_percent,improvement_vs_ekf_percent,improvement_vs_sfgo_percent,"
            "epoch_time_median_ms,epoch_time_p99_ms,epoch_time_ratio_to_ekf,total_time_s\n";
  char line[1024];
  for (const MethodEvaluation& e : evaluations) {
    const eval::ErrorStatistics& h = e.metrics.horizontal;
    const bool ok = scored(e);
    const double nan = std::nan("");
    std::snprintf(line, sizeof(line), "%s,%zu,%zu,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f\n",
                  e.run.method.name.c_str(), e.metrics.reference_epochs, e.metrics.matched_epochs, e.metrics.availability_percent,
                  ok ? h.rmse_m : nan, ok ? h.mean_m : nan, ok ? h.max_m : nan, ok ? h.standard_deviation_m : nan,
                  ok ? h.median_m : nan, ok ? h.percentile95_m : nan, ok ? e.metrics.spatial.rmse_m : nan,
                  improvementPercent(evaluations, "WLS", ok ? h.rmse_m : nan),
                  improvementPercent(evaluations, "EKF", ok ? h.rmse_m : nan),
                  improvementPercent(evaluations, "SFGO", ok ? h.rmse_m : nan), 1e3 * e.epoch_time_median_s,
                  1e3 * e.epoch_time_p99_s, e.epoch_time_median_s / ekf_median, e.run.total_time_s);
    stream << line;
  }
}

void writeSatellitesCsv(std::ostream& stream, const std::vector<MethodEvaluation>& evaluations) {
  stream << "method,gps_tow_s,received,used,downweighted,alpha,loss\n";
  char line[256];
  for (const MethodEvaluation& e : evaluations) {
    for (const estimator::EpochSolution& s : e.run.solutions) {
      if (estimator::isPrediction(s)) continue;
      std::snprintf(line, sizeof(line), "%s,%.3f,%d,%d,%d,%.4f,%s\n", e.run.method.name.c_str(),
                    s.time.gpsTimeOfWeek(), s.satellites_received, s.satellites_used, s.satellites_downweighted,
                    s.robust_alpha, s.loss_name.c_str());
      stream << line;
    }
  }
}

void writeReportMarkdown(std::ostream& stream, const ReportInfo& info, const std::vector<MethodEvaluation>& evaluations) {
  stream << "# " << info.title << "\n\n";
  if (!info.data_description.empty()) stream << "**Data:** " << info.data_description << "\n\n";
  if (!info.machine.empty()) stream << "**Machine:** " << info.machine << "\n\n";
  if (!info.command.empty()) stream << "**Command:**\n\n    " << info.command << "\n\n";
  stream << "## Accuracy (2D error against the reference)\n\n";
  printAccuracyTable(stream, evaluations);
  stream << "\nME = mean, MaxE = maximum, SD = standard deviation of the 2D error; availability = reference epochs with an "
            "estimate within the time tolerance. Improvements are of the 2D RMSE.\n\n";
  stream << "## Consistency of the reported covariance and protection levels\n\n";
  printConsistencyTable(stream, evaluations);
  stream << "\nNEES = e^T P^-1 e of the 2D error with the method's horizontal covariance (2 and 1.39 when consistent); "
            "HPL at the configured integrity risk; error > HPL = misleading information.\n\n";
  stream << "## Runtime per epoch (same run, same machine)\n\n";
  printRuntimeTable(stream, evaluations);
  stream << "\nPer-epoch time = CPU time of the (single) running thread from one processed epoch to the next (IMU "
            "handling, preintegration, factor construction, solve), so that the load of the shared machine does not "
            "enter; batch: CPU time of (construction + solve) / nodes; RTKLIB: wall time of rnx2rtkp / solutions. "
            "total = wall time of the run.\n\n";
  bool any_note = false;
  for (const MethodEvaluation& e : evaluations) {
    if (e.run.note.empty()) continue;
    if (!any_note) stream << "## Notes\n\n";
    any_note = true;
    stream << "- " << e.run.method.name << ": " << e.run.note << "\n";
  }
  if (any_note) stream << "\n";
  if (!info.figures.empty()) stream << "## Figures\n\n";
  for (const std::string& figure : info.figures) stream << "![" << figure << "](" << figure << ")\n\n";
}

}  // namespace rfgo::app
