// The GNSS antenna lever arm on a tight circle: at 0.5 rad/s a 1 m lever arm moves the antenna 0.5 m/s
// faster than the body, against a Doppler sigma of about 0.1 m/s. With the lever arm in the pseudorange AND
// the Doppler factor (antenna velocity v + R (omega x l)) and in the alignment (body = antenna fix minus the
// rotated lever arm), the drive with the lever arm is as accurate as the same drive without one.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "numeric_jacobian.h"
#include "rfgo/estimator/doppler_factor.h"
#include "rfgo/app/offline_replay.h"
#include "rfgo/gnss/observation_model.h"
#include "synthetic_drive.h"

namespace rfgo::estimator {
namespace {
using app::ReplayResult;
using app::runReplay;

// The factor's antenna velocity v + R (omega x l) is the time derivative of the antenna position p + R l
// of a body turning at omega: its predicted range rate must equal the central difference of the modelled
// range between the antenna positions at t -+ h. The Jacobians are checked against finite differences.
TEST(LeverArm, DopplerFactorPredictsTheAntennaRangeRate) {
  const geodesy::LocalEnuFrame frame(geodesy::Geodetic{geodesy::degToRad(22.3), geodesy::degToRad(114.18), 10.0});
  GnssMeasurement measurement;
  measurement.satellite_position_ecef_m = Eigen::Vector3d(-1.2e7, 1.9e7, 1.1e7);
  measurement.satellite_velocity_ecef_m_per_s = Eigen::Vector3d(1500.0, 900.0, -2600.0);
  measurement.range_rate_sigma_m_per_s = 0.1;
  const Eigen::Vector3d lever_arm(1.0, -0.4, 0.8);
  const Eigen::Vector3d gyro_measured(0.05, -0.1, 0.5), gyro_bias(0.01, 0.02, -0.03);
  const Eigen::Vector3d angular_rate = gyro_measured - gyro_bias;
  const Eigen::Quaterniond orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.3, 1.0).normalized())).normalized();
  const Eigen::Vector3d position(12.0, -30.0, 2.0), velocity(4.0, 3.0, 0.2);
  // Antenna ECEF position at t (body rotation R(t) = R0 Exp(omega t), position p + v t).
  const auto antenna_ecef = [&](double t) {
    const Eigen::Matrix3d rotation =
        orientation.toRotationMatrix() * Eigen::AngleAxisd(angular_rate.norm() * t, angular_rate.normalized()).matrix();
    return frame.enuToEcef(position + velocity * t + rotation * lever_arm);
  };
  const double h = 1e-3;
  const double numeric_rate =
      (gnss::modelledRangeM(measurement.satellite_position_ecef_m + measurement.satellite_velocity_ecef_m_per_s * h,
                            antenna_ecef(h)) -
       gnss::modelledRangeM(measurement.satellite_position_ecef_m - measurement.satellite_velocity_ecef_m_per_s * h,
                            antenna_ecef(-h))) / (2.0 * h);
  const double drift = 0.3;
  measurement.corrected_range_rate_m_per_s = numeric_rate + drift;  // what a perfect Doppler would read
  const DopplerFactor factor(measurement, frame, lever_arm, gyro_measured);
  std::vector<std::vector<double>> blocks{{position.x(), position.y(), position.z()},
                                          {orientation.x(), orientation.y(), orientation.z(), orientation.w()},
                                          {velocity.x(), velocity.y(), velocity.z()},
                                          {0.0, 0.0, 0.0, gyro_bias.x(), gyro_bias.y(), gyro_bias.z()},
                                          {drift}};
  const double residual = factor.residualMetresPerSecond(blocks[0].data(), blocks[1].data(), blocks[2].data(),
                                                         blocks[3].data(), blocks[4].data());
  EXPECT_LT(std::abs(residual), 1e-4) << "predicted and finite-difference antenna range rate differ [m/s]";
  // Without the rotation term the prediction would be off by about |omega x l| projected on the line of sight.
  const DopplerFactor no_lever(measurement, frame);
  EXPECT_GT(std::abs(no_lever.residualMetresPerSecond(blocks[0].data(), blocks[1].data(), blocks[2].data(),
                                                      blocks[3].data(), blocks[4].data())), 0.05);

  std::vector<test::RowMajorMatrix> numeric;
  const auto analytic = test::compareJacobians(factor, blocks, &numeric, 1e-6);
  for (std::size_t b = 0; b < analytic.size(); ++b) {
    EXPECT_LT((analytic[b] - numeric[b]).cwiseAbs().maxCoeff(), 1e-5) << "block " << b << "\nanalytic "
                                                                      << analytic[b] << "\nnumeric " << numeric[b];
  }
  EXPECT_GT(analytic[3].cwiseAbs().maxCoeff(), 1e-2) << "the gyro bias must enter through omega x l";
}

struct LeverArmRun {
  double antenna_rmse_2d_m = 0.0;
  double body_rmse_2d_m = 0.0;
  std::size_t running = 0;
};

