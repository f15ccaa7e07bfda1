// The standstill factors (zero velocity, zero rotation) against finite differences and their closed forms, and the
// heading gauge manifold that holds the yaw of a window at rest.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "numeric_jacobian.h"
#include "rfgo/estimator/heading_gauge_manifold.h"
#include "rfgo/estimator/zero_velocity_factor.h"
#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/imu/so3.h"

namespace rfgo::estimator {
namespace {

std::vector<double> coefficientsOf(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

TEST(ZeroVelocityFactor, ResidualIsTheWhitenedVelocity) {
  const ZeroVelocityFactor factor(0.02);
  const double velocity[3] = {0.1, -0.04, 0.002};
  const double* parameters[] = {velocity};
  double residual[3];
  ASSERT_TRUE(factor.Evaluate(parameters, residual, nullptr));
  EXPECT_NEAR(residual[0], 5.0, 1e-12);
  EXPECT_NEAR(residual[1], -2.0, 1e-12);
  EXPECT_NEAR(residual[2], 0.1, 1e-12);
  std::vector<test::RowMajorMatrix> numeric;
  const auto analytic = test::compareJacobians(factor, {{0.1, -0.04, 0.002}}, &numeric);
  EXPECT_LT((analytic[0] - numeric[0]).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(ZeroRotationFactor, ResidualIsTheRelativeRotationVector) {
  const ZeroRotationFactor factor(0.002);
  const Eigen::Quaterniond q_i(Eigen::AngleAxisd(1.2, Eigen::Vector3d(0.2, -0.3, 1.0).normalized()));
  const Eigen::Vector3d relative(0.004, -0.002, 0.01);  // a small rotation in the body frame of i
  const Eigen::Quaterniond q_j = q_i * Eigen::Quaterniond(Eigen::AngleAxisd(relative.norm(), relative.normalized()));
  const std::vector<double> block_i = coefficientsOf(q_i), block_j = coefficientsOf(q_j);
  const double* parameters[] = {block_i.data(), block_j.data()};
  double residual[3];
  ASSERT_TRUE(factor.Evaluate(parameters, residual, nullptr));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(residual[k], relative(k) / 0.002, 1e-9);
}

TEST(ZeroRotationFactor, JacobiansMatchNumericalDifferentiation) {
  const ZeroRotationFactor factor(0.002);
  // Far from zero too: the link must pull a wrong relative rotation back along the right direction.
  for (const double angle : {0.003, 0.4}) {
    const Eigen::Quaterniond q_i(Eigen::AngleAxisd(-0.7, Eigen::Vector3d(1.0, 0.5, 0.3).normalized()));
    const Eigen::Quaterniond q_j = q_i * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d(0.1, 0.9, -0.4).normalized()));
    std::vector<test::RowMajorMatrix> numeric;
    const auto analytic = test::compareJacobians(factor, {coefficientsOf(q_i), coefficientsOf(q_j)}, &numeric);
    for (int b = 0; b < 2; ++b) {
      EXPECT_LT((analytic[b] - numeric[b]).cwiseAbs().maxCoeff(), 1e-4 * numeric[b].cwiseAbs().maxCoeff())
          << "angle " << angle << " block " << b << "\n" << analytic[b] << "\n" << numeric[b];
    }
  }
}

// A tilted, turned orientation (body to ENU) for the manifold tests.
Eigen::Quaterniond tiltedOrientation() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitX()));
}

TEST(HeadingGaugeManifold, PlusTiltsAboutEastAndNorthOnly) {
  const HeadingGaugeManifold manifold;
  const std::vector<double> q = coefficientsOf(tiltedOrientation());
  const double delta[2] = {0.03, -0.05};  // [rad] about east, north
  std::vector<double> moved(4);
  ASSERT_TRUE(manifold.Plus(q.data(), delta, moved.data()));
  const Eigen::Vector3d turn_enu = imu::quaternionLog(Eigen::Map<const Eigen::Quaterniond>(moved.data()) *
                                                      Eigen::Map<const Eigen::Quaterniond>(q.data()).conjugate());
  EXPECT_NEAR(turn_enu.x(), 0.03, 1e-12);
  EXPECT_NEAR(turn_enu.y(), -0.05, 1e-12);
  EXPECT_NEAR(turn_enu.z(), 0.0, 1e-12) << "no rotation about the vertical";
  double back[2];
  ASSERT_TRUE(manifold.Minus(moved.data(), q.data(), back));
  EXPECT_NEAR(back[0], 0.03, 1e-12);
  EXPECT_NEAR(back[1], -0.05, 1e-12);
}

