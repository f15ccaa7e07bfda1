// Time-differenced carrier phase on the simulated urban canyon (rfgo_sim at test time, nothing stored): TDCP
// against pseudoranges and Dopplers alone, cycle slips at about one per satellite per 30 s against a drive
// without slips, and slips the loss-of-lock bit does not flag, which the Doppler check must catch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "rfgo/app/configuration_loader.h"
#include "rfgo/app/offline_replay.h"
#include "rfgo/app/solution_trajectory.h"
#include "rfgo/eval/error_metrics.h"
#include "rfgo/eval/trajectory_io.h"
#include "scenario_variant.h"
#include "simulated_replay.h"
#include "test_support.h"

namespace rfgo::estimator {
namespace {
namespace fs = std::filesystem;

// config/sim/urban_canyon.yaml under another name, with the given `gnss.carrier_phase` keys.
test::SimulatedDataset urbanCanyonWith(const std::string& name, const std::map<std::string, double>& carrier_phase) {
  return test::simulateVariant("urban_canyon", name, [&carrier_phase](YAML::Node& scenario) {
    for (const auto& [key, value] : carrier_phase) scenario["gnss"]["carrier_phase"][key] = value;
  }).first;
}

struct ScenarioRun {
  eval::MethodMetrics metrics;
  app::ReplayResult replay;
};

ScenarioRun replay(const test::SimulatedDataset& dataset, bool carrier_phase) {
  EstimatorOptions options = test::simulatedDriveOptions();
  options.carrier_phase.enabled = carrier_phase;
  ScenarioRun run;
  run.replay = app::runReplay(test::replayInputsOf(dataset), options);
  run.metrics = eval::computeMetrics("run", test::matchToTruth(dataset, run.replay.solutions));
  return run;
}

// The unflagged slips of at least `minimum_cycles` in gnss_truth.csv: (receiver tow in ms, satellite).
std::vector<std::pair<long long, std::string>> unflaggedSlips(const fs::path& gnss_truth, int minimum_cycles) {
  std::vector<std::pair<long long, std::string>> slips;
  for (const std::map<std::string, std::string>& row : test::readCsvRecords(gnss_truth)) {
    const auto slip_field = row.find("slip_cycles");
    if (slip_field == row.end() || slip_field->second.empty()) continue;
    const int slip = std::stoi(slip_field->second);
    const int flags = std::stoi(row.at("loss_of_lock_flags"));
    if (std::abs(slip) >= minimum_cycles && (flags & 1) == 0) {
      slips.emplace_back(std::llround(std::stod(row.at("gps_tow_s")) * 1000.0), row.at("satellite"));
    }
  }
  return slips;
}

TEST(CarrierPhaseScenarios, SlipsInTheUrbanCanyonAreDetectedAndCostLittle) {
  // Slip-free: no slip, no half cycle. Slips: one per satellite per 30 s, half of the NLOS entries, a quarter of
  // them without the loss-of-lock bit; half-cycle ambiguities on 30 % of the locks.
  const test::SimulatedDataset clean = urbanCanyonWith(
      "urban_canyon_no_slips", {{"cycle_slip_rate_per_s", 0.0}, {"nlos_entry_slip_probability", 0.0},
                                {"half_cycle_probability", 0.0}});
  const test::SimulatedDataset slipping = urbanCanyonWith(
      "urban_canyon_slips", {{"cycle_slip_rate_per_s", 0.0333}, {"nlos_entry_slip_probability", 0.5},
                             {"unflagged_slip_fraction", 0.25}, {"half_cycle_probability", 0.3}});
  ASSERT_TRUE(clean.ok()) << clean.describe();
  ASSERT_TRUE(slipping.ok()) << slipping.describe();
  const ScenarioRun without = replay(slipping, false);
  const ScenarioRun slip_free = replay(clean, true);
  const ScenarioRun with_slips = replay(slipping, true);
  int used = 0, detected = 0;
  for (const EpochSolution& solution : with_slips.replay.solutions) {
    used += solution.carrier_phases_used;
    detected += solution.cycle_slips_detected;
  }
  std::printf("urban_canyon 2D RMSE: without TDCP %.3f m, TDCP slip-free %.3f m, TDCP with slips %.3f m (ratio %.3f); "
              "%d TDCP factors, %d slips detected\n",
              without.metrics.horizontal.rmse_m, slip_free.metrics.horizontal.rmse_m, with_slips.metrics.horizontal.rmse_m,
              with_slips.metrics.horizontal.rmse_m / slip_free.metrics.horizontal.rmse_m, used, detected);
  EXPECT_GT(used, 2000);
  EXPECT_GT(detected, 100);
  EXPECT_LE(with_slips.metrics.horizontal.rmse_m, 1.10 * slip_free.metrics.horizontal.rmse_m);
  EXPECT_LT(with_slips.metrics.horizontal.rmse_m, without.metrics.horizontal.rmse_m);
  EXPECT_GT(with_slips.metrics.availability_percent, 99.0);

  // The unflagged slips of 6 cycles or more (1.1 m: above the Doppler threshold of 0.75 m at 1 Hz) between two
  // fused epochs: the Doppler check refuses nearly all; one it misses (a reflection that changed with the slip
  // can hide part of it) becomes a TDCP factor the robust loss has to reject.
  const auto slips = unflaggedSlips(slipping.gnss_truth_file, 6);
  int checked = 0, caught = 0;
  for (const EpochSolution& solution : with_slips.replay.solutions) {
    const long long tow_ms = std::llround(solution.time.gpsTimeOfWeek() * 1000.0);
    for (const SatelliteResidualReport& report : solution.residuals) {
      if (report.carrier_phase_continuity.empty()) continue;  // not paired with the previous epoch
      if (std::find(slips.begin(), slips.end(), std::make_pair(tow_ms, report.satellite.toString())) == slips.end()) continue;
      ++checked;
      if (report.carrier_phase_continuity == "doppler_mismatch") {
        ++caught;
        EXPECT_TRUE(std::isnan(report.carrier_phase_residual_m));
        continue;
      }
      std::printf("missed: %s at %lld ms, TDCP residual %.3f m, robust weight %.3f\n", report.satellite.toString().c_str(),
                  tow_ms, report.carrier_phase_residual_m, report.carrier_phase_robust_weight);
      EXPECT_LT(report.carrier_phase_robust_weight, 0.1) << report.satellite.toString() << " at " << tow_ms;
    }
  }
  std::printf("unflagged slips of >= 6 cycles in the truth: %zu; paired by the estimator: %d; refused by the Doppler "
              "check: %d\n", slips.size(), checked, caught);
  EXPECT_GT(checked, 20);
  EXPECT_GE(caught, 0.9 * checked);
  test::removeSimulatedDataset(clean);
  test::removeSimulatedDataset(slipping);
}

}  // namespace
}  // namespace rfgo::estimator
