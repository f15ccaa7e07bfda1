// The online IMU-GNSS time offset (time_offset_factors.h): Jacobians of the time-shifted GNSS factors against
// central differences, the residual against the plain factor at the moved state, and the recovery of a known
// offset (0.1 s and 0.3 s) on the simulated open-sky drive.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <limits>

#include "numeric_jacobian.h"
#include "rfgo/app/offline_replay.h"
#include "rfgo/app/configuration_loader.h"
#include "rfgo/estimator/marginalization.h"
#include "rfgo/estimator/time_offset_factors.h"
#include "rfgo/imu/so3.h"
#include "simulated_drive.h"

namespace rfgo::estimator {
namespace {

const geodesy::LocalEnuFrame& frame() {
  static const geodesy::LocalEnuFrame enu(geodesy::Geodetic{geodesy::degToRad(22.3011), geodesy::degToRad(114.1790), 6.0});
  return enu;
}

GnssMeasurement measurement() {
  GnssMeasurement m;
  m.satellite = {gnss::Constellation::kGps, 5};
  m.satellite_position_ecef_m = {-12611434.0, 13413103.0, 19924586.0};
  m.satellite_velocity_ecef_m_per_s = {-1712.0, -2054.0, 290.0};
  m.pseudorange_sigma_m = 2.5;
  m.range_rate_sigma_m_per_s = 0.3;
  m.corrected_pseudorange_m = 22345678.9;
  m.corrected_range_rate_m_per_s = 345.6;
  return m;
}

void expectClose(const std::vector<test::RowMajorMatrix>& analytic, const std::vector<test::RowMajorMatrix>& numeric,
                 double tolerance) {
  ASSERT_EQ(analytic.size(), numeric.size());
  for (std::size_t b = 0; b < analytic.size(); ++b) {
    EXPECT_LT((analytic[b] - numeric[b]).cwiseAbs().maxCoeff(), tolerance)
        << "block " << b << "\nanalytic " << analytic[b] << "\nnumeric  " << numeric[b];
  }
}

TEST(TimeOffsetFactors, PseudorangeJacobiansMatchCentralDifferences) {
  const Eigen::Vector3d lever_arm(0.4, 0.2, 1.1);
  const PseudorangeFactor plain(measurement(), frame(), lever_arm);
  const Eigen::Vector3d angular_rate(0.3, -0.2, 0.8);
  const TimeShiftedPseudorangeFactor factor(&plain, angular_rate, Eigen::Vector3d(1.2, -0.7, 0.1));
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.35).normalized();
  std::vector<test::RowMajorMatrix> numeric;
  const auto analytic = test::compareJacobians(
      factor, {{10.0, -20.0, 3.0}, {q.x(), q.y(), q.z(), q.w()}, {100.0}, {8.0, -3.0, 0.5}, {0.23}}, &numeric,
      1e-3);  // ranges of 2e7 m: a smaller step drowns in rounding
  expectClose(analytic, numeric, 1e-5);
}

TEST(TimeOffsetFactors, PseudorangeEvaluatesThePlainFactorAtTheMovedState) {
  const Eigen::Vector3d lever_arm(0.4, 0.2, 1.1);
  const PseudorangeFactor plain(measurement(), frame(), lever_arm);
  const Eigen::Vector3d angular_rate(0.3, -0.2, 0.8);
  const Eigen::Vector3d acceleration(1.2, -0.7, 0.1);
  const TimeShiftedPseudorangeFactor factor(&plain, angular_rate, acceleration);
  const Eigen::Vector3d p(10.0, -20.0, 3.0), v(8.0, -3.0, 0.5);
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.35).normalized();
  const double clock = 100.0, dt = 0.3;
  // By hand: the state dt earlier on the IMU time line, p - v dt + a dt^2 / 2 and q Exp(-w dt).
  const Eigen::Vector3d p_moved = p - v * dt + 0.5 * acceleration * dt * dt;
  const Eigen::Quaterniond q_moved = q * Eigen::Quaterniond(Eigen::AngleAxisd(angular_rate.norm() * dt, -angular_rate.normalized()));
  const double expected = plain.residualMetres(p_moved.data(), q_moved.coeffs().data(), &clock);
  EXPECT_NEAR(factor.residualMetres(p.data(), q.coeffs().data(), &clock, v.data(), &dt), expected, 1e-6);
  const double zero = 0.0;
  EXPECT_NEAR(factor.residualMetres(p.data(), q.coeffs().data(), &clock, v.data(), &zero),
              plain.residualMetres(p.data(), q.coeffs().data(), &clock), 1e-9);
}

TEST(TimeOffsetFactors, DopplerJacobiansMatchCentralDifferences) {
  const DopplerFactor plain(measurement(), frame(), Eigen::Vector3d(0.4, 0.2, 1.1), Eigen::Vector3d(0.1, 0.05, 0.6));
  const TimeShiftedDopplerFactor factor(&plain, Eigen::Vector3d(1.2, -0.7, 0.1));
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.35).normalized();
  std::vector<test::RowMajorMatrix> numeric;
  const auto analytic = test::compareJacobians(
      factor, {{10.0, -20.0, 3.0}, {q.x(), q.y(), q.z(), q.w()}, {8.0, -3.0, 0.5}, {0.01, -0.02, 0.03, 1e-3, -2e-3, 5e-4},
               {0.7}, {0.23}},
      &numeric, 1e-6);
  expectClose(analytic, numeric, 1e-5);
}

