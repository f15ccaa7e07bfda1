// The GNSS antenna lever arm on a tight circle: at 0.5 rad/s a 1 m lever arm moves the antenna 0.5 m/s
// faster than the body, against a Doppler sigma of about 0.1 m/s. With the lever arm in the pseudorange AND
// the Doppler factor (antenna velocity v + R (omega x l)) and in the alignment (body = antenna fix minus the
// rotated lever arm), the drive with the lever arm is as accurate as the same drive without one.
#include <gtest/gtest.h>

#include <cmath>

#include "rfgo/estimator/offline_replay.h"
#include "synthetic_drive.h"

namespace rfgo::estimator {
namespace {

struct LeverArmRun {
  double antenna_rmse_2d_m = 0.0;
  double body_rmse_2d_m = 0.0;
  std::size_t running = 0;
};

LeverArmRun run(const Eigen::Vector3d& lever_arm_body_m) {
  test::SyntheticDrive drive;
  drive.radius_m = 10.0;
  drive.speed_m_per_s = 5.0;  // 0.5 rad/s
  drive.duration_s = 90.0;
  drive.pseudorange_noise_m = 0.5;
  drive.doppler_noise_hz = 0.1;
  drive.antenna_lever_arm_body_m = lever_arm_body_m;
  drive.generate();
  EstimatorOptions options;
  options.spp.measurement.apply_ionosphere = false;
  options.spp.measurement.apply_troposphere = false;
  options.gravity_m_per_s2 = drive.gravity_m_per_s2;
  options.window_size = 10;
  options.antenna_lever_arm_body_m = lever_arm_body_m;
  gnss::NavigationData navigation;
  navigation.kepler = drive.ephemerides;
  const ReplayResult result = runReplay(drive.epochs, navigation, drive.imu, options);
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

}  // namespace
}  // namespace rfgo::estimator
