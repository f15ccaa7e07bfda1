#include "rfgo/app/replay_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "rfgo/app/solution_trajectory.h"
#include "rfgo/common/input_error.h"
#include "rfgo/eval/rtklib_pos.h"
#include "rfgo/estimator/imu_prediction.h"
#include "rfgo/eval/trajectory_io.h"

namespace rfgo::app {

namespace {

bool fused(const estimator::EpochSolution& solution) {
  return solution.state == estimator::EstimatorState::kRunning || solution.state == estimator::EstimatorState::kDegraded;
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(std::min<double>(values.size() - 1, std::floor(fraction * values.size())))];
}

std::ofstream openForWriting(const std::string& path) {
  std::ofstream stream(path);
  if (!stream) throw InputError(InputIssue{path, 0, "", "cannot open the file for writing"});
  return stream;
}

}  // namespace

void writeStatusCsvHeader(std::ostream& stream) {
  stream << "gps_week,gps_tow_s,state,valid,gnss_only,solve_time_s,covariance_time_s,iterations,initial_cost,final_cost,converged,"
            "window_keyframes,window_span_s,satellites_received,satellites_used,satellites_downweighted,"
            "carrier_phases_used,cycle_slips_detected,"
            "loss,alpha,scale,inlier_share,outlier_scale,imu_time_offset_s,imu_time_offset_estimated,imu_time_offset_std_s,"
            "time_offset_acquisition,covariance_valid,pseudorange_variance_factor,hpl_m,vpl_m,protection_level_alert,"
            "hpl_satellite,hpl_satellite_bias_m,wheel_speed_used,non_holonomic_used,"
            "wheel_speed_m_per_s,wheel_speed_residual_m_per_s,lateral_velocity_m_per_s,odometer_scale,state_reason\n";
}

void writeStatusCsvRow(std::ostream& stream, const estimator::EpochSolution& solution) {
  char numbers[704];
  std::snprintf(numbers, sizeof(numbers),
                "%d,%.3f,%s,%d,%d,%.6f,%.6f,%d,%.6g,%.6g,%d,%d,%.3f,%d,%d,%d,%d,%d,%s,%.4f,%.4f,%.4f,%.4f,%.6f,%d,%.6f,%s,"
                "%d,%.4f,%.3f,%.3f,%d,%s,%.3f,%d,%d,%.4f,%.4f,%.4f,%.5f,",
                solution.time.gpsWeek(), solution.time.gpsTimeOfWeek(),
                estimator::estimatorStateName(solution.state).c_str(), solution.valid ? 1 : 0, solution.gnss_only ? 1 : 0,
                solution.solve_time_s, solution.covariance_time_s, solution.iterations, solution.initial_cost, solution.final_cost,
                solution.converged ? 1 : 0, solution.window_keyframes, solution.window_span_s,
                solution.satellites_received, solution.satellites_used, solution.satellites_downweighted,
                solution.carrier_phases_used, solution.cycle_slips_detected,
                solution.loss_name.c_str(), solution.robust_alpha, solution.robust_scale, solution.robust_inlier_share,
                solution.robust_outlier_scale, solution.imu_time_offset_s, solution.imu_time_offset_estimated ? 1 : 0,
                solution.imu_time_offset_std_s,
                estimator::timeOffsetAcquisitionStateName(solution.time_offset_acquisition_state).c_str(),
                solution.covariance_valid ? 1 : 0, solution.pseudorange_variance_factor,
                solution.horizontal_protection_level_m,
                solution.vertical_protection_level_m, solution.protection_level_alert ? 1 : 0,
                estimator::satelliteSetName(solution.protection_level_satellites).c_str(),
                solution.protection_level_satellite_bias_m,
                solution.wheel_speed_used ? 1 : 0, solution.non_holonomic_used ? 1 : 0, solution.wheel_speed_m_per_s,
                solution.wheel_speed_residual_m_per_s, solution.lateral_velocity_m_per_s, solution.odometer_scale);
  // The reason is free text of any length: written as a quoted CSV field, quotes doubled.
  std::string reason;
  for (const char c : solution.state_reason) reason += c == '"' ? std::string("\"\"") : std::string(1, c);
  stream << numbers << '"' << reason << "\"\n";
}

void writeStatusCsv(std::ostream& stream, const std::vector<estimator::EpochSolution>& solutions) {
  writeStatusCsvHeader(stream);
  for (const estimator::EpochSolution& solution : solutions) writeStatusCsvRow(stream, solution);
}

void writeResidualsCsvHeader(std::ostream& stream) {
  stream << "gps_week,gps_tow_s,satellite,signal,usage,elevation_deg,azimuth_deg,cn0_dbhz,residual_m,sigma_m,"
            "whitened,robust_weight,doppler_residual_m_per_s,carrier_phase,carrier_phase_residual_m,carrier_phase_sigma_m,"
            "carrier_phase_robust_weight,reason\n";
}

