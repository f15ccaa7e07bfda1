#pragma once
/// @file doppler_factor.h
/// DopplerFactor: constrains a keyframe's velocity (and, through the line of sight, its position) and the
/// receiver clock drift by one Doppler-derived range rate.
///
///   r = ( rate_corrected - ( rate(p_sat, v_sat, p_rx, v_rx) + drift_m_per_s ) ) / sigma
/// with rate = gnss::modelledRangeRateMPerS (observation_model.h) and rate_corrected the measurement's
/// corrected range rate (Doppler range rate + satellite clock drift).
///
/// The antenna lever arm is neglected for velocity (its rotation-induced velocity |w x l| is below the
/// Doppler noise for a vehicle antenna within ~1 m of the IMU).
/// Parameter blocks: position p [3] (ENU, m), velocity v [3] (ENU, m/s), clock drift [1] (m/s). Residual: 1.

#include <ceres/sized_cost_function.h>

#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/gnss_measurement.h"

namespace rfgo::estimator {

class DopplerFactor final : public ceres::SizedCostFunction<1, 3, 3, 1> {
 public:
  DopplerFactor(const GnssMeasurement& measurement, const geodesy::LocalEnuFrame& frame);

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  /// Unwhitened residual [m/s].
  double residualMetresPerSecond(const double* position_enu, const double* velocity_enu, const double* drift) const;

 private:
  GnssMeasurement measurement_;
  Eigen::Vector3d origin_ecef_m_;
  Eigen::Matrix3d enu_to_ecef_;
};

}  // namespace rfgo::estimator