TEST(TimeOffsetFactors, PriorJacobian) {
  const TimeOffsetPriorFactor prior(0.1);
  std::vector<test::RowMajorMatrix> numeric;
  expectClose(test::compareJacobians(prior, {{0.05}}, &numeric), numeric, 1e-8);
}

// The random walk of the offset in the prior against the covariance form: Sigma' = Sigma + q e e^T.
TEST(TimeOffsetRandomWalk, InflatesTheOffsetCovarianceOfThePrior) {
  double position[3] = {0.0, 0.0, 0.0}, offset[1] = {0.0};
  LinearizedPrior prior;
  prior.blocks = {{position, 3, nullptr}, {offset, 1, nullptr}};
  prior.jacobian.resize(5, 4);
  prior.jacobian << 2.0, 0.1, 0.0, 0.3, 0.0, 1.5, 0.2, -0.4, 0.1, 0.0, 3.0, 0.5, 0.0, 0.0, 0.0, 4.0, 0.2, -0.1, 0.3, 1.0;
  prior.residual = Eigen::VectorXd::Constant(5, 0.0);
  prior.residual << 0.3, -0.2, 0.5, 0.1, -0.4;
  const Eigen::MatrixXd information = prior.jacobian.transpose() * prior.jacobian;
  const Eigen::VectorXd gradient = prior.jacobian.transpose() * prior.residual;
  const double variance = 0.04;
  LinearizedPrior relaxed = prior;
  ASSERT_TRUE(addScalarRandomWalk(&relaxed, offset, variance));
  Eigen::MatrixXd covariance = information.inverse();
  covariance(3, 3) += variance;
  const Eigen::MatrixXd expected_information = covariance.inverse();
  const Eigen::MatrixXd relaxed_information = relaxed.jacobian.transpose() * relaxed.jacobian;
  EXPECT_LT((relaxed_information - expected_information).cwiseAbs().maxCoeff(), 1e-9) << relaxed_information;
  // The mean is unchanged: H'^-1 b' = H^-1 b.
  const Eigen::VectorXd relaxed_gradient = relaxed.jacobian.transpose() * relaxed.residual;
  EXPECT_LT((relaxed_information.ldlt().solve(relaxed_gradient) - information.ldlt().solve(gradient)).cwiseAbs().maxCoeff(), 1e-9);
  // An infinite variance removes the offset from the prior; a block that is not in it is refused.
  LinearizedPrior removed = prior;
  ASSERT_TRUE(addScalarRandomWalk(&removed, offset, std::numeric_limits<double>::infinity()));
  EXPECT_LT(removed.jacobian.col(3).norm(), 1e-12);
  double other[1] = {0.0};
  EXPECT_FALSE(addScalarRandomWalk(&removed, other, variance));
  EXPECT_FALSE(addScalarRandomWalk(&removed, position, variance));
}

EstimatorOptions driveOptions() {
  EstimatorOptions options =
      app::loadRfgoConfiguration((std::filesystem::path(RFGO_SOURCE_DIR) / "config" / "sim_drive.yaml").string())
          .estimator;
  options.time_offset_estimation.enabled = true;
  return options;
}

/// Runs the drive with the IMU stamps late by `imu_late_s` (stamp = true time - offset, so that GNSS time =
/// stamp + offset): the estimate of imu_time_offset_s should recover it.
double recoveredOffset(const test::SimulatedDrive& drive, double offset_s, double* final_error_m) {
  std::vector<imu::ImuSample> imu = drive.imu;
  for (imu::ImuSample& sample : imu) sample.time_s -= offset_s;
  const app::ReplayResult replay = app::runReplay(drive.epochs, drive.navigation, imu, driveOptions());
  double estimate = std::nan("");
  std::string history;
  int fused = 0;
  for (const EpochSolution& solution : replay.solutions) {
    if (solution.valid && !solution.gnss_only && solution.imu_time_offset_estimated) {
      estimate = solution.imu_time_offset_s;
      if (++fused % 60 == 0) history += " " + std::to_string(estimate);
      *final_error_m = drive.errorEnu(solution).head<2>().norm();
    }
  }
  std::printf("  estimate every 60 fused epochs:%s\n", history.c_str());
  return estimate;
}

const test::SimulatedDrive& openSky() {
  static const test::SimulatedDrive drive = test::simulateDrive("open_sky");
  return drive;
}

void expectRecovered(double offset_s, double tolerance_s) {
  ASSERT_FALSE(openSky().epochs.empty());
  double error_m = 0.0;
  const double estimate = recoveredOffset(openSky(), offset_s, &error_m);
  std::printf("true IMU-GNSS offset %.3f s: estimated %.4f s (error %.1f ms), final 2D error %.2f m\n", offset_s,
              estimate, 1e3 * (estimate - offset_s), error_m);
  EXPECT_NEAR(estimate, offset_s, tolerance_s);
}

TEST(TimeOffsetEstimation, NoOffsetStaysNearZero) { expectRecovered(0.0, 0.010); }

TEST(TimeOffsetEstimation, RecoversATenthOfASecond) { expectRecovered(0.1, 0.010); }

// Without the random walk of the offset in the marginalization prior (random_walk_std_s_per_sqrt_s = 0) 0.3 s
// was recovered as 0.281 s, still rising (0.154, 0.253, 0.272, 0.274, 0.277 s every 60 fused epochs): the early,
// wrongly synchronized epochs held it back through the prior. With the default 0.002 s/sqrt(s): 0.3004 s.
TEST(TimeOffsetEstimation, RecoversThreeTenthsOfASecond) { expectRecovered(0.3, 0.010); }

}  // namespace
}  // namespace rfgo::estimator