void writeResidualsCsvRows(std::ostream& stream, const estimator::EpochSolution& solution) {
  for (const estimator::SatelliteResidualReport& report : solution.residuals) {
    char line[640];
    std::snprintf(line, sizeof(line), "%d,%.3f,%s,%s,%d,%.2f,%.2f,%.1f,%.4f,%.4f,%.4f,%.4f,%.4f,%s,%.4f,%.4f,%.4f,\"%s\"\n",
                  solution.time.gpsWeek(), solution.time.gpsTimeOfWeek(), report.satellite.toString().c_str(),
                  report.signal_code.c_str(), static_cast<int>(report.usage), geodesy::radToDeg(report.elevation_rad),
                  geodesy::radToDeg(report.azimuth_rad), report.cn0_dbhz, report.pseudorange_residual_m,
                  report.pseudorange_sigma_m, report.whitened_residual, report.robust_weight,
                  report.doppler_residual_m_per_s, report.carrier_phase_continuity.c_str(),
                  report.carrier_phase_residual_m, report.carrier_phase_sigma_m, report.carrier_phase_robust_weight,
                  report.reason.c_str());
    stream << line;
  }
}

void writeResidualsCsv(std::ostream& stream, const std::vector<estimator::EpochSolution>& solutions) {
  writeResidualsCsvHeader(stream);
  for (const estimator::EpochSolution& solution : solutions) writeResidualsCsvRows(stream, solution);
}

void writePosFileHeader(std::ostream& stream, const std::string& loss_name) {
  eval::writeRtklibPosHeader(stream, {"rfgo_replay: tightly coupled GNSS/IMU, loss " + loss_name,
                                      "Q: 5 = GNSS-only fix (aligning), 4 = fused GNSS/IMU (the status CSV says which are "
                                      "DEGRADED), 7 = dead reckoning: IMU (and vehicle constraints) without GNSS"});
}

namespace {
/// Whether no GNSS went into the solution: a GNSS outage bridged by the IMU (and the vehicle constraints), or an
/// IMU prediction to a missing epoch.
bool withoutGnss(const estimator::EpochSolution& solution) {
  return estimator::isPrediction(solution) || solution.status_reason == estimator::StatusReason::kGnssOutage ||
         solution.status_reason == estimator::StatusReason::kGnssOutageVehicleConstrained;
}
}  // namespace

int posFileQuality(const estimator::EpochSolution& solution) {
  if (solution.gnss_only) return eval::kQualitySingle;
  return withoutGnss(solution) ? eval::kQualityDeadReckoning : eval::kQualityDgps;
}

void writePosFileRecord(std::ostream& stream, const estimator::EpochSolution& solution) {
  if (!solution.valid) return;
  const int quality = posFileQuality(solution);
  // The standard-deviation columns: the window's covariance, else the fix's standard deviations; a solution
  // without either (none so far) would write 0, which RTKLIB's tools read as unknown-or-perfect.
  Eigen::Matrix3d covariance_enu_m2 = Eigen::Matrix3d::Zero();
  if (solution.covariance_valid && solution.covariance_position_velocity_orientation.topLeftCorner<3, 3>().allFinite()) {
    covariance_enu_m2 = solution.covariance_position_velocity_orientation.topLeftCorner<3, 3>();
  } else if (solution.position_std_enu_m.allFinite()) {
    covariance_enu_m2 = solution.position_std_enu_m.cwiseAbs2().asDiagonal();
  }
  eval::writeRtklibPosRecord(
      stream, eval::makeRtklibPosRecord(solution.time, geodesy::radToDeg(solution.position_geodetic.latitude_rad),
                                        geodesy::radToDeg(solution.position_geodetic.longitude_rad),
                                        solution.position_geodetic.height_m, quality, solution.satellites_used,
                                        covariance_enu_m2));
}

void writePosFile(std::ostream& stream, const std::vector<estimator::EpochSolution>& solutions,
                  const std::string& loss_name) {
  writePosFileHeader(stream, loss_name);
  for (const estimator::EpochSolution& solution : solutions) writePosFileRecord(stream, solution);
}

void countVehicleConstraints(const estimator::EpochSolution& solution, ReplaySummary* summary) {
  summary->wheel_speed_used += solution.wheel_speed_used ? 1 : 0;
  summary->non_holonomic_used += solution.non_holonomic_used ? 1 : 0;
  summary->vehicle_constrained_outage_keyframes +=
      solution.status_reason == estimator::StatusReason::kGnssOutageVehicleConstrained ? 1 : 0;
  if (std::isfinite(solution.odometer_scale)) summary->final_odometer_scale = solution.odometer_scale;
}

