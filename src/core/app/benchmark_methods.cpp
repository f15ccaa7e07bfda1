#include "rfgo/app/benchmark_methods.h"

#include <chrono>
#include <ctime>
#include <memory>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "rfgo/app/offline_replay.h"
#include "rfgo/baselines/baseline_replay.h"
#include "rfgo/baselines/batch_factor_graph.h"
#include "rfgo/eval/rtklib_pos.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/spp.h"

namespace rfgo::app {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// CPU time of the calling thread [s]: the per-epoch cost without the waits of a loaded, shared machine
/// (every method runs single-threaded: solver.threads = 1 unless configured otherwise).
double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

/// Wraps `progress` so that it also records the thread CPU time between consecutive epochs into `times`.
MethodProgress timedProgress(std::vector<double>* times, const MethodProgress& progress) {
  auto last = std::make_shared<double>(threadCpuSeconds());
  return [times, progress, last](std::size_t done, std::size_t total) {
    const double now = threadCpuSeconds();
    times->push_back(now - *last);
    *last = now;
    if (progress) progress(done, total);
  };
}

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

MethodRun runWls(const BenchmarkData& data, const estimator::EstimatorOptions& options, MethodRun run,
                 const MethodProgress& progress) {
  gnss::EphemerisStore store(options.ephemeris);
  store.add(data.navigation);
  gnss::SppOptions spp = options.spp;
  spp.irls_kernel = gnss::SppRobustKernel::kNone;  // the paper's WLS: no IRLS, no RAIM
  spp.enable_raim_fde = false;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  bool have_previous = false;
  std::optional<geodesy::LocalEnuFrame> frame;
  const auto started_all = Clock::now();
  for (std::size_t e = 0; e < data.epochs.size(); ++e) {
    const gnss::ObservationEpoch& epoch = data.epochs[e];
    const double started = threadCpuSeconds();
    gnss::SppSolution fix = gnss::solveSpp(epoch, store, spp, have_previous ? &previous : nullptr);
    if (!fix.valid && have_previous) fix = gnss::solveSpp(epoch, store, spp, nullptr);
    run.epoch_time_s.push_back(threadCpuSeconds() - started);
    estimator::EpochSolution solution;
    solution.time = epoch.time;
    solution.satellites_received = static_cast<int>(epoch.satellites.size());
    solution.loss_name = "wls";
    if (fix.valid) {
      if (!frame) frame.emplace(fix.position_ecef_m);
      previous = fix.position_ecef_m;
      have_previous = true;
      solution.valid = true;
      solution.gnss_only = true;
      solution.position_ecef_m = fix.position_ecef_m;
      solution.position_geodetic = geodesy::ecefToGeodetic(fix.position_ecef_m);
      solution.position_enu_m = frame->ecefToEnu(fix.position_ecef_m);
      solution.enu_origin = frame->originGeodetic();
      if (fix.velocity_valid) solution.velocity_enu_m_per_s = frame->rotateEcefToEnu(fix.velocity_ecef_m_per_s);
      solution.satellites_used = fix.satellites_used;
    }
    run.solutions.push_back(solution);
    if (progress) progress(e + 1, data.epochs.size());
  }
  run.total_time_s = secondsSince(started_all);
  return run;
}

MethodRun runRtklib(const BenchmarkData& data, const estimator::EstimatorOptions& options, MethodRun run,
                    const std::string& work_directory) {
  const std::string executable = "/usr/bin/rnx2rtkp";
  if (!std::filesystem::exists(executable)) {
    run.note = "rnx2rtkp not installed";
    return run;
  }
  if (data.observation_path.empty()) {
    run.note = "RTKLIB needs RINEX observations (a UBX log was given; rfgo_ubx2rinex converts it)";
    return run;
  }
  std::string systems;
  for (int c = 0; c < gnss::kConstellationCount; ++c) {
    if (!options.spp.measurement.enabled_constellations[c]) continue;
    systems += std::string(systems.empty() ? "" : ",") + gnss::constellationLetter(static_cast<gnss::Constellation>(c));
  }
  const std::string output = (std::filesystem::path(work_directory) / "rtklib_spp.pos").string();
  std::string command = executable + " -p 0 -m " + std::to_string(geodesy::radToDeg(options.spp.measurement.elevation_mask_rad)) +
                        " -sys " + systems + " -o " + shellQuote(output) + " " + shellQuote(data.observation_path);
  for (const std::string& nav : data.navigation_paths) command += " " + shellQuote(nav);
  command += " >/dev/null 2>&1";
  const auto started = Clock::now();
  const int status = std::system(command.c_str());
  run.total_time_s = secondsSince(started);
  if (status != 0) {
    run.note = "rnx2rtkp failed (" + command + ")";
    return run;
  }
  const eval::RtklibPosFile file = eval::readRtklibPos(output);
  const double first_s = data.epochs.empty() ? 0.0 : data.epochs.front().time.gpsSeconds() - 0.5;
  const double last_s = data.epochs.empty() ? 0.0 : data.epochs.back().time.gpsSeconds() + 0.5;
  for (const eval::RtklibPosRecord& record : file.records) {
    if (record.time.gpsSeconds() < first_s || record.time.gpsSeconds() > last_s) continue;
    estimator::EpochSolution solution;
    solution.time = record.time;
    solution.valid = true;
    solution.gnss_only = true;
    solution.position_geodetic = {geodesy::degToRad(record.latitude_deg), geodesy::degToRad(record.longitude_deg), record.height_m};
    solution.position_ecef_m = geodesy::geodeticToEcef(solution.position_geodetic);
    solution.enu_origin = solution.position_geodetic;
    solution.satellites_used = record.satellites;
    solution.loss_name = "rtklib_spp";
    run.solutions.push_back(solution);
  }
  // The whole file is processed: the time per epoch of the file (rnx2rtkp has no per-epoch timing).
  const std::size_t epochs = std::max<std::size_t>(1, file.records.size());
  run.epoch_time_s.assign(run.solutions.size(), run.total_time_s / static_cast<double>(epochs));
  run.note = "rnx2rtkp -p 0 (single), -sys " + systems + "; time per epoch = process time / solutions of the whole file";
  return run;
}

}  // namespace

