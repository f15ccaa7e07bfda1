#pragma once
/// @file loosely_coupled_factor.h
/// The loosely coupled (LC) variant of the paper: instead of one factor per pseudorange and Doppler, a
/// keyframe gets ONE position/velocity factor from this epoch's single-point fix (gnss::SppSolution, the
/// same SPP as the alignment, from the same prepared measurements):
///
///   r = L · [ p_spp − (p + R(q) l) ;  v_spp − v ]        (6 × 1, whitened)
///
/// with p_spp, v_spp the fix's antenna position and Doppler velocity in the estimator's ENU frame, l the
/// antenna lever arm (body frame), and L the upper-triangular square root of the fix's information
/// (its position and velocity covariances from the variance model, each sigma floored). The antenna
/// velocity's lever-arm term R(ω × l) is neglected (zero with the datasets' zero lever arms). The robust loss
/// of the pseudoranges applies to the whole 6-vector (L2 = LC FGO, Barron = LC RFGO).
/// Parameter blocks: position p [3] (ENU, m), orientation q [4] (body to ENU, x y z w, right perturbation),
/// velocity v [3] (ENU, m/s). Residual: 6.
/// Without a Doppler velocity the velocity rows are zero (position only).

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "rfgo/common/geodesy.h"
#include "rfgo/gnss/spp.h"

namespace rfgo::estimator {

/// Intended YAML section `loosely_coupled:` (keys = field names).
struct LooselyCoupledOptions {
  bool enabled = false;                         ///< LC: SPP position/velocity factors replace the pseudoranges/Dopplers
  double position_sigma_floor_m = 0.5;          ///< floor on every position sigma of the fix [m]
  double velocity_sigma_floor_m_per_s = 0.05;   ///< floor on every velocity sigma of the fix [m/s]
};

class PositionVelocityFactor final : public ceres::SizedCostFunction<6, 3, 4, 3> {
 public:
  /// `fix` must be valid. Its covariances are rotated from ECEF into the axes of `frame`.
  PositionVelocityFactor(const gnss::SppSolution& fix, const geodesy::LocalEnuFrame& frame,
                         const Eigen::Vector3d& lever_arm_body_m, const LooselyCoupledOptions& options);
  /// The same from values already in the frame (a position fix, position_fix.h; tests): covariance of [p; v]
  /// (6 × 6, positive definite; without velocity only its position block counts).
  PositionVelocityFactor(const Eigen::Vector3d& position_enu_m, const Eigen::Vector3d& velocity_enu_m_per_s,
                         const Eigen::Matrix<double, 6, 6>& covariance, bool has_velocity,
                         const Eigen::Vector3d& lever_arm_body_m);

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  const Eigen::Vector3d& positionEnu() const { return position_enu_m_; }

 private:
  void setCovariance(const Eigen::Matrix<double, 6, 6>& covariance);
  Eigen::Vector3d position_enu_m_, velocity_enu_m_per_s_;
  Eigen::Vector3d lever_arm_body_m_;
  bool has_velocity_ = false;
  Eigen::Matrix<double, 6, 6> sqrt_information_ = Eigen::Matrix<double, 6, 6>::Identity();
};

}  // namespace rfgo::estimator
