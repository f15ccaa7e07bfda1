#pragma once
/// @file replay_outputs.h
/// The files rfgo_replay writes from its solutions (formats in docs/formats.md):
///   PREFIX.csv (rfgo trajectory), PREFIX.pos (RTKLIB), PREFIX.tum, PREFIX_status.csv (one row per output)
///   and, on request, PREFIX_residuals.csv (every satellite of every epoch).
/// Every file but the solve_time_s column of the status file depends on the data only (offline replay is
/// deterministic: offline_replay.h).

#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <limits>
#include <string>
#include <vector>

#include "rfgo/app/offline_replay.h"
#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/eval/trajectory_writers.h"

namespace rfgo::app {

/// The header row of PREFIX_status.csv and one row of it (writeStatusCsv writes both).
void writeStatusCsvHeader(std::ostream& stream);
void writeStatusCsvRow(std::ostream& stream, const estimator::EpochSolution& solution);
/// The header of PREFIX_residuals.csv and the rows of one solution.
void writeResidualsCsvHeader(std::ostream& stream);
void writeResidualsCsvRows(std::ostream& stream, const estimator::EpochSolution& solution);
/// The .pos Q of a solution: 5 (single) for a GNSS-only fix, 7 (dead reckoning) when no GNSS went into it (an
/// outage bridged by the IMU and the vehicle constraints, a prediction to a missing epoch), else 4 (fused;
/// DEGRADED ones too: the status CSV has the state). RTKLIB has no class of its own for GNSS/INS fusion.
int posFileQuality(const estimator::EpochSolution& solution);
/// The header of the .pos file and the record of one solution (none for an invalid one).
void writePosFileHeader(std::ostream& stream, const std::string& loss_name);
void writePosFileRecord(std::ostream& stream, const estimator::EpochSolution& solution);

/// One row per solution: state, solve statistics, satellites, loss.
void writeStatusCsv(std::ostream& stream, const std::vector<estimator::EpochSolution>& solutions);

/// One row per satellite signal of every solution.
void writeResidualsCsv(std::ostream& stream, const std::vector<estimator::EpochSolution>& solutions);

/// The valid solutions as RTKLIB .pos records, Q from posFileQuality().
void writePosFile(std::ostream& stream, const std::vector<estimator::EpochSolution>& solutions,
                  const std::string& loss_name);

struct ReplaySummary {
  std::size_t outputs = 0, valid = 0;
  double solve_time_median_s = 0.0, solve_time_p99_s = 0.0;  ///< fused (RUNNING/DEGRADED) solves; NaN if none
  std::size_t carrier_phases_used = 0, cycle_slips_detected = 0;  ///< sums over the outputs (TDCP)
  /// The last output's IMU-GNSS offset [s], the acquisition's sigma [s] (NaN: none), what the start-up
  /// acquisition and the mounting check found (EpochSolution::time_offset_acquisition, imu_mounting).
  double imu_time_offset_s = 0.0;
  double imu_time_offset_std_s = std::numeric_limits<double>::quiet_NaN();
  std::string time_offset_acquisition, imu_mounting;
  /// Vehicle constraints: outputs with a wheel-speed / non-holonomic factor, keyframes placed in GNSS outages by
  /// them, and the last odometer scale reported (NaN without the wheel speed).
  std::size_t wheel_speed_used = 0, non_holonomic_used = 0, vehicle_constrained_outage_keyframes = 0;
  double final_odometer_scale = std::numeric_limits<double>::quiet_NaN();
};
ReplaySummary summarizeReplay(const ReplayResult& result);
/// Adds one output's vehicle-constraint counts to `summary`.
void countVehicleConstraints(const estimator::EpochSolution& solution, ReplaySummary* summary);

/// Writes the files of writeReplayOutputs() one solution at a time, so that a replay's memory does not grow
/// with its length (rfgo_replay streams: offline_replay.h, streamReplay). The rfgo CSV has the velocity,
/// attitude and position-std columns always (empty where a solution has none); the TUM file is in the
/// estimator's ENU frame (EpochSolution::enu_origin, fixed for a run), opened at the first valid solution.
class ReplayOutputWriter {
 public:
  /// Opens the files; throws rfgo::InputError when one cannot be written.
  ReplayOutputWriter(const std::string& prefix, const std::string& loss_name, bool residuals);
  ~ReplayOutputWriter();
  ReplayOutputWriter(const ReplayOutputWriter&) = delete;
  ReplayOutputWriter& operator=(const ReplayOutputWriter&) = delete;

  void write(const estimator::EpochSolution& solution);
  /// Flushes and closes the files; returns the summary of everything written.
  ReplaySummary finish();

 private:
  std::string prefix_;
  std::size_t carrier_phases_used_ = 0, cycle_slips_detected_ = 0;
  ReplaySummary calibration_and_vehicle_;  ///< the calibration fields of the last output, the vehicle counts
  std::ofstream pos_, status_, csv_, residuals_, tum_;
  bool with_residuals_;
  std::unique_ptr<eval::RfgoCsvStreamWriter> csv_writer_;
  std::unique_ptr<eval::TumStreamWriter> tum_writer_;
  std::size_t outputs_ = 0, valid_ = 0;
  std::vector<double> fused_solve_times_s_;  ///< 8 bytes per epoch, the one thing that grows (173 KB for 6 h at 1 Hz)
};

/// Writes PREFIX.csv, .pos, .tum (if any valid solution), _status.csv and, if `residuals`, _residuals.csv.
/// Throws rfgo::InputError when a file cannot be written.
void writeReplayOutputs(const std::string& prefix, const ReplayResult& result, const std::string& loss_name,
                        bool residuals);

}  // namespace rfgo::app