estimator::EstimatorOptions methodOptions(const BenchmarkMethod& method, const estimator::EstimatorOptions& options) {
  estimator::EstimatorOptions result = options;
  result.pseudorange_loss = robust::makeKernelOptions(method.loss, method.alpha, method.scale, options.pseudorange_loss.barron_scaling);
  result.adaptive_shape.enabled = method.adaptive;
  if (method.adaptive) result.adaptive_shape.method = method.adaptive_method;
  if (method.window_size > 0) result.window_size = method.window_size;
  result.carrier_phase.enabled = method.carrier_phase;
  result.vehicle.non_holonomic.enabled = method.non_holonomic;
  result.vehicle.wheel_speed.enabled = method.wheel_speed;
  return result;
}

std::vector<BenchmarkMethod> vehicleMethods(const estimator::EstimatorOptions& options) {
  const double c = options.pseudorange_loss.scale;
  const double alpha = options.pseudorange_loss.alpha;
  const auto fixed = estimator::AdaptiveShapeOptions::Method::kTruncatedLikelihood;  // not adaptive: unused
  return {{"RFGO+NHC", MethodKind::kSlidingWindow, "barron", alpha, c, false, 0, false, fixed, true, false},
          {"RFGO+wheel+NHC", MethodKind::kSlidingWindow, "barron", alpha, c, false, 0, false, fixed, true, true}};
}