ReplayResult replayTightCircle(const Eigen::Vector3d& drive_lever_arm_body_m, const Eigen::Vector3d& lever_arm_body_m,
                               test::SyntheticDrive* drive_out) {
  test::SyntheticDrive& drive = *drive_out;
  drive.radius_m = 10.0;
  drive.speed_m_per_s = 5.0;  // 0.5 rad/s
  drive.duration_s = 90.0;
  drive.pseudorange_noise_m = 0.5;
  drive.doppler_noise_hz = 0.1;
  drive.antenna_lever_arm_body_m = drive_lever_arm_body_m;
  drive.generate();
  EstimatorOptions options;
  options.spp.measurement.apply_ionosphere = false;
  options.spp.measurement.apply_troposphere = false;
  options.gravity_m_per_s2 = drive.gravity_m_per_s2;
  options.window_size = 10;
  options.antenna_lever_arm_body_m = lever_arm_body_m;
  gnss::NavigationData navigation;
  navigation.kepler = drive.ephemerides;
  return runReplay(drive.epochs, navigation, drive.imu, options);
}

LeverArmRun run(const Eigen::Vector3d& lever_arm_body_m) {
  test::SyntheticDrive drive;
  const ReplayResult result = replayTightCircle(lever_arm_body_m, lever_arm_body_m, &drive);
  const geodesy::LocalEnuFrame truth(drive.origin);
  LeverArmRun out;
  double antenna_sum = 0.0, body_sum = 0.0;
  for (std::size_t e = 0; e < result.solutions.size(); ++e) {
    const EpochSolution& solution = result.solutions[e];
    if (solution.state != EstimatorState::kRunning) continue;
    const double t = static_cast<double>(e);
    const Eigen::Vector3d antenna_error = truth.ecefToEnu(solution.position_ecef_m) - drive.antennaPositionEnu(t);
    const geodesy::LocalEnuFrame estimate_frame(solution.enu_origin);
    const Eigen::Vector3d body_error =
        truth.ecefToEnu(estimate_frame.enuToEcef(solution.position_enu_m)) - drive.positionEnu(t);
    antenna_sum += antenna_error.head<2>().squaredNorm();
    body_sum += body_error.head<2>().squaredNorm();
    ++out.running;
  }
  out.antenna_rmse_2d_m = std::sqrt(antenna_sum / std::max<std::size_t>(out.running, 1));
  out.body_rmse_2d_m = std::sqrt(body_sum / std::max<std::size_t>(out.running, 1));
  return out;
}

TEST(LeverArm, OneMetreLeverArmOnTightTurnsCostsNoAccuracy) {
  const LeverArmRun without = run(Eigen::Vector3d::Zero());
  const LeverArmRun with = run(Eigen::Vector3d(1.0, 0.0, 0.0));
  std::printf("tight circle at 0.5 rad/s: 2D RMSE of the antenna fix %.3f m without a lever arm, %.3f m with a 1 m "
              "one (body: %.3f / %.3f m), %zu / %zu fused epochs\n",
              without.antenna_rmse_2d_m, with.antenna_rmse_2d_m, without.body_rmse_2d_m, with.body_rmse_2d_m,
              without.running, with.running);
  EXPECT_GT(with.running, 80u);
  EXPECT_EQ(with.running, without.running);
  EXPECT_LT(std::abs(with.antenna_rmse_2d_m - without.antenna_rmse_2d_m), 0.3);
  EXPECT_LT(std::abs(with.body_rmse_2d_m - without.body_rmse_2d_m), 0.3);
}

// Without a lever arm the window takes the GNSS factors on only the blocks they depend on
// (body_origin_antenna_factors.h). The same drive configured with a 1 nm lever arm keeps the full factors
// (orientation and gyro bias connected, with Jacobians of 1e-9 and less): both graphs are the same problem, so
// the solutions must agree to well below a millimetre at every epoch.
TEST(LeverArm, WithoutALeverArmTheReducedGnssFactorsGiveTheSameSolutions) {
  test::SyntheticDrive reduced_drive, full_drive;
  const ReplayResult reduced = replayTightCircle(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), &reduced_drive);
  const ReplayResult full = replayTightCircle(Eigen::Vector3d::Zero(), Eigen::Vector3d(1e-9, 0.0, 0.0), &full_drive);
  ASSERT_EQ(reduced.solutions.size(), full.solutions.size());
  std::size_t running = 0;
  double largest_m = 0.0;
  for (std::size_t e = 0; e < reduced.solutions.size(); ++e) {
    ASSERT_EQ(reduced.solutions[e].state, full.solutions[e].state) << "epoch " << e;
    if (reduced.solutions[e].state != EstimatorState::kRunning) continue;
    ++running;
    largest_m = std::max(largest_m, (reduced.solutions[e].position_ecef_m - full.solutions[e].position_ecef_m).norm());
  }
  std::printf("reduced vs full GNSS factors: %zu fused epochs, largest position difference %.2e m\n", running, largest_m);
  EXPECT_GT(running, 80u);
  EXPECT_LT(largest_m, 1e-4);
}

}  // namespace
}  // namespace rfgo::estimator
