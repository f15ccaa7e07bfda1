// The wheel-speed, non-holonomic and odometer-scale factors: residuals of known motions, and Jacobians
// against central differences.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

#include "numeric_jacobian.h"
#include "rfgo/estimator/vehicle_motion_factors.h"

namespace rfgo::estimator {
namespace {

std::vector<double> coefficientsOf(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

// A car heading north-east (yaw 45 deg from east, counter-clockwise), pitched up 2 deg, driving 10 m/s forward.
struct CarState {
  Eigen::Quaterniond orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitZ()) *
                                                      Eigen::AngleAxisd(-2.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()));
  Eigen::Vector3d velocity_body = Eigen::Vector3d(10.0, 0.0, 0.0);
  std::vector<double> biases = {0.01, -0.02, 0.03, 0.001, -0.002, 0.003};
  std::vector<double> velocityEnu() const {
    const Eigen::Vector3d v = orientation * velocity_body;
    return {v.x(), v.y(), v.z()};
  }
};

TEST(WheelSpeedFactor, ResidualIsTheForwardSpeedMinusTheScaledMeasurement) {
  const CarState car;
  OdometerGeometry geometry;
  geometry.angular_rate_body_rad_per_s = Eigen::Vector3d(0.0, 0.0, 0.0) + Eigen::Vector3d(0.001, -0.002, 0.003);  // = bias
  const WheelSpeedFactor factor(10.3, 0.05, geometry);
  const std::vector<double> q = coefficientsOf(car.orientation), v = car.velocityEnu(), scale = {0.97};
  const double* blocks[] = {q.data(), v.data(), car.biases.data(), scale.data()};
  double residual = 0.0;
  ASSERT_TRUE(factor.Evaluate(blocks, &residual, nullptr));
  EXPECT_NEAR(residual, (10.0 - 0.97 * 10.3) / 0.05, 1e-9);
}

TEST(NonHolonomicFactor, ZeroForForwardMotionAndTheLeverArmVelocityInATurn) {
  const CarState car;
  OdometerGeometry geometry;
  geometry.lever_arm_body_m = Eigen::Vector3d(-1.2, 0.0, -0.5);  // the rear axle behind and below the IMU
  const std::vector<double> q = coefficientsOf(car.orientation), v = car.velocityEnu();
  std::vector<double> no_bias(6, 0.0);
  const double* blocks[] = {q.data(), v.data(), no_bias.data()};
  double residuals[2];
  const NonHolonomicFactor straight(0.1, 0.05, geometry);
  ASSERT_TRUE(straight.Evaluate(blocks, residuals, nullptr));
  EXPECT_NEAR(residuals[0], 0.0, 1e-12);
  EXPECT_NEAR(residuals[1], 0.0, 1e-12);
  // Turning left at 0.2 rad/s: the rear axle 1.2 m behind moves right at 0.24 m/s relative to the IMU.
  geometry.angular_rate_body_rad_per_s = Eigen::Vector3d(0.0, 0.0, 0.2);
  const NonHolonomicFactor turning(0.1, 0.05, geometry);
  ASSERT_TRUE(turning.Evaluate(blocks, residuals, nullptr));
  EXPECT_NEAR(residuals[0] * 0.1, -0.24, 1e-12);
  EXPECT_NEAR(residuals[1], 0.0, 1e-12);
}

TEST(VehicleMotionFactors, JacobiansMatchCentralDifferences) {
  CarState car;
  car.velocity_body = Eigen::Vector3d(8.0, 0.3, -0.1);  // some slip and heave: every Jacobian term counts
  OdometerGeometry geometry;
  geometry.lever_arm_body_m = Eigen::Vector3d(-1.1, 0.4, -1.3);
  geometry.angular_rate_body_rad_per_s = Eigen::Vector3d(0.05, -0.1, 0.3);
  const std::vector<std::vector<double>> state = {coefficientsOf(car.orientation), car.velocityEnu(), car.biases};
  const WheelSpeedFactor wheel(7.9, 0.05, geometry);
  const NonHolonomicFactor nhc(0.1, 0.05, geometry);
  std::vector<std::vector<double>> wheel_blocks = state;
  wheel_blocks.push_back({1.02});
  for (const auto& [cost, blocks] : {std::pair<const ceres::CostFunction*, std::vector<std::vector<double>>>{&wheel, wheel_blocks},
                                     {&nhc, state}}) {
    std::vector<test::RowMajorMatrix> numeric;
    const auto analytic = test::compareJacobians(*cost, blocks, &numeric);
    for (std::size_t b = 0; b < analytic.size(); ++b) {
      EXPECT_LT((analytic[b] - numeric[b]).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + numeric[b].cwiseAbs().maxCoeff()))
          << "block " << b << "\nanalytic\n" << analytic[b] << "\nnumeric\n" << numeric[b];
    }
  }
}

TEST(OdometerScaleRandomWalkFactor, WhitensTheChangeByTheRandomWalkOverTheInterval) {
  const OdometerScaleRandomWalkFactor factor(4.0, 1e-3);
  const std::vector<std::vector<double>> blocks = {{1.0}, {1.004}};
  std::vector<test::RowMajorMatrix> numeric;
  const auto analytic = test::compareJacobians(factor, blocks, &numeric);
  const double* pointers[] = {blocks[0].data(), blocks[1].data()};
  double residual = 0.0;
  factor.Evaluate(pointers, &residual, nullptr);
  EXPECT_NEAR(residual, 0.004 / (1e-3 * 2.0), 1e-9);
  for (std::size_t b = 0; b < 2; ++b) EXPECT_NEAR(analytic[b](0, 0), numeric[b](0, 0), 1e-6);
}

}  // namespace
}  // namespace rfgo::estimator
