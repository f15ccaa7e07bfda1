// The standstill factors (zero velocity, zero rotation) against finite differences and their closed forms.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "numeric_jacobian.h"
#include "rfgo/estimator/zero_velocity_factor.h"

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

}  // namespace
}  // namespace rfgo::estimator
