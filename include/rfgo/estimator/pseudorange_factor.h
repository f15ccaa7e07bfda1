#pragma once
/// @file pseudorange_factor.h
/// PseudorangeFactor: constrains a keyframe's antenna position and the receiver clock bias of the
/// satellite's constellation by one pseudorange.
///
///   r = ( rho_corrected - ( range(p_sat, p_antenna_ecef) + clock_bias_m ) ) / sigma
/// with range = gnss::modelledRangeM (observation_model.h: distance + Sagnac) and rho_corrected the
/// measurement's corrected pseudorange.
///   p_antenna_ecef = origin_ecef + R_enu_to_ecef * ( p_enu + R(q) * lever_arm_body )
///
/// Parameter blocks: position p [3] (ENU, m), orientation q [4] (body to ENU, x y z w),
/// receiver clock bias of the constellation [1] (metres, c * dt_rx). Residual: 1, whitened.

#include <ceres/sized_cost_function.h>

#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/gnss_measurement.h"
#include "rfgo/estimator/receiver_geometry.h"

namespace rfgo::estimator {

class PseudorangeFactor final : public ceres::SizedCostFunction<1, 3, 4, 1> {
 public:
  /// @param lever_arm_body_m antenna position in the body frame [m]
  PseudorangeFactor(const GnssMeasurement& measurement, const geodesy::LocalEnuFrame& frame,
                    const Eigen::Vector3d& lever_arm_body_m);

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  /// Unwhitened residual [m] at the given states (for status reporting).
  double residualMetres(const double* position_enu, const double* orientation_xyzw, const double* clock_bias_m) const;
  const GnssMeasurement& measurement() const { return measurement_; }
  /// The antenna is at the body origin: the residual does not depend on the orientation.
  bool leverArmIsZero() const { return antenna_range_.leverArmIsZero(); }

 private:
  GnssMeasurement measurement_;
  AntennaRange antenna_range_;
};

}  // namespace rfgo::estimator
