#pragma once
/// @file time_differenced_carrier_phase_factor.h
/// TimeDifferencedCarrierPhaseFactor (TDCP): constrains the change of the antenna position between two
/// consecutive keyframes i and j, and the change of the receiver clock bias of the satellite's constellation,
/// by the change of one satellite's carrier phase over a continuous lock (gnss/carrier_phase.h):
///
///   r = ( (Phi_j - Phi_i) - (range_j - range_i) - (b_j - b_i) ) / sigma,     sigma^2 = sigma_i^2 + sigma_j^2
///
/// with Phi the corrected carrier phase of each keyframe's measurement (lambda phi + c dt_sat + I - T:
/// the satellite clock and the modelled delays at each epoch, observation_model.h), range the modelled range
/// (distance + Sagnac) from the satellite position at that epoch's transmit time to that keyframe's antenna
/// (receiver_geometry.h: AntennaRange, the lever arm rotated by each keyframe's orientation), and b the
/// receiver clock bias of the constellation [m] at each keyframe. The integer ambiguity and every constant
/// bias (code-phase, inter-system) cancel in the difference; the clock blocks are the pseudorange factors',
/// so the clock random walk and the inter-system terms of the clock model see the same clocks.
///
/// Parameter blocks: position p_i [3] (ENU, m), orientation q_i [4] (body to ENU, x y z w), clock bias b_i [1]
/// (m), then p_j, q_j, b_j. Residual: 1, whitened. BodyOriginTimeDifferencedCarrierPhaseFactor is the same
/// factor on p_i, b_i, p_j, b_j for an antenna at the body origin.

#include <ceres/sized_cost_function.h>

#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/gnss_measurement.h"
#include "rfgo/estimator/receiver_geometry.h"

namespace rfgo::estimator {

class TimeDifferencedCarrierPhaseFactor final : public ceres::SizedCostFunction<1, 3, 4, 1, 3, 4, 1> {
 public:
  /// @param previous, current  the satellite's measurements at keyframes i and j (both with a carrier phase)
  /// @param sigma_m            1-sigma of the phase difference [m]
  TimeDifferencedCarrierPhaseFactor(const GnssMeasurement& previous, const GnssMeasurement& current,
                                    const geodesy::LocalEnuFrame& frame, const Eigen::Vector3d& lever_arm_body_m,
                                    double sigma_m);

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  /// Unwhitened residual [m] at the given blocks (same order as the parameter blocks).
  double residualMetres(const double* position_i, const double* orientation_i, const double* clock_i,
                        const double* position_j, const double* orientation_j, const double* clock_j) const;
  bool leverArmIsZero() const { return antenna_range_.leverArmIsZero(); }
  double sigmaM() const { return sigma_m_; }
  const gnss::SatelliteId& satellite() const { return satellite_; }

 private:
  gnss::SatelliteId satellite_;
  Eigen::Vector3d previous_satellite_ecef_m_, current_satellite_ecef_m_;
  double phase_change_m_;  ///< Phi_j - Phi_i
  double sigma_m_;
  AntennaRange antenna_range_;
};

/// TimeDifferencedCarrierPhaseFactor on p_i, b_i, p_j, b_j; only for a factor with a zero lever arm.
class BodyOriginTimeDifferencedCarrierPhaseFactor final : public ceres::SizedCostFunction<1, 3, 1, 3, 1> {
 public:
  explicit BodyOriginTimeDifferencedCarrierPhaseFactor(const TimeDifferencedCarrierPhaseFactor* factor);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  const TimeDifferencedCarrierPhaseFactor* factor_;
};

}  // namespace rfgo::estimator