TEST(HeadingGaugeManifold, JacobiansMatchFiniteDifferencesAndInvertEachOther) {
  const HeadingGaugeManifold manifold;
  std::vector<double> q = coefficientsOf(tiltedOrientation());
  Eigen::Matrix<double, 4, 2, Eigen::RowMajor> plus_jacobian;
  Eigen::Matrix<double, 2, 4, Eigen::RowMajor> minus_jacobian;
  ASSERT_TRUE(manifold.PlusJacobian(q.data(), plus_jacobian.data()));
  ASSERT_TRUE(manifold.MinusJacobian(q.data(), minus_jacobian.data()));
  EXPECT_LT((minus_jacobian * plus_jacobian - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  const double step = 1e-6;
  for (int k = 0; k < 2; ++k) {
    double plus_delta[2] = {0.0, 0.0}, minus_delta[2] = {0.0, 0.0};
    plus_delta[k] = step;
    minus_delta[k] = -step;
    Eigen::Vector4d forward, backward;
    manifold.Plus(q.data(), plus_delta, forward.data());
    manifold.Plus(q.data(), minus_delta, backward.data());
    EXPECT_LT((plus_jacobian.col(k) - (forward - backward) / (2.0 * step)).cwiseAbs().maxCoeff(), 1e-8) << "column " << k;
  }
  for (int k = 0; k < 4; ++k) {  // Minus(y, q) about y = q, in the ambient coordinates of y
    std::vector<double> forward = q, backward = q;
    forward[k] += step;
    backward[k] -= step;
    double ahead[2], behind[2];
    manifold.Minus(forward.data(), q.data(), ahead);
    manifold.Minus(backward.data(), q.data(), behind);
    for (int r = 0; r < 2; ++r) EXPECT_NEAR(minus_jacobian(r, k), (ahead[r] - behind[r]) / (2.0 * step), 1e-8);
  }
}

// A solve that pulls an orientation towards one turned by 30 degrees about the vertical and tilted by 2 degrees:
// on the full manifold it reaches it; on the heading gauge it tilts but does not turn.
TEST(HeadingGaugeManifold, HoldsTheYawOfASolve) {
  const Eigen::Quaterniond start = tiltedOrientation();
  const Eigen::Quaterniond target = Eigen::Quaterniond(Eigen::AngleAxisd(0.52, Eigen::Vector3d::UnitZ()) *
                                                       Eigen::AngleAxisd(0.035, Eigen::Vector3d::UnitX())) * start;
  const auto solve = [&](ceres::Manifold* manifold) {
    std::vector<double> fixed = coefficientsOf(target), moving = coefficientsOf(start);
    ceres::Problem::Options problem_options;
    problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    problem.AddParameterBlock(fixed.data(), 4, manifold);
    problem.AddParameterBlock(moving.data(), 4, manifold);
    problem.SetParameterBlockConstant(fixed.data());
    problem.AddResidualBlock(new ZeroRotationFactor(0.01), nullptr, fixed.data(), moving.data());
    ceres::Solver::Options options;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    EXPECT_EQ(summary.termination_type, ceres::CONVERGENCE);
    return imu::quaternionLog(Eigen::Map<const Eigen::Quaterniond>(moving.data()) * start.conjugate());  // turn, ENU
  };
  imu::OrientationManifold full;
  HeadingGaugeManifold gauge;
  const Eigen::Vector3d free_turn = solve(&full);
  const Eigen::Vector3d held_turn = solve(&gauge);
  EXPECT_LT((free_turn - imu::quaternionLog(target * start.conjugate())).norm(), 1e-6);
  // Each step turns about a horizontal axis; composed steps turn about the vertical to second order only
  // (0.035 rad of tilt: below 1e-3 rad, against the 0.52 rad that the full manifold turns).
  EXPECT_LT(std::abs(held_turn.z()), 1e-3) << "the gauge does not turn about the vertical";
  EXPECT_GT(held_turn.head<2>().norm(), 0.01) << "but it tilts towards the target";
}

}  // namespace
}  // namespace rfgo::estimator
