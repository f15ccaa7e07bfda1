#pragma once
/// @file keyframe_prediction.h
/// The one IMU propagation of a keyframe state, used by the sliding window (the initial value of a new
/// keyframe and IMU-only predictions), the TC EKF (its nominal-state prediction) and the IMU-rate predictor:
///   R_j = R_i ΔR,   v_j = v_i + g Δt + R_i Δv,   p_j = p_i + v_i Δt + ½ g Δt² + R_i Δp,
/// with the preintegrated deltas (imu/preintegration.h) already corrected to the biases of keyframe i, the
/// biases held, and every receiver clock advanced by the shared drift (clock_bias += drift Δt).

#include <Eigen/Core>

#include "rfgo/estimator/keyframe.h"
#include "rfgo/imu/preintegration.h"

namespace rfgo::estimator {

/// Keyframe i propagated by `delta` over `delta_time_s` [s] in the ENU frame with gravity `gravity_enu`
/// [m/s^2] (a vector, pointing down).
KeyframeBlocks predictKeyframe(const KeyframeBlocks& previous, const imu::Preintegration::Delta& delta,
                               double delta_time_s, const Eigen::Vector3d& gravity_enu);

/// predictKeyframe() with the deltas of `preintegration` corrected to the biases of `previous`.
KeyframeBlocks predictKeyframe(const KeyframeBlocks& previous, const imu::Preintegration& preintegration,
                               const Eigen::Vector3d& gravity_enu);

/// The 9x9 covariance of [position ENU, velocity ENU, orientation error as an ENU rotation vector] (the
/// convention of EpochSolution::covariance_position_velocity_orientation) propagated with the prediction:
/// the keyframe's covariance through the prediction's Jacobian plus the preintegration noise
/// (Preintegration::covariance(), right perturbations of the deltas). The bias uncertainty is not part of the
/// 9x9 state and is not propagated.
Eigen::Matrix<double, 9, 9> predictCovariance(const Eigen::Matrix<double, 9, 9>& previous_covariance,
                                              const KeyframeBlocks& previous, const imu::Preintegration& preintegration);

}  // namespace rfgo::estimator