ReplaySummary summarizeReplay(const ReplayResult& result) {
  ReplaySummary summary;
  summary.outputs = result.solutions.size();
  std::vector<double> solve_times;
  for (const estimator::EpochSolution& solution : result.solutions) {
    summary.imu_time_offset_s = solution.imu_time_offset_s;
    summary.imu_time_offset_std_s = solution.imu_time_offset_std_s;
    summary.time_offset_acquisition = solution.time_offset_acquisition;
    summary.imu_mounting = solution.imu_mounting;
    summary.carrier_phases_used += static_cast<std::size_t>(solution.carrier_phases_used);
    summary.cycle_slips_detected += static_cast<std::size_t>(solution.cycle_slips_detected);
    countVehicleConstraints(solution, &summary);
    if (!solution.valid) continue;
    ++summary.valid;
    if (fused(solution) && solution.solve_time_s > 0.0) solve_times.push_back(solution.solve_time_s);
  }
  summary.solve_time_median_s = percentile(solve_times, 0.5);
  summary.solve_time_p99_s = percentile(solve_times, 0.99);
  return summary;
}

void writeReplayOutputs(const std::string& prefix, const ReplayResult& result, const std::string& loss_name,
                        bool residuals) {
  ReplayOutputWriter writer(prefix, loss_name, residuals);
  for (const estimator::EpochSolution& solution : result.solutions) writer.write(solution);
  writer.finish();
}

ReplayOutputWriter::ReplayOutputWriter(const std::string& prefix, const std::string& loss_name, bool residuals)
    : prefix_(prefix), with_residuals_(residuals) {
  pos_ = openForWriting(prefix + ".pos");
  writePosFileHeader(pos_, loss_name);
  status_ = openForWriting(prefix + "_status.csv");
  writeStatusCsvHeader(status_);
  csv_ = openForWriting(prefix + ".csv");
  eval::RfgoCsvColumns columns;
  columns.velocity = columns.attitude = columns.position_std = columns.integrity = true;
  csv_writer_ = std::make_unique<eval::RfgoCsvStreamWriter>(csv_, columns, std::nullopt);
  if (residuals) {
    residuals_ = openForWriting(prefix + "_residuals.csv");
    writeResidualsCsvHeader(residuals_);
  }
}

ReplayOutputWriter::~ReplayOutputWriter() = default;

void ReplayOutputWriter::write(const estimator::EpochSolution& solution) {
  ++outputs_;
  calibration_and_vehicle_.imu_time_offset_s = solution.imu_time_offset_s;
  calibration_and_vehicle_.imu_time_offset_std_s = solution.imu_time_offset_std_s;
  calibration_and_vehicle_.time_offset_acquisition = solution.time_offset_acquisition;
  calibration_and_vehicle_.imu_mounting = solution.imu_mounting;
  carrier_phases_used_ += static_cast<std::size_t>(solution.carrier_phases_used);
  cycle_slips_detected_ += static_cast<std::size_t>(solution.cycle_slips_detected);
  countVehicleConstraints(solution, &calibration_and_vehicle_);
  writeStatusCsvRow(status_, solution);
  if (with_residuals_) writeResidualsCsvRows(residuals_, solution);
  if (!solution.valid) return;
  ++valid_;
  if (fused(solution) && solution.solve_time_s > 0.0) fused_solve_times_s_.push_back(solution.solve_time_s);
  writePosFileRecord(pos_, solution);
  const eval::TrajectoryPoint point = toTrajectoryPoint(solution);
  csv_writer_->write(point);
  if (!tum_writer_) {
    tum_ = openForWriting(prefix_ + ".tum");
    tum_writer_ = std::make_unique<eval::TumStreamWriter>(tum_, solution.enu_origin);
  }
  tum_writer_->write(point);
}

ReplaySummary ReplayOutputWriter::finish() {
  csv_writer_->finish();
  for (std::ofstream* stream : {&pos_, &status_, &csv_, &residuals_, &tum_}) {
    if (!stream->is_open()) continue;
    stream->flush();
    if (!*stream) throw InputError(InputIssue{prefix_, 0, "", "writing an output file failed (disk full?)"});
    stream->close();
  }
  ReplaySummary summary = calibration_and_vehicle_;
  summary.outputs = outputs_;
  summary.valid = valid_;
  summary.carrier_phases_used = carrier_phases_used_;
  summary.cycle_slips_detected = cycle_slips_detected_;
  summary.solve_time_median_s = percentile(fused_solve_times_s_, 0.5);
  summary.solve_time_p99_s = percentile(fused_solve_times_s_, 0.99);
  return summary;
}

}  // namespace rfgo::app
