// The preintegration's time-shift model (Preintegration::timeShiftJacobian, setTimeShiftStd): the Jacobian
// against a finite difference of the deltas over a shifted interval, and the modelled covariance covering the
// error an IMU stamped early gives at an onset of acceleration, also when the IMU is turned about the vertical.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>

#include "imu_test_motion.h"
#include "rfgo/imu/preintegration.h"
#include "rfgo/imu/so3.h"

namespace rfgo::imu {
namespace {

constexpr double kStart = 1240000000.0;  // GPST [s]

std::unique_ptr<Preintegration> integrate(const std::vector<ImuSample>& samples, double start_s, double end_s) {
  return preintegrateBuffer(samples, start_s, end_s, PreintegrationOptions(), ImuNoiseParameters(), ImuBias());
}

/// (rotation, velocity, position) difference of `b` from `a`, rotation as the right perturbation Log(ΔR_aᵀ ΔR_b).
Eigen::Matrix<double, 9, 1> difference(const Preintegration& a, const Preintegration& b) {
  Eigen::Matrix<double, 9, 1> d;
  d.segment<3>(0) = rotationLog(a.deltaRotationMatrix().transpose() * b.deltaRotationMatrix());
  d.segment<3>(3) = b.deltaVelocity() - a.deltaVelocity();
  d.segment<3>(6) = b.deltaPosition() - a.deltaPosition();
  return d;
}

/// `first_block`: the first of (rotation 0, velocity 1, position 2) the motion exercises.
void expectJacobianMatchesFiniteDifference(const test::Motion& motion, const char* name, int first_block = 0) {
  const auto samples = test::sampleMotion(motion, kStart, test::regularOffsets(4.0, 200.0));
  const double step_s = 1e-3;
  const auto centre = integrate(samples, kStart + 1.0, kStart + 2.0);
  const auto later = integrate(samples, kStart + 1.0 + step_s, kStart + 2.0 + step_s);
  const auto earlier = integrate(samples, kStart + 1.0 - step_s, kStart + 2.0 - step_s);
  const Eigen::Matrix<double, 9, 1> numeric =
      (difference(*centre, *later) - difference(*centre, *earlier)) / (2.0 * step_s);
  const Eigen::Matrix<double, 9, 1> analytic = centre->timeShiftJacobian();
  for (int block = first_block; block < 3; ++block) {
    const Eigen::Vector3d n = numeric.segment<3>(3 * block), a = analytic.segment<3>(3 * block);
    std::printf("%s block %d: finite difference (%.4f %.4f %.4f), Jacobian (%.4f %.4f %.4f)\n", name, block, n.x(), n.y(),
                n.z(), a.x(), a.y(), a.z());
    ASSERT_GT(n.norm(), 1e-3) << name << " block " << block << ": the motion must exercise it";
    EXPECT_LT((a - n).norm(), 0.01 * n.norm()) << name << " block " << block;
  }
}

TEST(PreintegrationTimeShift, JacobianMatchesAFiniteDifferenceOfTheShiftedInterval) {
  const Eigen::Matrix3d tilted = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  expectJacobianMatchesFiniteDifference(
      test::coning(0.3, 0.3, tilted, Eigen::Vector3d(0.5, -0.2, 0.1), Eigen::Vector3d(4.0, 1.0, 0.0)), "coning");
  expectJacobianMatchesFiniteDifference(
      test::constantAccelerationYawRate(0.4, Eigen::Vector3d(1.2, 0.4, 0.1), tilted, Eigen::Vector3d(6.0, -2.0, 0.0)),
      "yawing", 1);  // a constant body rate: the rotation delta does not change with the shift
}

/// At rest until 1 s, then 1.5 m/s^2 forward along the body x axis turned by `yaw` [rad] from ENU east.
test::Motion pullAway(double yaw) {
  test::Motion motion;
  const Eigen::Vector3d gravity = motion.gravity;
  motion.state = [=](double tau) {
    const double moving_s = std::max(0.0, tau - 1.0);
    const Eigen::Matrix3d rotation = test::rotationZ(yaw);
    test::MotionState state;
    state.rotation = rotation;
    state.velocity = rotation * Eigen::Vector3d(1.5 * moving_s, 0.0, 0.0);
    state.position = rotation * Eigen::Vector3d(0.75 * moving_s * moving_s, 0.0, 0.0);
    state.angular_rate_body = Eigen::Vector3d::Zero();
    state.specific_force_body = Eigen::Vector3d(tau >= 1.0 ? 1.5 : 0.0, 0.0, 0.0) - rotation.transpose() * gravity;
    return state;
  };
  return motion;
}

/// The velocity and position errors of `pre` against the motion's true deltas over its interval.
Eigen::Matrix<double, 6, 1> velocityPositionError(const Preintegration& pre, const test::Motion& truth) {
  const test::MotionState i = truth.state(pre.startTime() - kStart);
  const test::MotionState j = truth.state(pre.endTime() - kStart);
  const double dt = pre.deltaTime();
  const Eigen::Matrix3d to_body = i.rotation.transpose();
  Eigen::Matrix<double, 6, 1> error;
  error.head<3>() = pre.deltaVelocity() - to_body * (j.velocity - i.velocity - truth.gravity * dt);
  error.tail<3>() = pre.deltaPosition() - to_body * (j.position - i.position - i.velocity * dt - 0.5 * truth.gravity * dt * dt);
  return error;
}

/// sqrt(eᵀ Σ⁻¹ e) with the velocity and position block of the factor's covariance.
double mahalanobis(const Preintegration& pre, const Eigen::Matrix<double, 6, 1>& error) {
  const Eigen::Matrix<double, 6, 6> covariance = pre.factorCovariance().block<6, 6>(3, 3);
  return std::sqrt(error.dot(covariance.ldlt().solve(error)));
}

// An IMU stamped 0.3 s early shows a vehicle pulling away at 0.7 s that does so at 1 s: over [0.5, 1.5] s its
// deltas are 0.45 m/s and 0.2 m too large. The white-noise covariance calls that dozens of sigma; with the offset
// modelled at sigma 0.3 s it lies within 3, and so does the same error turned 90 deg about the vertical (the
// model is isotropic in the horizontal: at start-up the heading and the mounting are not known either).
TEST(PreintegrationTimeShift, TheModelledOffsetCoversAnIMUStampedEarlyAtAnOnsetOfMotion) {
  const double offset_s = 0.3;
  const test::Motion motion = pullAway(0.0);
  std::vector<ImuSample> samples = test::sampleMotion(motion, kStart, test::regularOffsets(3.0, 100.0));
  for (ImuSample& sample : samples) sample.time_s -= offset_s;
  const auto pre = integrate(samples, kStart + 0.5, kStart + 1.5);
  const Eigen::Matrix<double, 6, 1> error = velocityPositionError(*pre, motion);
  Eigen::Matrix<double, 6, 1> turned;
  turned << test::rotationZ(M_PI / 2.0) * error.head<3>(), test::rotationZ(M_PI / 2.0) * error.tail<3>();
  const double unmodelled = mahalanobis(*pre, error), unmodelled_turned = mahalanobis(*pre, turned);
  pre->setTimeShiftStd(offset_s, Eigen::Vector3d::UnitZ());
  const double modelled = mahalanobis(*pre, error), modelled_turned = mahalanobis(*pre, turned);
  std::printf("velocity error %.2f m/s, position error %.2f m: %.1f sigma unmodelled, %.2f modelled; turned 90 deg: "
              "%.1f and %.2f\n", error.head<3>().norm(), error.tail<3>().norm(), unmodelled, modelled, unmodelled_turned,
              modelled_turned);
  EXPECT_NEAR(error.head<3>().norm(), 0.45, 0.02);
  EXPECT_GT(unmodelled, 20.0);
  EXPECT_GT(unmodelled_turned, 20.0);
  EXPECT_LT(modelled, 3.0);
  EXPECT_LT(modelled_turned, 3.0);
}

TEST(PreintegrationTimeShift, TheModelIsOffByDefaultAndRejectsABadVertical) {
  const auto samples = test::sampleMotion(pullAway(0.0), kStart, test::regularOffsets(3.0, 100.0));
  const auto pre = integrate(samples, kStart + 0.5, kStart + 1.5);
  const Eigen::Matrix<double, 15, 15> white = pre->factorCovariance();
  EXPECT_EQ(pre->timeShiftStd(), 0.0);
  pre->setTimeShiftStd(0.2, Eigen::Vector3d::UnitZ());
  EXPECT_GT(pre->factorCovariance()(3, 3), white(3, 3));
  pre->setTimeShiftStd(0.0, Eigen::Vector3d::UnitZ());
  EXPECT_EQ((pre->factorCovariance() - white).norm(), 0.0);
  EXPECT_THROW(pre->setTimeShiftStd(0.2, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(pre->setTimeShiftStd(-1.0, Eigen::Vector3d::UnitZ()), std::invalid_argument);
}

}  // namespace
}  // namespace rfgo::imu
