// The newest keyframe's marginal covariance from the window's information, checked for
// consistency on the simulator: the normalized estimation error squared (NEES) of the 2D position, whose
// expected value is 2 (two degrees of freedom), on open_sky (asserted within [0.5, 2] x 2) and urban_canyon
// (reported: the robust loss down-weights the NLOS pseudoranges, and the covariance takes the weights at the
// solution as if they were the truth about the measurement noise).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rfgo/app/offline_replay.h"
#include "rfgo/app/configuration_loader.h"
#include "simulated_drive.h"

namespace rfgo::estimator {
namespace {

EstimatorOptions driveOptions() {
  return app::loadRfgoConfiguration((std::filesystem::path(RFGO_SOURCE_DIR) / "config" / "sim_drive.yaml").string())
      .estimator;
}

struct Consistency {
  double mean_nees_2d = 0.0;
  double median_nees_2d = 0.0;
  double fraction_within_95_percent = 0.0;  ///< epochs with NEES below the chi-square(2) 95 % quantile 5.991
  double rms_error_2d_m = 0.0;
  double rms_sigma_2d_m = 0.0;  ///< sqrt of the mean trace of the 2D covariance
  double mean_solve_time_s = 0.0, mean_covariance_time_s = 0.0;
  int epochs = 0, fused = 0, with_covariance = 0;
};

Consistency evaluate(const test::SimulatedDrive& drive, const app::ReplayResult& replay) {
  Consistency result;
  std::vector<double> nees;
  double error_sum = 0.0, variance_sum = 0.0;
  for (const EpochSolution& solution : replay.solutions) {
    if (solution.solve_time_s <= 0.0) continue;  // predictions and alignment epochs
    ++result.epochs;
    result.mean_solve_time_s += solution.solve_time_s;
    result.mean_covariance_time_s += solution.covariance_time_s;
    if (!solution.valid || solution.gnss_only) continue;
    ++result.fused;
    if (!solution.covariance_valid) continue;
    const Eigen::Vector2d error = drive.errorEnu(solution).head<2>();
    if (!error.allFinite()) continue;
    ++result.with_covariance;
    const Eigen::Matrix2d covariance = solution.covariance_position_velocity_orientation.topLeftCorner<2, 2>();
    nees.push_back(error.dot(covariance.ldlt().solve(error)));
    error_sum += error.squaredNorm();
    variance_sum += covariance.trace();
  }
  if (nees.empty()) return result;
  double sum = 0.0;
  int within = 0;
  for (double value : nees) {
    sum += value;
    within += value < 5.991;
  }
  result.mean_nees_2d = sum / static_cast<double>(nees.size());
  std::nth_element(nees.begin(), nees.begin() + static_cast<long>(nees.size() / 2), nees.end());
  result.median_nees_2d = nees[nees.size() / 2];
  result.fraction_within_95_percent = static_cast<double>(within) / static_cast<double>(nees.size());
  result.rms_error_2d_m = std::sqrt(error_sum / static_cast<double>(nees.size()));
  result.rms_sigma_2d_m = std::sqrt(variance_sum / static_cast<double>(nees.size()));
  result.mean_solve_time_s /= std::max(1, result.epochs);
  result.mean_covariance_time_s /= std::max(1, result.epochs);
  return result;
}

Consistency evaluate(const test::SimulatedDrive& drive, const EstimatorOptions& options) {
  return evaluate(drive, app::runReplay(drive.epochs, drive.navigation, drive.imu, options));
}

void print(const char* scenario, const Consistency& c) {
  std::printf("%s: mean 2D NEES %.3f (expected 2), median %.3f (chi2(2) median 1.386), %.1f %% below the 95 %% "
              "quantile; 2D RMS error %.3f m vs RMS sigma %.3f m; %d of %d fused epochs with a covariance; "
              "solve %.2f ms + covariance %.2f ms per epoch\n",
              scenario, c.mean_nees_2d, c.median_nees_2d, 100.0 * c.fraction_within_95_percent, c.rms_error_2d_m,
              c.rms_sigma_2d_m, c.with_covariance, c.fused, 1e3 * c.mean_solve_time_s, 1e3 * c.mean_covariance_time_s);
}

/// Two runs of the same drive that differ only in the covariance: the estimates must be equal and, with
/// `no_smaller_covariance`, the second covariance never below the first (their difference positive
/// semi-definite, to `tolerance` of the first's trace). Returns the epochs compared (those with a covariance in both).
int compareRuns(const app::ReplayResult& first, const app::ReplayResult& second, const std::string& scenario,
                bool no_smaller_covariance, double tolerance = 1e-9) {
  EXPECT_EQ(first.solutions.size(), second.solutions.size()) << scenario;
  int compared = 0;
  for (std::size_t e = 0; e < std::min(first.solutions.size(), second.solutions.size()); ++e) {
    const EpochSolution& a = first.solutions[e];
    const EpochSolution& b = second.solutions[e];
    if (!a.covariance_valid || !b.covariance_valid) continue;
    ++compared;
    EXPECT_NEAR((a.position_ecef_m - b.position_ecef_m).norm(), 0.0, 1e-9) << "the covariance changed the estimate";
    if (!no_smaller_covariance) continue;
    const Eigen::Matrix<double, 9, 9> excess =
        b.covariance_position_velocity_orientation - a.covariance_position_velocity_orientation;
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>>(excess).eigenvalues().minCoeff();
    EXPECT_GE(smallest, -tolerance * a.covariance_position_velocity_orientation.trace()) << scenario << " epoch " << e;
  }
  return compared;
}

/// One drive replayed with a covariance flag off, then on (the other options as given), both runs printed.
struct FlagRuns {
  app::ReplayResult off_run, on_run;
  Consistency off, on;
};

FlagRuns runWithoutAndWith(const test::SimulatedDrive& drive, EstimatorOptions options, bool CovarianceOptions::*flag,
                           const std::string& name, const std::string& off_name, const std::string& on_name) {
  FlagRuns runs;
  options.covariance.*flag = false;
  runs.off_run = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
  runs.off = evaluate(drive, runs.off_run);
  options.covariance.*flag = true;
  runs.on_run = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
  runs.on = evaluate(drive, runs.on_run);
  print((name + " " + off_name).c_str(), runs.off);
  print((name + " " + on_name).c_str(), runs.on);
  return runs;
}

TEST(CovarianceConsistency, OpenSkyNeesMatchesTheDegreesOfFreedom) {
  const test::SimulatedDrive drive = test::simulateDrive("open_sky");
  ASSERT_FALSE(drive.epochs.empty());
  const Consistency c = evaluate(drive, driveOptions());
  print("open_sky", c);
  EXPECT_GT(c.with_covariance, c.fused - 5);
  EXPECT_GE(c.mean_nees_2d, 0.5 * 2.0);
  EXPECT_LE(c.mean_nees_2d, 2.0 * 2.0);
}

TEST(CovarianceConsistency, UrbanCanyonNeesIsReported) {
  const test::SimulatedDrive drive = test::simulateDrive("urban_canyon");
  ASSERT_FALSE(drive.epochs.empty());
  const Consistency c = evaluate(drive, driveOptions());
  print("urban_canyon", c);
  EXPECT_GT(c.with_covariance, 0);
  EXPECT_GT(c.mean_nees_2d, 0.0);
}

// The normal-equations covariance (the default) against Ceres Covariance's sparse QR of the window Jacobian,
// an independent computation of the same marginal: the same epochs have one, and every entry agrees to 1e-6
// of the geometric mean of its two variances. The covariance does not feed back into the estimate, so the
// two replays run the same windows.
TEST(CovarianceConsistency, NormalEquationsMatchCeresSparseQr) {
  for (const char* scenario : {"open_sky", "urban_canyon"}) {
    test::SimulatedDrive drive = test::simulateDrive(scenario);
    ASSERT_FALSE(drive.epochs.empty());
    drive.epochs.resize(std::min<std::size_t>(drive.epochs.size(), 90));
    EstimatorOptions options = driveOptions();
    options.covariance.uncertainty = CovarianceOptions::Uncertainty::kModel;  // what sparse QR computes
    options.covariance.algorithm = CovarianceOptions::Algorithm::kNormalEquations;
    const app::ReplayResult normal = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
    options.covariance.algorithm = CovarianceOptions::Algorithm::kSparseQr;
    const app::ReplayResult qr = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
    ASSERT_EQ(normal.solutions.size(), qr.solutions.size());
    int compared = 0;
    double worst = 0.0;
    for (std::size_t e = 0; e < qr.solutions.size(); ++e) {
      const EpochSolution& a = normal.solutions[e];
      const EpochSolution& b = qr.solutions[e];
      ASSERT_EQ(a.covariance_valid, b.covariance_valid) << scenario << " epoch " << e;
      if (!a.covariance_valid) continue;
      ++compared;
      const Eigen::Matrix<double, 9, 9>& ca = a.covariance_position_velocity_orientation;
      const Eigen::Matrix<double, 9, 9>& cb = b.covariance_position_velocity_orientation;
      for (int i = 0; i < 9; ++i) {
        for (int j = 0; j < 9; ++j) {
          worst = std::max(worst, std::abs(ca(i, j) - cb(i, j)) / std::sqrt(cb(i, i) * cb(j, j)));
        }
      }
    }
    std::printf("%s: %d covariances compared, largest difference %.2e of the variances\n", scenario, compared, worst);
    EXPECT_GT(compared, 50) << scenario;
    EXPECT_LT(worst, 1e-6) << scenario;
  }
}

// The cluster-robust covariance (the default) against the model's on the same windows: never smaller (it only adds
// the clusters' excess), and in the urban canyon, where NLOS and multipath persist over the window, closer to
// consistency: a larger share of the epochs inside the 95 % ellipse. In open sky it stays consistent.
TEST(CovarianceConsistency, ClusteredSandwichIsNeverBelowTheModelAndMoreConsistentInTheCanyon) {
  for (const char* scenario : {"urban_canyon", "open_sky"}) {
    const test::SimulatedDrive drive = test::simulateDrive(scenario);
    ASSERT_FALSE(drive.epochs.empty());
    EstimatorOptions options = driveOptions();
    options.covariance.uncertainty = CovarianceOptions::Uncertainty::kModel;
    const app::ReplayResult model_run = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
    const Consistency model = evaluate(drive, model_run);
    options.covariance.uncertainty = CovarianceOptions::Uncertainty::kClusteredSandwich;
    const app::ReplayResult clustered_run = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
    const Consistency clustered = evaluate(drive, clustered_run);
    print((std::string(scenario) + " model").c_str(), model);
    print((std::string(scenario) + " clustered sandwich").c_str(), clustered);
    EXPECT_GT(compareRuns(model_run, clustered_run, scenario, true), 300) << scenario;
    if (std::string(scenario) == "urban_canyon") {
      // The prior keeps all its information (the marginalization's rank test is on the Jacobi-scaled matrix), so
      // the model covariance is already less overconfident there than it was; the sandwich is still never worse.
      EXPECT_GE(clustered.fraction_within_95_percent, model.fraction_within_95_percent);
      EXPECT_LT(clustered.mean_nees_2d, 0.9 * model.mean_nees_2d);
    } else {
      EXPECT_GE(clustered.mean_nees_2d, 1.0);
      EXPECT_LE(clustered.mean_nees_2d, 3.0);
    }
  }
}

// The shared satellite bias estimated from the window (covariance.satellite_bias: estimated, the default) against
// the sandwich alone, both without the model's shared errors (persistent, multipath), which cover most of what the
// estimate finds when they are on, and without the variance factor, against which the estimate is measured: the same estimate, a covariance never below the sandwich's and, in the urban
// canyon (NLOS delays that persist over the window) and in open sky (each satellite's ionosphere residual, which
// the residuals partly show), a clearly lower mean NEES; in the canyon more epochs inside the 95 % ellipse.
TEST(CovarianceConsistency, EstimatedSatelliteBiasReducesTheSandwichsOverconfidence) {
  for (const char* scenario : {"urban_canyon", "open_sky"}) {
    const test::SimulatedDrive drive = test::simulateDrive(scenario);
    EstimatorOptions options = driveOptions();
    ASSERT_EQ(options.covariance.satellite_bias, CovarianceOptions::SatelliteBias::kEstimated);
    options.covariance.persistent_satellite_errors = false;
    options.covariance.correlated_multipath = false;
    options.covariance.pseudorange_variance_factor = false;  // tested on its own below
    options.covariance.satellite_bias = CovarianceOptions::SatelliteBias::kNone;
    const app::ReplayResult sandwich_run = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
    const Consistency sandwich = evaluate(drive, sandwich_run);
    options.covariance.satellite_bias = CovarianceOptions::SatelliteBias::kEstimated;
    const app::ReplayResult estimated_run = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
    const Consistency estimated = evaluate(drive, estimated_run);
    print((std::string(scenario) + " sandwich").c_str(), sandwich);
    print((std::string(scenario) + " sandwich + estimated satellite bias").c_str(), estimated);
    EXPECT_GT(compareRuns(sandwich_run, estimated_run, scenario, true), 300) << scenario;
    EXPECT_LT(estimated.mean_nees_2d, 0.85 * sandwich.mean_nees_2d) << scenario;
    if (std::string(scenario) == "urban_canyon") {
      EXPECT_GT(estimated.fraction_within_95_percent, sandwich.fraction_within_95_percent + 0.03);
    }
  }
}

// The variance model's persistent part (orbit and clock, code bias, the ionosphere and troposphere models' errors)
// counted as one error per satellite over the window and the prior (covariance.persistent_satellite_errors, the
// default) against the same errors as independent noise, on the open-sky
// drive whose ionosphere and troposphere residuals have the size the model budgets (open_sky_atmosphere), over
// three seeds, since each run draws its persistent errors once: the same estimate, and a covariance that no longer
// shrinks with the epochs it has seen. Each seed's NEES is one draw of its persistent errors, so the mean of
// the three is asserted, not each.
TEST(CovarianceConsistency, PersistentSatelliteErrorsCoverBroadcastModelErrorsOfTheBudgetedSize) {
  double independent_nees = 0.0, persistent_nees = 0.0;
  for (std::uint32_t seed : {5u, 6u, 7u}) {
    test::SimulateOptions simulation;
    simulation.seed = seed;
    const test::SimulatedDrive drive = test::simulateDrive("open_sky_atmosphere", simulation);
    ASSERT_FALSE(drive.epochs.empty());
    ASSERT_TRUE(driveOptions().covariance.persistent_satellite_errors);
    const std::string name = "open_sky_atmosphere seed " + std::to_string(seed);
    // Without the down-weighting's share, which grows both covariances where the loss down-weights the satellites
    // with the largest atmosphere errors (tested on its own below).
    EstimatorOptions options = driveOptions();
    options.covariance.correlated_downweighting = false;
    const FlagRuns runs = runWithoutAndWith(drive, options, &CovarianceOptions::persistent_satellite_errors, name,
                                            "independent", "persistent");
    const Consistency& independent = runs.off;
    const Consistency& persistent = runs.on;
    EXPECT_GT(compareRuns(runs.off_run, runs.on_run, name, false), 300) << name;
    EXPECT_GT(persistent.rms_sigma_2d_m, 1.2 * independent.rms_sigma_2d_m) << name;
    independent_nees += independent.mean_nees_2d / 3.0;
    persistent_nees += persistent.mean_nees_2d / 3.0;
  }
  std::printf("mean 2D NEES over the seeds: %.2f independent, %.2f persistent\n", independent_nees, persistent_nees);
  EXPECT_GT(independent_nees, 3.0 * 2.0);  // the independent-error covariance is overconfident here
  EXPECT_LT(persistent_nees, 0.5 * independent_nees);
  EXPECT_LT(persistent_nees, 3.0 * 2.0);
}

// In the urban canyon, the persistent part of the model, which the window's residuals hardly show, brings the
// covariance closer to consistency: lower mean NEES, more epochs inside the 95 % ellipse.
TEST(CovarianceConsistency, PersistentSatelliteErrorsMakeTheCanyonLessOverconfident) {
  const test::SimulatedDrive drive = test::simulateDrive("urban_canyon");
  ASSERT_FALSE(drive.epochs.empty());
  const FlagRuns runs = runWithoutAndWith(drive, driveOptions(), &CovarianceOptions::persistent_satellite_errors,
                                          "urban_canyon", "independent", "persistent");
  const Consistency& independent = runs.off;
  const Consistency& persistent = runs.on;
  EXPECT_NEAR(persistent.rms_error_2d_m, independent.rms_error_2d_m, 1e-9);
  EXPECT_LT(persistent.mean_nees_2d, 0.6 * independent.mean_nees_2d);
  EXPECT_GT(persistent.fraction_within_95_percent, independent.fraction_within_95_percent + 0.05);
}

/// A covariance flag off, then on, on urban_canyon and open_sky (the other options as given): the same estimate;
/// in the canyon a mean NEES below `nees_ratio` x and `inside_gain` more of the epochs inside the 95 % ellipse; in
/// open sky the mean NEES in [1, 3].
void expectLessOverconfidentInTheCanyonAndConsistentInOpenSky(const EstimatorOptions& options,
                                                              bool CovarianceOptions::*flag, const std::string& off_name,
                                                              const std::string& on_name, double nees_ratio,
                                                              double inside_gain) {
  for (const char* scenario : {"urban_canyon", "open_sky"}) {
    const test::SimulatedDrive drive = test::simulateDrive(scenario);
    ASSERT_FALSE(drive.epochs.empty());
    const FlagRuns runs = runWithoutAndWith(drive, options, flag, scenario, off_name, on_name);
    EXPECT_GT(compareRuns(runs.off_run, runs.on_run, scenario, false), 300) << scenario;
    if (std::string(scenario) == "urban_canyon") {
      EXPECT_LT(runs.on.mean_nees_2d, nees_ratio * runs.off.mean_nees_2d);
      EXPECT_GT(runs.on.fraction_within_95_percent, runs.off.fraction_within_95_percent + inside_gain);
    } else {
      EXPECT_GE(runs.on.mean_nees_2d, 1.0);
      EXPECT_LE(runs.on.mean_nees_2d, 3.0);
    }
  }
}

// The variance model's multipath part (its elevation and C/N0 terms) counted as one error per satellite over the
// window (covariance.correlated_multipath, the default) against the same errors as independent noise, both without
// the down-weighting's share, the street sides and the variance factor (tested below):
// the same estimate; in the urban canyon, where NLOS delays and multipath last while the street does, a lower mean
// NEES and more epochs inside the 95 % ellipse; in open sky, where the C/N0 is high, the mean NEES still in [1, 3].
TEST(CovarianceConsistency, CorrelatedMultipathMakesTheCanyonLessOverconfident) {
  ASSERT_TRUE(driveOptions().covariance.correlated_multipath);
  EstimatorOptions options = driveOptions();
  options.covariance.correlated_downweighting = false;
  options.covariance.multipath_correlation_time_s = 0.0;  // the multipath ends with the window (below)
  options.covariance.multipath_street_sides = false;
  options.covariance.pseudorange_variance_factor = false;
  expectLessOverconfidentInTheCanyonAndConsistentInOpenSky(options, &CovarianceOptions::correlated_multipath,
                                                           "independent multipath", "correlated multipath", 0.9, 0.02);
}

// What the robust loss adds to a down-weighted pseudorange's variance, beyond what it gives a residual that follows
// the model, counted as part of its satellite's multipath error over the window (covariance.correlated_downweighting,
// the default) against the same variance as independent noise: the same estimate; in the urban canyon, where the
// loss down-weights NLOS satellites whose delays last while the street does, a lower mean NEES and more epochs
// inside the 95 % ellipse (measured 4.85 -> 4.43 and 77.3 -> 81.4 %); in open sky, where the residuals follow the
// model, the mean NEES still in [1, 3] (1.33 -> 1.31).
TEST(CovarianceConsistency, CorrelatedDownweightingMakesTheCanyonLessOverconfident) {
  ASSERT_TRUE(driveOptions().covariance.correlated_downweighting);
  EstimatorOptions options = driveOptions();
  options.covariance.multipath_correlation_time_s = 0.0;  // the multipath ends with the window (below)
  options.covariance.multipath_street_sides = false;  // tested on its own below
  options.covariance.pseudorange_variance_factor = false;  // likewise
  expectLessOverconfidentInTheCanyonAndConsistentInOpenSky(options, &CovarianceOptions::correlated_downweighting,
                                                           "independent down-weighting", "correlated down-weighting",
                                                           0.95, 0.03);
}

// The multipath errors of the satellites on one side of the vehicle as |sin(azimuth - heading)| of one error of that
// side (covariance.multipath_street_sides, the default) against independent satellites: the same estimate; in the
// urban canyon, where the NLOS satellites on one side are delayed alike by the facade across the street and pull the
// position the same way, a lower mean NEES and more epochs inside the 95 % ellipse (measured 4.43 -> 3.80 and
// 81.4 -> 85.5 %); in open sky the mean NEES still in [1, 3] (1.31 -> 1.12). Without the variance factor (below).
TEST(CovarianceConsistency, MultipathStreetSidesMakeTheCanyonLessOverconfident) {
  ASSERT_TRUE(driveOptions().covariance.multipath_street_sides);
  EstimatorOptions options = driveOptions();
  options.covariance.multipath_correlation_time_s = 0.0;  // the multipath ends with the window (below)
  options.covariance.pseudorange_variance_factor = false;  // tested on its own below
  expectLessOverconfidentInTheCanyonAndConsistentInOpenSky(options, &CovarianceOptions::multipath_street_sides,
                                                           "independent satellites", "street sides", 0.9, 0.03);
}

// The covariance scaled by the window's pseudorange variance factor (covariance.pseudorange_variance_factor, the
// default: F = max(1, s^2), s the robust scale of the pseudoranges' studentized residuals) against the same
// covariance unscaled: the same estimate and a covariance not smaller, to 1e-6 of its trace (the sandwich's and
// the shared bias's excess are positive parts taken against the scaled terms, which are not exactly monotone: up to
// 2e-7 of the trace measured). In the urban canyon, where NLOS delays on
// a quarter of the pseudoranges widen the residuals beyond their model (most at the first stop, where two NLOS
// satellites hold the solution off), a lower mean NEES and more epochs inside the 95 % ellipse (measured 3.80 ->
// 3.02 and 85.5 -> 95.1 %); in open sky, whose residuals are no wider than their model, F = 1 on nearly every epoch
// and the NEES unchanged (1.12). F is reported on every epoch with a covariance, and only with the option.
TEST(CovarianceConsistency, PseudorangeVarianceFactorCoversTheCanyonAndLeavesOpenSkyAlone) {
  ASSERT_TRUE(driveOptions().covariance.pseudorange_variance_factor);
  for (const char* scenario : {"urban_canyon", "open_sky"}) {
    const test::SimulatedDrive drive = test::simulateDrive(scenario);
    ASSERT_FALSE(drive.epochs.empty());
    EstimatorOptions options = driveOptions();
    options.covariance.multipath_correlation_time_s = 0.0;  // tested on its own below
    const FlagRuns runs = runWithoutAndWith(drive, options, &CovarianceOptions::pseudorange_variance_factor,
                                            scenario, "unscaled", "variance factor");
    EXPECT_GT(compareRuns(runs.off_run, runs.on_run, scenario, true, 1e-6), 300) << scenario;
    int scaled = 0, with_factor = 0;
    for (std::size_t e = 0; e < runs.on_run.solutions.size(); ++e) {
      const EpochSolution& on = runs.on_run.solutions[e];
      EXPECT_TRUE(std::isnan(runs.off_run.solutions[e].pseudorange_variance_factor)) << scenario << " epoch " << e;
      if (!on.covariance_valid) continue;
      ASSERT_TRUE(std::isfinite(on.pseudorange_variance_factor)) << scenario << " epoch " << e;
      EXPECT_GE(on.pseudorange_variance_factor, 1.0);
      ++with_factor;
      scaled += on.pseudorange_variance_factor > 1.0;
    }
    std::printf("%s: %d of %d covariances scaled\n", scenario, scaled, with_factor);
    if (std::string(scenario) == "urban_canyon") {
      EXPECT_LT(runs.on.mean_nees_2d, 0.85 * runs.off.mean_nees_2d);
      EXPECT_GT(runs.on.fraction_within_95_percent, runs.off.fraction_within_95_percent + 0.05);
      EXPECT_GT(scaled, with_factor / 4);
    } else {
      EXPECT_LT(scaled, with_factor / 20);
      EXPECT_NEAR(runs.on.mean_nees_2d, runs.off.mean_nees_2d, 0.02 * runs.off.mean_nees_2d);
      EXPECT_GE(runs.on.mean_nees_2d, 1.0);
    }
  }
}

// The multipath errors as Gauss-Markov errors that the marginalization prior carries too, faded with the
// correlation time (covariance.multipath_correlation_time_s, default 20 s), against multipath that ends with the
// window (0): the same estimate. In the urban canyon, where NLOS satellites on one side of the street stay delayed
// for longer than the window, a lower mean NEES and more epochs inside the 95 % ellipse (measured 3.02 -> 2.70 and
// 95.1 -> 99.5 %); in open sky the mean NEES still in [1, 3] (1.12 -> 1.02) and the 2D variance larger on average.
// A correlation time so short that the prior's record fades to nothing at the first marginalization gives exactly
// the covariance without the term: the record changes no estimate and no information.
TEST(CovarianceConsistency, MultipathCorrelationTimeCarriesNlosBeyondTheWindow) {
  ASSERT_GT(driveOptions().covariance.multipath_correlation_time_s, 0.0);
  for (const char* scenario : {"urban_canyon", "open_sky"}) {
    const test::SimulatedDrive drive = test::simulateDrive(scenario);
    ASSERT_FALSE(drive.epochs.empty());
    EstimatorOptions options = driveOptions();
    options.covariance.multipath_correlation_time_s = 0.0;
    const app::ReplayResult window_run = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
    options.covariance.multipath_correlation_time_s = 1e-6;
    const app::ReplayResult faded_run = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
    options.covariance.multipath_correlation_time_s = driveOptions().covariance.multipath_correlation_time_s;
    const app::ReplayResult prior_run = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
    const Consistency window = evaluate(drive, window_run), prior = evaluate(drive, prior_run);
    print((std::string(scenario) + " multipath ending with the window").c_str(), window);
    print((std::string(scenario) + " Gauss-Markov multipath through the prior").c_str(), prior);
    EXPECT_GT(compareRuns(window_run, prior_run, scenario, false), 300) << scenario;
    EXPECT_GT(compareRuns(window_run, faded_run, scenario, false), 300) << scenario;
    for (std::size_t e = 0; e < std::min(window_run.solutions.size(), faded_run.solutions.size()); ++e) {
      const EpochSolution& a = window_run.solutions[e];
      const EpochSolution& b = faded_run.solutions[e];
      ASSERT_EQ(a.covariance_valid, b.covariance_valid) << scenario << " epoch " << e;
      if (!a.covariance_valid) continue;
      EXPECT_LE((a.covariance_position_velocity_orientation - b.covariance_position_velocity_orientation).norm(),
                1e-12 * a.covariance_position_velocity_orientation.norm())
          << scenario << " epoch " << e;
    }
    EXPECT_GT(prior.rms_sigma_2d_m, window.rms_sigma_2d_m) << scenario;
    if (std::string(scenario) == "urban_canyon") {
      EXPECT_LT(prior.mean_nees_2d, 0.95 * window.mean_nees_2d);
      EXPECT_GT(prior.fraction_within_95_percent, window.fraction_within_95_percent + 0.02);
    } else {
      EXPECT_GE(prior.mean_nees_2d, 1.0);
      EXPECT_LE(prior.mean_nees_2d, 3.0);
    }
  }
}

TEST(CovarianceConsistency, TurnedOffLeavesNoCovarianceAndNoStandardDeviation) {
  test::SimulatedDrive drive = test::simulateDrive("open_sky");
  ASSERT_FALSE(drive.epochs.empty());
  drive.epochs.resize(std::min<std::size_t>(drive.epochs.size(), 60));
  EstimatorOptions options = driveOptions();
  options.covariance.enabled = false;
  const app::ReplayResult replay = app::runReplay(drive.epochs, drive.navigation, drive.imu, options);
  int fused = 0;
  for (const EpochSolution& solution : replay.solutions) {
    if (!solution.valid || solution.gnss_only) continue;
    ++fused;
    EXPECT_FALSE(solution.covariance_valid);
    EXPECT_TRUE(std::isnan(solution.position_std_enu_m.x()));
    EXPECT_EQ(solution.covariance_time_s, 0.0);
  }
  EXPECT_GT(fused, 10);
}

}  // namespace
}  // namespace rfgo::estimator
