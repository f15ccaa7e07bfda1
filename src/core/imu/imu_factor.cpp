#include "rfgo/imu/imu_factor.h"

#include <Eigen/Geometry>

#include <stdexcept>

#include "rfgo/imu/orientation_manifold.h"
#include "rfgo/imu/so3.h"

namespace rfgo::imu {
namespace {

// The parts of the residual shared by the value and the Jacobians.
struct ResidualTerms {
  Eigen::Matrix3d rotation_i_transpose;
  Eigen::Matrix3d rotation_j;
  Eigen::Vector3d velocity_term;  // R_iᵀ(v_j − v_i − gΔt)
  Eigen::Vector3d position_term;  // R_iᵀ(p_j − p_i − v_iΔt − ½gΔt²)
  Eigen::Vector3d gyro_correction;  // J_R^g δb_g
  Eigen::Matrix<double, 15, 1> residual;
};

ResidualTerms computeTerms(const Preintegration& pre, const Eigen::Vector3d& gravity,
                           double const* const* parameters) {
  const Eigen::Map<const Eigen::Vector3d> p_i(parameters[0]);
  const Eigen::Quaterniond q_i = Eigen::Map<const Eigen::Quaterniond>(parameters[1]).normalized();
  const Eigen::Map<const Eigen::Vector3d> v_i(parameters[2]);
  const ImuBias b_i = ImuBias::fromBlock(parameters[3]);
  const Eigen::Map<const Eigen::Vector3d> p_j(parameters[4]);
  const Eigen::Quaterniond q_j = Eigen::Map<const Eigen::Quaterniond>(parameters[5]).normalized();
  const Eigen::Map<const Eigen::Vector3d> v_j(parameters[6]);
  const ImuBias b_j = ImuBias::fromBlock(parameters[7]);

  const double dt = pre.deltaTime();
  const Eigen::Matrix<double, 9, 6>& jb = pre.biasJacobian();
  const Eigen::Vector3d delta_accel = b_i.accelerometer_m_per_s2 - pre.linearizationBias().accelerometer_m_per_s2;
  const Eigen::Vector3d delta_gyro = b_i.gyroscope_rad_per_s - pre.linearizationBias().gyroscope_rad_per_s;

  ResidualTerms terms;
  terms.rotation_i_transpose = q_i.toRotationMatrix().transpose();
  terms.rotation_j = q_j.toRotationMatrix();
  terms.velocity_term = terms.rotation_i_transpose * (v_j - v_i - gravity * dt);
  terms.position_term = terms.rotation_i_transpose * (p_j - p_i - v_i * dt - 0.5 * gravity * dt * dt);
  terms.gyro_correction = jb.block<3, 3>(0, 3) * delta_gyro;

  const Eigen::Quaterniond corrected_rotation = pre.deltaRotation() * quaternionExp(terms.gyro_correction);
  const Eigen::Quaterniond rotation_error = corrected_rotation.conjugate() * (q_i.conjugate() * q_j);
  terms.residual.segment<3>(kResidualRotation) = quaternionLog(rotation_error);
  terms.residual.segment<3>(kResidualVelocity) =
      terms.velocity_term -
      (pre.deltaVelocity() + jb.block<3, 3>(3, 0) * delta_accel + jb.block<3, 3>(3, 3) * delta_gyro);
  terms.residual.segment<3>(kResidualPosition) =
      terms.position_term -
      (pre.deltaPosition() + jb.block<3, 3>(6, 0) * delta_accel + jb.block<3, 3>(6, 3) * delta_gyro);
  terms.residual.segment<3>(kResidualAccelBias) = b_j.accelerometer_m_per_s2 - b_i.accelerometer_m_per_s2;
  terms.residual.segment<3>(kResidualGyroBias) = b_j.gyroscope_rad_per_s - b_i.gyroscope_rad_per_s;
  return terms;
}

// sqrt_information * jacobian, skipping the 3-row segments of the Jacobian that are zero (most blocks enter
// one to three of the five residual segments).
template <int Columns>
Eigen::Matrix<double, 15, Columns> whiten(const Eigen::Matrix<double, 15, 15>& sqrt_information,
                                          const Eigen::Matrix<double, 15, Columns>& jacobian) {
  Eigen::Matrix<double, 15, Columns> whitened = Eigen::Matrix<double, 15, Columns>::Zero();
  for (int segment = 0; segment < 15; segment += 3) {
    const auto rows = jacobian.template middleRows<3>(segment);
    if (rows.isZero(0.0)) continue;
    whitened += sqrt_information.template middleCols<3>(segment).lazyProduct(rows);
  }
  return whitened;
}

template <int Columns>
void storeJacobian(double* destination, const Eigen::Matrix<double, 15, Columns>& jacobian) {
  Eigen::Map<Eigen::Matrix<double, 15, Columns, Eigen::RowMajor>> map(destination);
  map = jacobian;
}

}  // namespace

ImuFactor::ImuFactor(std::shared_ptr<const Preintegration> preintegration, const Eigen::Vector3d& gravity_enu_m_per_s2)
    : preintegration_(std::move(preintegration)), gravity_enu_m_per_s2_(gravity_enu_m_per_s2) {
  if (!preintegration_ || !preintegration_->finished()) {
    throw std::invalid_argument("ImuFactor needs a finished Preintegration");
  }
}

Eigen::Matrix<double, 15, 1> ImuFactor::unwhitenedResidual(double const* const* parameters) const {
  return computeTerms(*preintegration_, gravity_enu_m_per_s2_, parameters).residual;
}

bool ImuFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Preintegration& pre = *preintegration_;
  const ResidualTerms terms = computeTerms(pre, gravity_enu_m_per_s2_, parameters);
  const Eigen::Matrix<double, 15, 15>& sqrt_information = pre.sqrtInformation();
  Eigen::Map<Eigen::Matrix<double, 15, 1>> whitened_residual(residuals);
  whitened_residual = sqrt_information * terms.residual;
  if (jacobians == nullptr) return true;

