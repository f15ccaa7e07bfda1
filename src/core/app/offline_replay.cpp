#include "rfgo/app/offline_replay.h"

#include <algorithm>
#include <optional>

#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/gnss/ubx/ubx_log_reader.h"
#include "rfgo/imu/imu_csv.h"
#include "rfgo/vehicle/wheel_speed_csv.h"

namespace rfgo::app {

namespace {
/// Ceres' own default for max_solver_time_in_seconds: in effect no wall-time limit.
constexpr double kNoWallTimeLimitS = 1e9;

/// The inputs, one at a time: next() returns false at the end.
template <typename T>
using Source = std::function<bool(T*)>;

/// Pushes epochs and IMU samples in GNSS-time order (an epoch before IMU samples of the same time) into one
/// sequencer, whose clock is the time of the newest input, and hands every output to `sink`. The IMU after the
/// last epoch (+ the lead) is not part of the run (a time window of a longer log): known once the epochs end.
void runSequenced(const Source<gnss::ObservationEpoch>& next_epoch, const Source<imu::ImuSample>& next_imu,
                  const std::vector<vehicle::WheelSpeedSample>& wheel_speed, std::size_t epochs_total, const gnss::NavigationData& navigation,
                  const estimator::EstimatorOptions& options, const ReplaySink& sink, const ReplayProgress& progress,
                  ReplayResult* result) {
  estimator::EpochSequencer sequencer(replayEstimatorOptions(options));
  sequencer.addNavigation(navigation);
  const auto collect = [&](std::vector<estimator::EpochSolution> released) {
    const std::size_t processed_before = result->epochs_processed;
    for (estimator::EpochSolution& solution : released) sink(std::move(solution));
    result->epochs_processed = sequencer.processedEpochs();
    if (progress && result->epochs_processed != processed_before) progress(result->epochs_processed, epochs_total);
  };
  std::optional<gnss::ObservationEpoch> epoch;
  std::optional<imu::ImuSample> sample;
  const auto refillEpoch = [&] {
    gnss::ObservationEpoch next;
    if (next_epoch(&next)) {
      epoch = std::move(next);
    } else {
      epoch.reset();
    }
  };
  const auto refillImu = [&] {
    imu::ImuSample next;
    if (next_imu(&next)) {
      sample = next;
    } else {
      sample.reset();
    }
  };
  refillEpoch();
  refillImu();
  // Wheel speed is pushed up to the time of each input before it (GNSS time after its offset).
  std::size_t next_wheel = 0;
  const double wheel_offset_s = options.vehicle.wheel_speed.time_offset_s;
  const auto pushWheelSpeedUpTo = [&](double time_s) {
    while (next_wheel < wheel_speed.size() && wheel_speed[next_wheel].time_s + wheel_offset_s <= time_s) {
      sequencer.addWheelSpeed(wheel_speed[next_wheel++]);
    }
  };
  double imu_end_s = -1e300;
  while (sample || epoch) {
    const double imu_time_s = sample ? sample->time_s + sequencer.imuTimeOffset() : 1e300;
    pushWheelSpeedUpTo(std::min(imu_time_s, epoch ? epoch->time.gpsSeconds() + options.gnss_time_offset_s : 1e300));
    if (epoch && epoch->time.gpsSeconds() + options.gnss_time_offset_s <= imu_time_s) {
      const double now_s = epoch->time.gpsSeconds() + options.gnss_time_offset_s;
      imu_end_s = std::max(imu_end_s, now_s + options.sequencer.imu_lead_s);
      ++result->epochs_in_file;
      sequencer.addEpoch(*epoch, now_s);
      refillEpoch();
      collect(sequencer.release(now_s));
    } else if (!epoch && imu_time_s > imu_end_s) {
      break;
    } else {
      sequencer.addImu(*sample);
      refillImu();
      collect(sequencer.release(imu_time_s));
    }
  }
  pushWheelSpeedUpTo(imu_end_s);
  collect(sequencer.flush());
  result->dropped_wheel_speed_samples = sequencer.droppedWheelSpeedSamples();
  result->gap_predictions = sequencer.predictions();
  result->dropped_imu_samples = sequencer.droppedImuSamples();
}

gnss::NavigationData readNavigation(const ReplayInputs& inputs, InputReport* navigation_report) {
  gnss::NavigationData navigation;
  for (const std::string& path : inputs.navigation_paths) {
    gnss::RinexNavigationReadResult read = gnss::readRinexNavigation(path);
    navigation.merge(read.data);
    navigation_report->issues.insert(navigation_report->issues.end(), read.report.issues.begin(), read.report.issues.end());
    navigation_report->skipped_records += read.report.skipped_records;
  }
  return navigation;
}

}  // namespace

estimator::EstimatorOptions replayEstimatorOptions(const estimator::EstimatorOptions& options) {
  estimator::EstimatorOptions replay = options;
  if (!options.solver.wall_time_budget_offline) replay.solver.max_solver_time_s = kNoWallTimeLimitS;
  return replay;
}

ReplayResult runReplay(const std::vector<gnss::ObservationEpoch>& epochs, const gnss::NavigationData& navigation,
                       const std::vector<imu::ImuSample>& imu_samples, const estimator::EstimatorOptions& options,
                       const ReplayProgress& progress, const std::vector<vehicle::WheelSpeedSample>& wheel_speed_samples) {
  ReplayResult result;
  result.imu_samples = imu_samples.size();
  result.wheel_speed_samples = wheel_speed_samples.size();
  result.solutions.reserve(epochs.size());
  std::size_t next_epoch = 0, next_imu = 0;
  runSequenced(
      [&](gnss::ObservationEpoch* epoch) {
        if (next_epoch >= epochs.size()) return false;
        *epoch = epochs[next_epoch++];
        return true;
      },
      [&](imu::ImuSample* sample) {
        if (next_imu >= imu_samples.size()) return false;
        *sample = imu_samples[next_imu++];
        return true;
      },
      wheel_speed_samples, epochs.size(), navigation, options,
      [&](estimator::EpochSolution&& solution) { result.solutions.push_back(std::move(solution)); }, progress, &result);
  result.epochs_in_file = epochs.size();
  return result;
}

ReplayResult streamReplay(const ReplayInputs& inputs, const estimator::EstimatorOptions& options,
                          const ReplaySink& sink, const ReplayProgress& progress) {
  ReplayResult result;
  gnss::NavigationData navigation = readNavigation(inputs, &result.navigation_report);
  const auto inRange = [&](const gnss::ObservationEpoch& epoch) {
    const double t = epoch.time.gpsSeconds();
    return t >= inputs.start_time_s && t <= inputs.end_time_s;
  };
  // A UBX log is decoded whole (its navigation data must be known from the first epoch, as a RINEX
  // navigation file's is); a RINEX observation file is streamed epoch by epoch.
  std::optional<gnss::ubx::UbxLogContent> ubx_log;
  std::optional<gnss::RinexObservationReader> observations;
  std::size_t next_ubx_epoch = 0;
  std::size_t epochs_total = 0;
  if (!inputs.ubx_path.empty()) {
    gnss::ubx::UbxLogReadOptions ubx_options;
    ubx_options.decoder = inputs.ubx_decoder;  // the `ubx` section
    ubx_log = gnss::ubx::readUbxLog(inputs.ubx_path, ubx_options);
    navigation.merge(ubx_log->navigation);
    for (const gnss::ObservationEpoch& epoch : ubx_log->epochs) epochs_total += inRange(epoch) ? 1 : 0;
  } else {
    if (progress) {
      gnss::RinexObservationReader counter(inputs.observation_path);
      gnss::ObservationEpoch epoch;
      while (counter.next(&epoch)) epochs_total += inRange(epoch) ? 1 : 0;
    }
    observations.emplace(inputs.observation_path);
  }
  imu::ImuCsvReader imu(inputs.imu_path);
  // An IMU file without a single good sample is an error, not a silent GNSS-only run.
  imu::ImuSample first_sample;
  const bool have_first_sample = imu.next(&first_sample);
  if (!have_first_sample) imu.requireSamples();
  bool first_pending = true;
  std::vector<vehicle::WheelSpeedSample> wheel_speed;
  if (!inputs.wheel_speed_path.empty()) {
    wheel_speed = vehicle::readWheelSpeedCsv(inputs.wheel_speed_path, &result.wheel_speed_report);
  }
  result.wheel_speed_samples = wheel_speed.size();
  runSequenced(
      [&](gnss::ObservationEpoch* epoch) {
        if (ubx_log) {
          while (next_ubx_epoch < ubx_log->epochs.size()) {
            *epoch = ubx_log->epochs[next_ubx_epoch++];
            if (inRange(*epoch)) return true;
          }
          return false;
        }
        while (observations->next(epoch)) {
          if (inRange(*epoch)) return true;
        }
        return false;
      },
      [&](imu::ImuSample* sample) {
        if (first_pending) {
          first_pending = false;
          *sample = first_sample;
          return true;
        }
        return imu.next(sample);
      },
      wheel_speed, epochs_total, navigation, options, sink, progress, &result);
  result.observation_report = ubx_log ? ubx_log->report : observations->report();
  result.imu_report = imu.report();
  result.imu_samples = imu.samplesRead();
  return result;
}

ReplayResult runReplay(const ReplayInputs& inputs, const estimator::EstimatorOptions& options,
                       const ReplayProgress& progress) {
  ReplayResult result;
  std::vector<estimator::EpochSolution> solutions;
  result = streamReplay(
      inputs, options, [&](estimator::EpochSolution&& solution) { solutions.push_back(std::move(solution)); }, progress);
  result.solutions = std::move(solutions);
  return result;
}

}  // namespace rfgo::app
