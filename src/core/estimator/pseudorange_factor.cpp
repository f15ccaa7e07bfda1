#include "rfgo/estimator/pseudorange_factor.h"

#include "rfgo/estimator/receiver_geometry.h"
#include "rfgo/gnss/observation_model.h"

namespace rfgo::estimator {

PseudorangeFactor::PseudorangeFactor(const GnssMeasurement& measurement, const geodesy::LocalEnuFrame& frame,
                                     const Eigen::Vector3d& lever_arm_body_m)
    : measurement_(measurement),
      origin_ecef_m_(frame.originEcef()),
      enu_to_ecef_(frame.ecefToEnuRotation().transpose()),
      lever_arm_body_m_(lever_arm_body_m),
      lever_arm_is_zero_(lever_arm_body_m.isZero(0.0)) {}

bool PseudorangeFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> position_enu(parameters[0]);
  const double* orientation = parameters[1];
  const double clock_bias_m = parameters[2][0];

  Eigen::Matrix<double, 3, 4> lever_derivative = Eigen::Matrix<double, 3, 4>::Zero();
  const bool need_orientation = jacobians && jacobians[1];
  const Eigen::Vector3d lever_enu =
      lever_arm_is_zero_ ? Eigen::Vector3d::Zero()
                         : rotateByQuaternion(orientation, lever_arm_body_m_, need_orientation ? &lever_derivative : nullptr);
  const Eigen::Vector3d antenna_ecef = origin_ecef_m_ + enu_to_ecef_ * (position_enu + lever_enu);
  Eigen::Vector3d range_gradient;
  const double range = gnss::modelledRangeM(measurement_.satellite_position_ecef_m, antenna_ecef, &range_gradient);
  const double inverse_sigma = 1.0 / measurement_.pseudorange_sigma_m;
  residuals[0] = (measurement_.corrected_pseudorange_m - range - clock_bias_m) * inverse_sigma;

  if (jacobians) {
    const Eigen::RowVector3d d_residual_d_enu = -inverse_sigma * range_gradient.transpose() * enu_to_ecef_;
    if (jacobians[0]) Eigen::Map<Eigen::RowVector3d>{jacobians[0]} = d_residual_d_enu;
    if (jacobians[1]) {
      Eigen::Map<Eigen::Matrix<double, 1, 4>>{jacobians[1]} = d_residual_d_enu * lever_derivative;
    }
    if (jacobians[2]) jacobians[2][0] = -inverse_sigma;
  }
  return true;
}

double PseudorangeFactor::residualMetres(const double* position_enu, const double* orientation_xyzw,
                                         const double* clock_bias_m) const {
  double residual = 0.0;
  const double* parameters[] = {position_enu, orientation_xyzw, clock_bias_m};
  Evaluate(parameters, &residual, nullptr);
  return residual * measurement_.pseudorange_sigma_m;
}

}  // namespace rfgo::estimator