  const double dt = pre.deltaTime();
  const Eigen::Matrix<double, 9, 6>& jb = pre.biasJacobian();
  const Eigen::Vector3d rotation_residual = terms.residual.segment<3>(kResidualRotation);
  const Eigen::Matrix3d jr_inverse = rightJacobianInverse(rotation_residual);
  const Eigen::Matrix3d& ri_t = terms.rotation_i_transpose;
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  using Jacobian15x3 = Eigen::Matrix<double, 15, 3>;

  // Tangent Jacobians (unwhitened) of each block.
  if (jacobians[0] != nullptr) {  // p_i
    Jacobian15x3 j = Jacobian15x3::Zero();
    j.block<3, 3>(kResidualPosition, 0) = -ri_t;
    storeJacobian<3>(jacobians[0], whiten(sqrt_information, j));
  }
  if (jacobians[1] != nullptr) {  // q_i (right perturbation), mapped to the ambient q[4]
    Jacobian15x3 j = Jacobian15x3::Zero();
    j.block<3, 3>(kResidualRotation, 0) = -jr_inverse * terms.rotation_j.transpose() * ri_t.transpose();
    j.block<3, 3>(kResidualVelocity, 0) = skew(terms.velocity_term);
    j.block<3, 3>(kResidualPosition, 0) = skew(terms.position_term);
    const Eigen::Quaterniond q_i = Eigen::Map<const Eigen::Quaterniond>(parameters[1]).normalized();
    const Jacobian15x3 whitened = whiten(sqrt_information, j);
    storeJacobian<4>(jacobians[1],
        tangentToAmbientJacobian<15>(whitened, q_i.coeffs().data()));
  }
  if (jacobians[2] != nullptr) {  // v_i
    Jacobian15x3 j = Jacobian15x3::Zero();
    j.block<3, 3>(kResidualVelocity, 0) = -ri_t;
    j.block<3, 3>(kResidualPosition, 0) = -ri_t * dt;
    storeJacobian<3>(jacobians[2], whiten(sqrt_information, j));
  }
  if (jacobians[3] != nullptr) {  // b_i = (b_a, b_g)
    Eigen::Matrix<double, 15, 6> j = Eigen::Matrix<double, 15, 6>::Zero();
    const Eigen::Matrix3d rotation_error = rotationExp(rotation_residual);
    j.block<3, 3>(kResidualRotation, 3) =
        -jr_inverse * rotation_error.transpose() * rightJacobian(terms.gyro_correction) * jb.block<3, 3>(0, 3);
    j.block<3, 3>(kResidualVelocity, 0) = -jb.block<3, 3>(3, 0);
    j.block<3, 3>(kResidualVelocity, 3) = -jb.block<3, 3>(3, 3);
    j.block<3, 3>(kResidualPosition, 0) = -jb.block<3, 3>(6, 0);
    j.block<3, 3>(kResidualPosition, 3) = -jb.block<3, 3>(6, 3);
    j.block<3, 3>(kResidualAccelBias, 0) = -identity;
    j.block<3, 3>(kResidualGyroBias, 3) = -identity;
    storeJacobian<6>(jacobians[3], whiten(sqrt_information, j));
  }
  if (jacobians[4] != nullptr) {  // p_j
    Jacobian15x3 j = Jacobian15x3::Zero();
    j.block<3, 3>(kResidualPosition, 0) = ri_t;
    storeJacobian<3>(jacobians[4], whiten(sqrt_information, j));
  }
  if (jacobians[5] != nullptr) {  // q_j
    Jacobian15x3 j = Jacobian15x3::Zero();
    j.block<3, 3>(kResidualRotation, 0) = jr_inverse;
    const Eigen::Quaterniond q_j = Eigen::Map<const Eigen::Quaterniond>(parameters[5]).normalized();
    const Jacobian15x3 whitened = whiten(sqrt_information, j);
    storeJacobian<4>(jacobians[5],
        tangentToAmbientJacobian<15>(whitened, q_j.coeffs().data()));
  }
  if (jacobians[6] != nullptr) {  // v_j
    Jacobian15x3 j = Jacobian15x3::Zero();
    j.block<3, 3>(kResidualVelocity, 0) = ri_t;
    storeJacobian<3>(jacobians[6], whiten(sqrt_information, j));
  }
  if (jacobians[7] != nullptr) {  // b_j
    Eigen::Matrix<double, 15, 6> j = Eigen::Matrix<double, 15, 6>::Zero();
    j.block<3, 3>(kResidualAccelBias, 0) = identity;
    j.block<3, 3>(kResidualGyroBias, 3) = identity;
    storeJacobian<6>(jacobians[7], whiten(sqrt_information, j));
  }
  return true;
}

}  // namespace rfgo::imu
