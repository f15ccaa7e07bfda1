// A bad satellite only ever excludes itself. The simulated open-sky drive with faults in the
// broadcast ephemerides: a NaN mean anomaly arriving while running, a valid-looking but wrong orbit arriving
// while running, garbage ephemerides (sqrt(A) = 1e5, NaN M0) at start-up; and a solve that does not converge
// is reported DEGRADED, never RUNNING.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <limits>

#include "rfgo/app/configuration_loader.h"
#include "rfgo/estimator/sliding_window_estimator.h"
#include "simulated_drive.h"

namespace rfgo::estimator {
namespace {

constexpr double kImuLeadS = 0.05;  // IMU samples just past the epoch are given before it, as the sequencer does

const test::SimulatedDrive& openSky() {
  static const test::SimulatedDrive drive = test::simulateDrive("open_sky");
  return drive;
}

EstimatorOptions driveOptions() {
  EstimatorOptions options =
      app::loadRfgoConfiguration((std::filesystem::path(RFGO_SOURCE_DIR) / "config" / "sim_drive.yaml").string())
          .estimator;
  // The iteration limit only, as offline replays: under a sanitizer's slowdown the live 0.1 s budget cut the
  // solves short and made them DEGRADED (scripts/sanitize.sh).
  options.solver.max_solver_time_s = 1e9;
  return options;
}

struct FaultRun {
  std::vector<EpochSolution> solutions;
  double max_horizontal_error_after_m = 0.0;  ///< over the fused epochs from `fault_time` on
  int fused_after = 0;
};

/// Runs the first `duration_s` of the drive; `before_epoch` may inject faults before each epoch is processed.
FaultRun runDrive(const test::SimulatedDrive& drive, const EstimatorOptions& options, double duration_s,
                  const gnss::NavigationData& navigation, double fault_after_s,
                  const std::function<void(SlidingWindowEstimator&, const gnss::GnssTime&)>& before_epoch = {}) {
  SlidingWindowEstimator estimator(options);
  estimator.addNavigation(navigation);
  FaultRun run;
  std::size_t next_imu = 0;
  const double start_s = drive.epochs.front().time.gpsSeconds();
  for (const gnss::ObservationEpoch& epoch : drive.epochs) {
    const double t = epoch.time.gpsSeconds();
    if (t - start_s > duration_s) break;
    while (next_imu < drive.imu.size() && drive.imu[next_imu].time_s <= t + kImuLeadS) estimator.addImuSample(drive.imu[next_imu++]);
    if (before_epoch) before_epoch(estimator, epoch.time);
    EpochSolution solution = estimator.processEpoch(epoch);
    if (t - start_s >= fault_after_s && solution.valid && !solution.gnss_only) {
      const Eigen::Vector3d error = drive.errorEnu(solution);
      run.max_horizontal_error_after_m = std::max(run.max_horizontal_error_after_m, error.head<2>().norm());
      ++run.fused_after;
    }
    run.solutions.push_back(std::move(solution));
  }
  return run;
}

/// The ephemeris in force for `satellite` at `time` (nearest toe) in the drive's navigation data.
gnss::KeplerEphemeris ephemerisInForce(const gnss::NavigationData& navigation, const gnss::SatelliteId& satellite,
                                       const gnss::GnssTime& time) {
  const gnss::KeplerEphemeris* best = nullptr;
  for (const gnss::KeplerEphemeris& eph : navigation.kepler) {
    if (eph.satellite == satellite && (!best || std::abs(time - eph.toe) < std::abs(time - best->toe))) best = &eph;
  }
  EXPECT_NE(best, nullptr);
  return best ? *best : gnss::KeplerEphemeris{};
}

/// A GPS satellite used in the solution (the one with the highest elevation, so it matters).
gnss::SatelliteId usedGpsSatellite(const EpochSolution& solution) {
  gnss::SatelliteId chosen;
  double elevation = -1.0;
  for (const SatelliteResidualReport& report : solution.residuals) {
    if (report.usage == SignalUsage::kUsed && report.satellite.constellation == gnss::Constellation::kGps &&
        report.elevation_rad > elevation) {
      chosen = report.satellite;
      elevation = report.elevation_rad;
    }
  }
  return chosen;
}

const SatelliteResidualReport* reportOf(const EpochSolution& solution, const gnss::SatelliteId& satellite) {
  for (const SatelliteResidualReport& report : solution.residuals) {
    if (report.satellite == satellite) return &report;
  }
  return nullptr;
}

constexpr double kDurationS = 180.0;
constexpr double kFaultAtS = 90.0;  // after the 30 s stop, the alignment and the first straight

const FaultRun& cleanRun() {
  static const FaultRun run = runDrive(openSky(), driveOptions(), kDurationS, openSky().navigation, kFaultAtS);
  return run;
}
double cleanMaxError() { return cleanRun().max_horizontal_error_after_m; }

TEST(EphemerisFaults, NanMeanAnomalyArrivingWhileRunningIsRefusedAndChangesNothing) {
  const test::SimulatedDrive& drive = openSky();
  ASSERT_FALSE(drive.epochs.empty());
  gnss::SatelliteId victim;
  std::string problems;
  bool refused = false;
  const FaultRun run = runDrive(drive, driveOptions(), kDurationS, drive.navigation, kFaultAtS,
                                [&](SlidingWindowEstimator& estimator, const gnss::GnssTime& time) {
    if (refused || time.gpsSeconds() - drive.epochs.front().time.gpsSeconds() < kFaultAtS) return;
    ASSERT_FALSE(estimator.state() == EstimatorState::kAligning);
    // The newest upload of a satellite in use: same toe, a new IODE, transmitted now, M0 = NaN.
    victim = gnss::SatelliteId{gnss::Constellation::kGps, 0};
    for (const gnss::KeplerEphemeris& eph : drive.navigation.kepler) {
      if (eph.satellite.constellation == gnss::Constellation::kGps) {
        victim = eph.satellite;
        break;
      }
    }
    gnss::KeplerEphemeris bad = ephemerisInForce(drive.navigation, victim, time);
    bad.iode = bad.iodc = (bad.iode + 1) % 256;
    bad.transmission_time = time;
    bad.mean_anomaly_rad = std::numeric_limits<double>::quiet_NaN();
    refused = !estimator.addEphemeris(bad, &problems);
    EXPECT_EQ(estimator.ephemerides().invalidEphemerisCount(), 1u);
  });
  EXPECT_TRUE(refused);
  EXPECT_NE(problems.find("mean_anomaly_rad: not finite"), std::string::npos) << problems;
  std::printf("NaN M0 of %s while running: max 2D error after %.3f m (clean run %.3f m) over %d epochs\n",
              victim.toString().c_str(), run.max_horizontal_error_after_m, cleanMaxError(), run.fused_after);
  EXPECT_GT(run.fused_after, static_cast<int>(kDurationS - kFaultAtS) - 5);
  EXPECT_LT(run.max_horizontal_error_after_m, cleanMaxError() + 0.5);
  EXPECT_EQ(run.solutions.back().state, EstimatorState::kRunning) << run.solutions.back().state_reason;
}

TEST(EphemerisFaults, WrongOrbitArrivingWhileRunningExcludesOnlyThatSatellite) {
  const test::SimulatedDrive& drive = openSky();
  ASSERT_FALSE(drive.epochs.empty());
  gnss::SatelliteId victim;
  const FaultRun& run = cleanRun();
  // The victim is the highest GPS satellite in use at the fault time in the clean run: its orbit moved 26 km along-track
  // (M0 + 1e-3 rad), every field still in range, so only the residual test can catch it.
  const EpochSolution* at_fault = nullptr;
  for (const EpochSolution& solution : run.solutions) {
    if (solution.time.gpsSeconds() - drive.epochs.front().time.gpsSeconds() >= kFaultAtS) {
      at_fault = &solution;
      break;
    }
  }
  ASSERT_NE(at_fault, nullptr);
  victim = usedGpsSatellite(*at_fault);
  ASSERT_GT(victim.prn, 0);
  bool added = false;
  const FaultRun faulty = runDrive(drive, driveOptions(), kDurationS, drive.navigation, kFaultAtS,
                                   [&](SlidingWindowEstimator& estimator, const gnss::GnssTime& time) {
    if (added || time.gpsSeconds() - drive.epochs.front().time.gpsSeconds() < kFaultAtS) return;
    gnss::KeplerEphemeris wrong = ephemerisInForce(drive.navigation, victim, time);
    wrong.iode = wrong.iodc = (wrong.iode + 1) % 256;
    wrong.transmission_time = time;
    wrong.mean_anomaly_rad += 1e-3;
    added = estimator.addEphemeris(wrong);
  });
  ASSERT_TRUE(added);
  int excluded = 0, considered = 0, others_rejected = 0;
  for (const EpochSolution& solution : faulty.solutions) {
    if (solution.time.gpsSeconds() - drive.epochs.front().time.gpsSeconds() < kFaultAtS || solution.gnss_only) continue;
    const SatelliteResidualReport* report = reportOf(solution, victim);
    if (!report) continue;
    ++considered;
    const bool out = report->usage == SignalUsage::kRejected || (report->usage == SignalUsage::kUsed && report->robust_weight < 0.05);
    if (out) ++excluded;
    for (const SatelliteResidualReport& other : solution.residuals) {
      if (other.satellite != victim && other.usage == SignalUsage::kRejected) ++others_rejected;
    }
  }
  std::printf("wrong orbit of %s while running: excluded at %d of %d epochs, other satellites rejected %d times, "
              "max 2D error after %.3f m (clean run %.3f m)\n",
              victim.toString().c_str(), excluded, considered, others_rejected, faulty.max_horizontal_error_after_m,
              cleanMaxError());
  EXPECT_GT(considered, 50);
  EXPECT_EQ(excluded, considered);
  EXPECT_EQ(others_rejected, 0);
  EXPECT_LT(faulty.max_horizontal_error_after_m, cleanMaxError() + 0.5);
  EXPECT_EQ(faulty.solutions.back().state, EstimatorState::kRunning) << faulty.solutions.back().state_reason;
}

TEST(EphemerisFaults, GarbageEphemeridesAtStartUpStillGiveAFix) {
  const test::SimulatedDrive& drive = openSky();
  ASSERT_FALSE(drive.epochs.empty());
  gnss::NavigationData navigation = drive.navigation;
  // The highest GPS satellite at alignment gets sqrt(A) = 1e5, the first other GPS satellite NaN M0.
  const int huge_prn = usedGpsSatellite(cleanRun().solutions.at(40)).prn;
  int nan_prn = 0;
  for (gnss::KeplerEphemeris& eph : navigation.kepler) {
    if (eph.satellite.constellation != gnss::Constellation::kGps) continue;
    if (eph.satellite.prn == huge_prn) eph.sqrt_semi_major_axis_sqrt_m = 1e5;
    if (eph.satellite.prn != huge_prn && nan_prn == 0) nan_prn = eph.satellite.prn;
    if (eph.satellite.prn == nan_prn) eph.mean_anomaly_rad = std::numeric_limits<double>::quiet_NaN();
  }
  const FaultRun run = runDrive(drive, driveOptions(), kDurationS, navigation, kFaultAtS);
  int running = 0;
  bool reported_invalid = false;
  for (const EpochSolution& solution : run.solutions) {
    if (solution.state == EstimatorState::kRunning) ++running;
    for (const SatelliteResidualReport& report : solution.residuals) {
      if (report.satellite.constellation == gnss::Constellation::kGps && report.satellite.prn == huge_prn) {
        EXPECT_NE(report.usage, SignalUsage::kUsed);
        reported_invalid = reported_invalid || report.reason == "invalid ephemeris";
      }
    }
  }
  std::printf("sqrt(A) = 1e5 on G%02d and NaN M0 on G%02d from the start: %d RUNNING epochs of %zu, max 2D error "
              "after %.0f s %.3f m\n", huge_prn, nan_prn, running, run.solutions.size(), kFaultAtS,
              run.max_horizontal_error_after_m);
  EXPECT_TRUE(reported_invalid);
  EXPECT_GT(running, static_cast<int>(kDurationS) - 40);
  EXPECT_LT(run.max_horizontal_error_after_m, cleanMaxError() + 0.5);
}

TEST(EphemerisFaults, SolveThatDidNotConvergeIsDegradedNotRunning) {
  EstimatorOptions options = driveOptions();
  options.solver.max_iterations = 1;
  const FaultRun run = runDrive(openSky(), options, 60.0, openSky().navigation, 0.0);
  int not_converged = 0, default_not_converged = 0;
  for (const EpochSolution& solution : cleanRun().solutions) default_not_converged += solution.iterations > 0 && !solution.converged;
  std::printf("default solver options: %d of %zu epochs not converged\n", default_not_converged, cleanRun().solutions.size());
  for (const EpochSolution& solution : run.solutions) {
    if (solution.iterations == 0 || solution.converged) continue;
    ++not_converged;
    EXPECT_EQ(solution.state, EstimatorState::kDegraded) << solution.state_reason;
    EXPECT_EQ(solution.status_reason, StatusReason::kSolveNotConverged);
    EXPECT_NE(solution.state_reason.find("solve did not converge"), std::string::npos) << solution.state_reason;
  }
  std::printf("max_iterations 1: %d epochs not converged, all DEGRADED\n", not_converged);
  EXPECT_GT(not_converged, 0);
}

}  // namespace
}  // namespace rfgo::estimator
