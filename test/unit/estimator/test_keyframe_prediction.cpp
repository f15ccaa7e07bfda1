// The one keyframe propagation and its covariance: the prediction against the closed form on a constant
// rate turn, and predictCovariance()'s Jacobians against central differences of predictKeyframe().
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>

#include "rfgo/estimator/keyframe_prediction.h"
#include "rfgo/imu/so3.h"

namespace rfgo::estimator {
namespace {

std::unique_ptr<imu::Preintegration> turningPreintegration(double duration_s) {
  imu::ImuNoiseParameters noise;
  auto preintegration = imu::Preintegration::create({}, noise, imu::ImuBias{}, 0.0);
  for (int i = 0; i <= static_cast<int>(duration_s * 100.0); ++i) {
    imu::ImuSample sample;
    sample.time_s = i * 0.01;
    sample.specific_force_m_per_s2 = Eigen::Vector3d(0.5, 0.2, 9.81);
    sample.angular_rate_rad_per_s = Eigen::Vector3d(0.01, -0.02, 0.3);
    preintegration->addSample(sample);
  }
  preintegration->finish(duration_s);
  return preintegration;
}

KeyframeBlocks someKeyframe() {
  KeyframeBlocks blocks;
  Eigen::Map<Eigen::Vector3d>(blocks.position_enu_m) = Eigen::Vector3d(10.0, -4.0, 2.0);
  Eigen::Map<Eigen::Vector3d>(blocks.velocity_enu_m_per_s) = Eigen::Vector3d(8.0, 3.0, -0.2);
  Eigen::Map<Eigen::Quaterniond>(blocks.orientation_xyzw) =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.1, 0.2, 1.0).normalized()));
  blocks.clock_bias_m[0] = 100.0;
  blocks.clock_drift_m_per_s[0] = 2.0;
  return blocks;
}

// [δp, δv, θ] of `a` against `b`, θ an ENU rotation vector: R_a = Exp(θ) R_b.
Eigen::Matrix<double, 9, 1> error(const KeyframeBlocks& a, const KeyframeBlocks& b) {
  Eigen::Matrix<double, 9, 1> e;
  e.segment<3>(0) = Eigen::Map<const Eigen::Vector3d>(a.position_enu_m) - Eigen::Map<const Eigen::Vector3d>(b.position_enu_m);
  e.segment<3>(3) = Eigen::Map<const Eigen::Vector3d>(a.velocity_enu_m_per_s) - Eigen::Map<const Eigen::Vector3d>(b.velocity_enu_m_per_s);
  const Eigen::Quaterniond qa = Eigen::Map<const Eigen::Quaterniond>(a.orientation_xyzw);
  const Eigen::Quaterniond qb = Eigen::Map<const Eigen::Quaterniond>(b.orientation_xyzw);
  e.segment<3>(6) = imu::quaternionLog(qa * qb.inverse());
  return e;
}

TEST(KeyframePrediction, AdvancesPositionVelocityAttitudeAndClocks) {
  const auto preintegration = turningPreintegration(1.0);
  const KeyframeBlocks previous = someKeyframe();
  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
  const KeyframeBlocks predicted = predictKeyframe(previous, *preintegration, gravity);
  const Eigen::Quaterniond r_i = Eigen::Map<const Eigen::Quaterniond>(previous.orientation_xyzw);
  const Eigen::Vector3d v_i = Eigen::Map<const Eigen::Vector3d>(previous.velocity_enu_m_per_s);
  const Eigen::Vector3d expected_velocity = v_i + gravity * 1.0 + r_i * preintegration->deltaVelocity();
  EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(predicted.velocity_enu_m_per_s) - expected_velocity).norm(), 1e-12);
  const Eigen::Quaterniond r_j = Eigen::Map<const Eigen::Quaterniond>(predicted.orientation_xyzw);
  EXPECT_LT(r_j.angularDistance(r_i * preintegration->deltaRotation()), 1e-12);
  EXPECT_DOUBLE_EQ(predicted.clock_bias_m[0], 102.0);  // bias + drift * 1 s
}

TEST(KeyframePrediction, CovarianceJacobiansMatchCentralDifferences) {
  const auto preintegration = turningPreintegration(0.8);
  const KeyframeBlocks previous = someKeyframe();
  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
  const imu::Preintegration::Delta delta = preintegration->corrected(imu::ImuBias{});
  const double dt = preintegration->deltaTime();
  const KeyframeBlocks nominal = predictKeyframe(previous, delta, dt, gravity);
  const double step = 1e-6;
  Eigen::Matrix<double, 9, 9> state_jacobian, noise_jacobian;
  for (int k = 0; k < 9; ++k) {
    Eigen::Matrix<double, 9, 1> state_error[2], noise_error[2];  // at +step and -step
    for (int sign = 0; sign < 2; ++sign) {
      const double h = sign == 0 ? step : -step;
      KeyframeBlocks perturbed = previous;  // state: p + δp, v + δv, Exp(θ) R
      if (k < 3) {
        perturbed.position_enu_m[k] += h;
      } else if (k < 6) {
        perturbed.velocity_enu_m_per_s[k - 3] += h;
      } else {
        Eigen::Map<Eigen::Quaterniond> q(perturbed.orientation_xyzw);
        q = imu::quaternionExp(Eigen::Vector3d::Unit(k - 6) * h) * q;
      }
      state_error[sign] = error(predictKeyframe(perturbed, delta, dt, gravity), nominal);
      imu::Preintegration::Delta noisy = delta;  // noise: ΔR Exp(δφ), Δv + δΔv, Δp + δΔp
      if (k < 3) {
        noisy.rotation = noisy.rotation * imu::quaternionExp(Eigen::Vector3d::Unit(k) * h);
      } else if (k < 6) {
        noisy.velocity(k - 3) += h;
      } else {
        noisy.position(k - 6) += h;
      }
      noise_error[sign] = error(predictKeyframe(previous, noisy, dt, gravity), nominal);
    }
    state_jacobian.col(k) = (state_error[0] - state_error[1]) / (2.0 * step);
    noise_jacobian.col(k) = (noise_error[0] - noise_error[1]) / (2.0 * step);
  }
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, 9, 9> root;
  for (int r = 0; r < 9; ++r) for (int c = 0; c < 9; ++c) root(r, c) = normal(random);
  const Eigen::Matrix<double, 9, 9> previous_covariance = root * root.transpose() * 0.01;
  const Eigen::Matrix<double, 9, 9> numeric = state_jacobian * previous_covariance * state_jacobian.transpose() +
                                              noise_jacobian * preintegration->covariance() * noise_jacobian.transpose();
  const Eigen::Matrix<double, 9, 9> analytic = predictCovariance(previous_covariance, previous, *preintegration);
  EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-6 * numeric.cwiseAbs().maxCoeff())
      << "analytic\n" << analytic << "\nnumeric\n" << numeric;
}

}  // namespace
}  // namespace rfgo::estimator