std::vector<BenchmarkMethod> paperMethods(const estimator::EstimatorOptions& options, bool with_batch) {
  const double c = options.pseudorange_loss.scale;
  const double alpha = options.pseudorange_loss.alpha;
  std::vector<BenchmarkMethod> methods = {
      {"WLS", MethodKind::kWls, "l2", 2.0, c},
      {"RTKLIB SPP", MethodKind::kRtklibSpp, "l2", 2.0, c},
      {"EKF", MethodKind::kEkf, "l2", 2.0, c},
      {"EKF-Barron", MethodKind::kEkf, "barron", alpha, c},
      {"LC FGO", MethodKind::kLooselyCoupled, "l2", 2.0, c},
      {"LC RFGO", MethodKind::kLooselyCoupled, "barron", alpha, c},
      {"SFGO", MethodKind::kSlidingWindow, "l2", 2.0, c},
      {"FGO-Huber", MethodKind::kSlidingWindow, "huber", 2.0, c},
      {"FGO-Cauchy", MethodKind::kSlidingWindow, "cauchy", 2.0, c},
      {"FGO-Tukey", MethodKind::kSlidingWindow, "tukey", 2.0, c},
      {"RFGO", MethodKind::kSlidingWindow, "barron", alpha, c},
      {"RFGO adaptive", MethodKind::kSlidingWindow, "barron", alpha, c, true},
      {"RFGO mixture", MethodKind::kSlidingWindow, "barron", alpha, c, true, 0, false,
       estimator::AdaptiveShapeOptions::Method::kScaleMixture},
      {"SFGO N=10", MethodKind::kSlidingWindow, "l2", 2.0, c, false, 10},
      {"RFGO N=10", MethodKind::kSlidingWindow, "barron", alpha, c, false, 10},
      {"SFGO+TDCP", MethodKind::kSlidingWindow, "l2", 2.0, c, false, 0, true},
      {"RFGO+TDCP", MethodKind::kSlidingWindow, "barron", alpha, c, false, 0, true},
  };
  if (with_batch) {
    methods.push_back({"batch SFGO", MethodKind::kBatch, "l2", 2.0, c});
    methods.push_back({"batch RFGO", MethodKind::kBatch, "barron", alpha, c});
  }
  return methods;
}

MethodRun runMethod(const BenchmarkMethod& method, const BenchmarkData& data, const estimator::EstimatorOptions& options,
                    const baselines::BaselineOptions& baseline_options, const MethodRun* initial,
                    const std::string& work_directory, const MethodProgress& progress) {
  MethodRun run;
  run.method = method;
  const estimator::EstimatorOptions method_options = methodOptions(method, options);
  switch (method.kind) {
    case MethodKind::kWls:
      return runWls(data, options, std::move(run), progress);
    case MethodKind::kRtklibSpp:
      return runRtklib(data, options, std::move(run), work_directory);
    case MethodKind::kEkf: {
      baselines::EkfOptions ekf = baseline_options.ekf;
      ekf.robust = method.loss != "l2";  // the row decides (EKF or EKF-Barron)
      const auto started = Clock::now();
      baselines::BaselineRun baseline = baselines::runEkf(data.epochs, data.navigation, data.imu_samples, method_options, ekf,
                                                          timedProgress(&run.epoch_time_s, progress));
      run.total_time_s = secondsSince(started);
      run.solutions = std::move(baseline.solutions);
      return run;
    }
    case MethodKind::kSlidingWindow:
    case MethodKind::kLooselyCoupled: {
      estimator::EstimatorOptions window_options = method_options;
      window_options.loosely_coupled.enabled = method.kind == MethodKind::kLooselyCoupled;
      const auto started = Clock::now();
      ReplayResult replay = runReplay(data.epochs, data.navigation, data.imu_samples, window_options,
                                      timedProgress(&run.epoch_time_s, progress),
                                      method.wheel_speed ? data.wheel_speed : std::vector<vehicle::WheelSpeedSample>{});
      run.total_time_s = secondsSince(started);
      run.solutions = std::move(replay.solutions);
      return run;
    }
    case MethodKind::kBatch: {
      if (!initial) throw std::runtime_error(method.name + " needs the SFGO run as its initial trajectory");
      const baselines::BatchOptions batch = baseline_options.batch;
      const auto started = Clock::now();
      const double cpu_started = threadCpuSeconds();
      baselines::BatchResult result =
          baselines::solveBatch(data.epochs, data.navigation, data.imu_samples, initial->solutions, method_options, batch);
      const double cpu_s = threadCpuSeconds() - cpu_started;
      run.total_time_s = secondsSince(started);
      run.solutions = std::move(result.solutions);
      const double per_epoch = cpu_s / static_cast<double>(std::max<std::size_t>(1, result.nodes));
      run.epoch_time_s.assign(result.nodes, per_epoch);
      run.note = result.summary;
      if (progress) progress(data.epochs.size(), data.epochs.size());
      return run;
    }
  }
  return run;
}

}  // namespace rfgo::app
