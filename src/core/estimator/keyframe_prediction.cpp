#include "rfgo/estimator/keyframe_prediction.h"

#include <Eigen/Geometry>

#include "rfgo/imu/so3.h"

namespace rfgo::estimator {

KeyframeBlocks predictKeyframe(const KeyframeBlocks& previous, const imu::Preintegration::Delta& delta,
                               double delta_time_s, const Eigen::Vector3d& gravity_enu) {
  const double dt = delta_time_s;
  const Eigen::Quaterniond rotation_i = Eigen::Map<const Eigen::Quaterniond>(previous.orientation_xyzw).normalized();
  const Eigen::Map<const Eigen::Vector3d> position_i(previous.position_enu_m);
  const Eigen::Map<const Eigen::Vector3d> velocity_i(previous.velocity_enu_m_per_s);
  KeyframeBlocks predicted = previous;
  const Eigen::Quaterniond rotation_j = (rotation_i * delta.rotation).normalized();
  const Eigen::Vector3d velocity_j = velocity_i + gravity_enu * dt + rotation_i * delta.velocity;
  const Eigen::Vector3d position_j = position_i + velocity_i * dt + 0.5 * gravity_enu * dt * dt + rotation_i * delta.position;
  Eigen::Map<Eigen::Vector3d>(predicted.position_enu_m) = position_j;
  Eigen::Map<Eigen::Vector3d>(predicted.velocity_enu_m_per_s) = velocity_j;
  Eigen::Map<Eigen::Quaterniond>(predicted.orientation_xyzw) = rotation_j;
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    predicted.clock_bias_m[s] = previous.clock_bias_m[s] + previous.clock_drift_m_per_s[0] * dt;
  }
  return predicted;
}

KeyframeBlocks predictKeyframe(const KeyframeBlocks& previous, const imu::Preintegration& preintegration,
                               const Eigen::Vector3d& gravity_enu) {
  return predictKeyframe(previous, preintegration.corrected(imu::ImuBias::fromBlock(previous.imu_biases)),
                         preintegration.deltaTime(), gravity_enu);
}

Eigen::Matrix<double, 9, 9> predictCovariance(const Eigen::Matrix<double, 9, 9>& previous_covariance,
                                              const KeyframeBlocks& previous, const imu::Preintegration& preintegration) {
  // Errors: p_true = p + δp, v_true = v + δv, R_true = Exp(θ) R (ENU); the deltas' right perturbations
  // ΔR_true = ΔR Exp(δφ), Δv_true = Δv + δΔv, Δp_true = Δp + δΔp. To first order, with R_i x ≈ R_i x − [R_i x]× θ:
  //   δp_j = δp_i + Δt δv_i − [R_i Δp]× θ_i + R_i δΔp,  δv_j = δv_i − [R_i Δv]× θ_i + R_i δΔv,
  //   θ_j = θ_i + R_j δφ.
  const imu::Preintegration::Delta delta = preintegration.corrected(imu::ImuBias::fromBlock(previous.imu_biases));
  const double dt = preintegration.deltaTime();
  const Eigen::Matrix3d rotation_i =
      Eigen::Map<const Eigen::Quaterniond>(previous.orientation_xyzw).normalized().toRotationMatrix();
  const Eigen::Matrix3d rotation_j = rotation_i * delta.rotation.normalized().toRotationMatrix();
  Eigen::Matrix<double, 9, 9> state_jacobian = Eigen::Matrix<double, 9, 9>::Identity();
  state_jacobian.block<3, 3>(0, 3) = dt * Eigen::Matrix3d::Identity();
  state_jacobian.block<3, 3>(0, 6) = -imu::skew(rotation_i * delta.position);
  state_jacobian.block<3, 3>(3, 6) = -imu::skew(rotation_i * delta.velocity);
  // Preintegration noise order (δφ, δΔv, δΔp) into (p, v, θ).
  Eigen::Matrix<double, 9, 9> noise_jacobian = Eigen::Matrix<double, 9, 9>::Zero();
  noise_jacobian.block<3, 3>(0, 6) = rotation_i;
  noise_jacobian.block<3, 3>(3, 3) = rotation_i;
  noise_jacobian.block<3, 3>(6, 0) = rotation_j;
  Eigen::Matrix<double, 9, 9> covariance = state_jacobian * previous_covariance * state_jacobian.transpose() +
                                           noise_jacobian * preintegration.covariance() * noise_jacobian.transpose();
  return 0.5 * (covariance + covariance.transpose());
}

}  // namespace rfgo::estimator
