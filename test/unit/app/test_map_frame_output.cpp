// The map-frame state and the message covariances of rfgo_node (map_frame_output.h): the datum moves the
// position but not the point, the covariance blocks land where Odometry/NavSatFix expect them, and the
// body-frame velocity covariance matches a finite-difference Jacobian of v_body = R^T v.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "rfgo/app/map_frame_output.h"

namespace rfgo::app {
namespace {

estimator::EpochSolution solutionAt(const geodesy::Geodetic& origin, const Eigen::Vector3d& position_enu) {
  estimator::EpochSolution solution;
  solution.valid = true;
  solution.enu_origin = origin;
  solution.position_enu_m = position_enu;
  const geodesy::LocalEnuFrame frame(origin);
  solution.position_ecef_m = frame.enuToEcef(position_enu);
  solution.position_geodetic = geodesy::ecefToGeodetic(solution.position_ecef_m);
  solution.orientation_body_to_enu = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  solution.velocity_enu_m_per_s = Eigen::Vector3d(8.0, -3.0, 0.2);
  return solution;
}

const geodesy::Geodetic kOrigin{geodesy::degToRad(22.3), geodesy::degToRad(114.17), 10.0};

TEST(MapFrameOutput, WithoutDatumTheMapFrameIsTheEstimatorsFrame) {
  MapDatum datum;
  const estimator::EpochSolution solution = solutionAt(kOrigin, {100.0, -50.0, 2.0});
  const MapState state = datum.toMap(solution);
  EXPECT_LT((state.position_m - solution.position_enu_m).norm(), 1e-6);
  EXPECT_LT(state.orientation_body_to_map.angularDistance(solution.orientation_body_to_enu), 1e-9);
  ASSERT_TRUE(datum.datum().has_value());
  EXPECT_DOUBLE_EQ(datum.datum()->latitude_rad, kOrigin.latitude_rad);
}

TEST(MapFrameOutput, AConfiguredDatumExpressesTheSamePointInItsFrame) {
  MapDatum datum;
  const geodesy::Geodetic elsewhere{geodesy::degToRad(22.31), geodesy::degToRad(114.16), 0.0};
  datum.setDatum(elsewhere);
  const estimator::EpochSolution solution = solutionAt(kOrigin, {100.0, -50.0, 2.0});
  const MapState state = datum.toMap(solution);
  const geodesy::LocalEnuFrame map(elsewhere);
  EXPECT_LT((map.enuToEcef(state.position_m) - solution.position_ecef_m).norm(), 1e-6);
  // A vector keeps its direction in ECEF.
  const geodesy::LocalEnuFrame origin(kOrigin);
  EXPECT_LT((map.rotateEnuToEcef(state.velocity_map_m_per_s) - origin.rotateEnuToEcef(solution.velocity_enu_m_per_s)).norm(),
            1e-9);
  datum.reset();
  EXPECT_TRUE(datum.configured()) << "a configured datum survives a reset";
}

TEST(MapFrameOutput, CovarianceBlocksGoWhereTheMessagesExpectThem) {
  estimator::EpochSolution solution = solutionAt(kOrigin, {0.0, 0.0, 0.0});
  solution.covariance_valid = true;
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();
  covariance.diagonal() << 4.0, 9.0, 16.0, 0.01, 0.04, 0.09, 1e-4, 4e-4, 9e-4;
  covariance(0, 6) = covariance(6, 0) = 1e-3;  // position x - orientation x correlation
  solution.covariance_position_velocity_orientation = covariance;
  MapDatum datum;
  const MapState state = datum.toMap(solution);
  const std::array<double, 36> pose = poseCovariance(state);
  EXPECT_NEAR(pose[0], 4.0, 1e-9);
  EXPECT_NEAR(pose[7], 9.0, 1e-9);
  EXPECT_NEAR(pose[14], 16.0, 1e-9);
  EXPECT_NEAR(pose[21], 1e-4, 1e-12);
  EXPECT_NEAR(pose[35], 9e-4, 1e-12);
  EXPECT_NEAR(pose[3], 1e-3, 1e-12);  // row x, column rotation x
  const FixCovariance fix = fixCovariance(solution);
  EXPECT_EQ(fix.type, 3);  // KNOWN
  EXPECT_NEAR(fix.covariance[0], 4.0, 1e-6);
  EXPECT_NEAR(fix.covariance[4], 9.0, 1e-6);
  EXPECT_NEAR(fix.covariance[8], 16.0, 1e-6);

  solution.covariance_valid = false;
  solution.position_std_enu_m = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_EQ(fixCovariance(solution).type, 2);  // DIAGONAL_KNOWN
  const std::array<double, 36> approximated = poseCovariance(datum.toMap(solution));
  EXPECT_DOUBLE_EQ(approximated[7], 4.0);
  EXPECT_DOUBLE_EQ(approximated[21], kUnknownVariance) << "orientation unknown without the covariance";
  solution.position_std_enu_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(fixCovariance(solution).type, 0);  // UNKNOWN
}

TEST(MapFrameOutput, BodyVelocityCovarianceMatchesAFiniteDifferenceJacobian) {
  estimator::EpochSolution solution = solutionAt(kOrigin, {0.0, 0.0, 0.0});
  solution.covariance_valid = true;
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Identity() * 1e-6;
  covariance.block<3, 3>(3, 3) = Eigen::Vector3d(0.04, 0.01, 0.02).asDiagonal();
  covariance.block<3, 3>(6, 6) = Eigen::Vector3d(1e-3, 2e-3, 5e-3).asDiagonal();
  solution.covariance_position_velocity_orientation = covariance;
  MapDatum datum;
  const MapState state = datum.toMap(solution);
  const std::array<double, 36> twist = twistCovariance(state);
  // v_body(dv, theta) = (Exp(theta) R)^T (v + dv), differentiated numerically.
  const Eigen::Matrix3d rotation = state.orientation_body_to_map.toRotationMatrix();
  const auto body_velocity = [&](const Eigen::Matrix<double, 6, 1>& x) {
    const Eigen::Vector3d theta = x.tail<3>();
    const Eigen::Matrix3d perturbed =
        (theta.norm() > 0 ? Eigen::AngleAxisd(theta.norm(), theta.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity()) *
        rotation;
    return Eigen::Vector3d(perturbed.transpose() * (state.velocity_map_m_per_s + x.head<3>()));
  };
  Eigen::Matrix<double, 3, 6> jacobian;
  const double step = 1e-6;
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> plus = Eigen::Matrix<double, 6, 1>::Zero(), minus = plus;
    plus(k) = step;
    minus(k) = -step;
    jacobian.col(k) = (body_velocity(plus) - body_velocity(minus)) / (2.0 * step);
  }
  Eigen::Matrix<double, 6, 6> velocity_orientation;
  velocity_orientation << covariance.block<3, 3>(3, 3), covariance.block<3, 3>(3, 6), covariance.block<3, 3>(6, 3),
      covariance.block<3, 3>(6, 6);
  const Eigen::Matrix3d expected = jacobian * velocity_orientation * jacobian.transpose();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(twist[static_cast<std::size_t>(6 * r + c)], expected(r, c), 1e-8) << r << c;
  }
  EXPECT_DOUBLE_EQ(twist[21], kUnknownVariance) << "angular velocity is not estimated";
}

}  // namespace
}  // namespace rfgo::app
