#pragma once
/// @file offline_replay.h
/// Runs the estimator over recorded files with the same sequencing as the node
/// (estimator::EpochSequencer): IMU samples, wheel-speed samples and GNSS epochs are pushed in time order, the sequencer's
/// clock is the data time of the newest input (never wall time), and the end of input flushes. A run ends
/// at its last epoch: IMU samples past it (+ the lead) are not pushed, so no IMU-only outputs trail it.
///
/// Determinism: offline, the solver stops on its iteration limit only (solver.max_iterations); the wall-time
/// budget solver.max_solver_time_s, which keeps the node real-time, would make the result depend on the
/// machine's load. solver.wall_time_budget_offline = true applies it as the node does (to reproduce a
/// live run's time-limited solves).

#include <functional>
#include <string>
#include <vector>

#include "rfgo/common/input_error.h"
#include "rfgo/estimator/epoch_sequencer.h"
#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/gnss/ephemeris.h"
#include "rfgo/gnss/observation.h"
#include "rfgo/gnss/ubx/ubx_stream_decoder.h"
#include "rfgo/imu/imu_sample.h"
#include "rfgo/vehicle/wheel_speed.h"

namespace rfgo::app {

struct ReplayInputs {
  std::string observation_path;                ///< RINEX observation file
  std::vector<std::string> navigation_paths;   ///< RINEX navigation files (merged)
  std::string ubx_path;  ///< u-blox UBX log: when set, its epochs replace observation_path and its ephemerides join the NAV files
  gnss::ubx::UbxStreamDecoderOptions ubx_decoder;  ///< how ubx_path is decoded (the configuration's `ubx` section)
  std::string imu_path;                        ///< rfgo IMU CSV (imu/imu_csv.h); stamps + imu_time_offset_s = GPST
  /// rfgo wheel-speed CSV (vehicle/wheel_speed_csv.h), optional; stamps + vehicle.wheel_speed.time_offset_s = GPST.
  std::string wheel_speed_path;
  double start_time_s = -1e300;                ///< GPST seconds: epochs before are skipped
  double end_time_s = 1e300;                   ///< GPST seconds: epochs after are skipped
};

struct ReplayResult {
  std::vector<estimator::EpochSolution> solutions;   ///< in output order: epochs and gap predictions (empty
                                                     ///< when streamed to a ReplaySink)
  InputReport observation_report, navigation_report, imu_report, wheel_speed_report;
  std::size_t epochs_in_file = 0;
  std::size_t imu_samples = 0;           ///< good IMU samples read (out-of-order rows are skipped: imu_report)
  std::size_t epochs_processed = 0;       ///< GNSS epochs run through the estimator
  std::size_t gap_predictions = 0;        ///< IMU-only outputs on the epoch grid across GNSS gaps
  std::size_t dropped_imu_samples = 0;    ///< out of order or duplicate
  std::size_t wheel_speed_samples = 0;    ///< good wheel-speed samples read
  std::size_t dropped_wheel_speed_samples = 0;  ///< refused by the sequencer (not after the newest one)
};

/// Called after every processed epoch with (epochs done, epochs total), e.g. for a progress bar.
using ReplayProgress = std::function<void(std::size_t, std::size_t)>;

/// Receives every output of a replay, in output order, as soon as it is released.
using ReplaySink = std::function<void(estimator::EpochSolution&&)>;

/// Reads the inputs and runs one estimator over them. Throws rfgo::InputError when a file cannot be read
/// (also an IMU file without a single good sample).
ReplayResult runReplay(const ReplayInputs& inputs, const estimator::EstimatorOptions& options,
                       const ReplayProgress& progress = {});

/// The same, streaming: the observation and IMU files are read epoch by epoch and sample by sample and every
/// output goes to `sink` (ReplayResult::solutions stays empty), so memory does not grow with the data's length.
/// The progress total is counted in a first pass over the observation file.
ReplayResult streamReplay(const ReplayInputs& inputs, const estimator::EstimatorOptions& options,
                          const ReplaySink& sink, const ReplayProgress& progress = {});

/// The same on data already in memory (IMU and wheel-speed stamps as recorded: the offsets of `options` are
/// applied).
ReplayResult runReplay(const std::vector<gnss::ObservationEpoch>& epochs, const gnss::NavigationData& navigation,
                       const std::vector<imu::ImuSample>& imu_samples, const estimator::EstimatorOptions& options,
                       const ReplayProgress& progress = {},
                       const std::vector<vehicle::WheelSpeedSample>& wheel_speed_samples = {});

/// The estimator options the replay runs with: `options` without the wall-time budget unless
/// solver.wall_time_budget_offline asks for it.
estimator::EstimatorOptions replayEstimatorOptions(const estimator::EstimatorOptions& options);

}  // namespace rfgo::app
