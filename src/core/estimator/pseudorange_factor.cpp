#include "rfgo/estimator/pseudorange_factor.h"

#include "rfgo/estimator/receiver_geometry.h"
#include "rfgo/gnss/observation_model.h"

namespace rfgo::estimator {

PseudorangeFactor::PseudorangeFactor(const GnssMeasurement& measurement, const geodesy::LocalEnuFrame& frame,
                                     const Eigen::Vector3d& lever_arm_body_m)
    : measurement_(measurement), antenna_range_(frame, lever_arm_body_m) {}

bool PseudorangeFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const double clock_bias_m = parameters[2][0];
  Eigen::RowVector3d d_range_d_position;
  Eigen::Matrix<double, 1, 4> d_range_d_orientation;
  const bool need_position = jacobians && jacobians[0], need_orientation = jacobians && jacobians[1];
  const double range =
      antenna_range_.rangeM(measurement_.satellite_position_ecef_m, parameters[0], parameters[1],
                            need_position ? &d_range_d_position : nullptr, need_orientation ? &d_range_d_orientation : nullptr);
  const double inverse_sigma = 1.0 / measurement_.pseudorange_sigma_m;
  residuals[0] = (measurement_.corrected_pseudorange_m - range - clock_bias_m) * inverse_sigma;
  if (jacobians) {
    if (jacobians[0]) Eigen::Map<Eigen::RowVector3d>{jacobians[0]} = -inverse_sigma * d_range_d_position;
    if (jacobians[1]) Eigen::Map<Eigen::Matrix<double, 1, 4>>{jacobians[1]} = -inverse_sigma * d_range_d_orientation;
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
