#pragma once
/// @file imu_prediction.h
/// IMU-only outputs between and across GNSS epochs, from one propagator: a snapshot of the newest solved
/// keyframe, propagated with the preintegrated IMU (keyframe_prediction.h), its covariance with it. The
/// sliding window's predict() (the sequencer's gap outputs) and the node's IMU-rate predictor
/// (imu_rate_predictor.h) both go through predictFromSnapshot(), under one outage rule.

#include <Eigen/Core>

#include <array>

#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/keyframe.h"
#include "rfgo/imu/preintegration.h"

namespace rfgo::estimator {

/// The newest solved keyframe, as a predictor needs it (copied: the window may move on).
struct PredictionSnapshot {
  gnss::GnssTime time;                       ///< the keyframe's time
  KeyframeBlocks blocks;
  geodesy::LocalEnuFrame frame;              ///< the estimator's ENU frame
  Eigen::Vector3d gravity_enu = Eigen::Vector3d(0.0, 0.0, -9.80665);   ///< [m/s^2]
  Eigen::Vector3d antenna_lever_arm_body_m = Eigen::Vector3d::Zero();
  /// clock_estimated[s]: the keyframe's clock s is estimated (NaN in outputs otherwise).
  std::array<bool, gnss::kConstellationCount> clock_estimated{};
  /// The keyframe's marginal covariance [p, v, orientation error] (EpochSolution convention), when valid.
  bool covariance_valid = false;
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();
  EstimatorState state = EstimatorState::kRunning;   ///< the estimator's state after the keyframe's solve
  int window_keyframes = 0;
  gnss::GnssTime window_start;               ///< the oldest keyframe's time
  double imu_time_offset_s = 0.0;            ///< EpochSolution::imu_time_offset_s at the keyframe
  bool imu_time_offset_estimated = false;
};

/// The one outage rule of IMU-only outputs: a prediction `span_s` after its keyframe is through a GNSS outage
/// (DEGRADED, kPredictedThroughOutage) when the epoch at its time is known to be missing (`epoch_missing`:
/// a gap output of the sequencer), or when it is more than max(1.5 nominal intervals, 0.5 s) past the
/// keyframe (epochs stopped coming); otherwise kPredicted in the estimator's state. `nominal_interval_s`
/// <= 0 (not known yet) counts as 0.
bool predictionThroughOutage(double span_s, double nominal_interval_s, bool epoch_missing);

/// Whether a solution is an IMU-only output (predict(), the IMU-rate predictor) rather than a processed epoch.
bool isPrediction(const EpochSolution& solution);

/// The state of `blocks` into `solution`: position, velocity, orientation, biases, clocks (NaN where not
/// estimated), the antenna position in ECEF and geodetic, the ENU origin; valid, not GNSS-only.
void fillStateOfKeyframe(const KeyframeBlocks& blocks, const geodesy::LocalEnuFrame& frame,
                         const Eigen::Vector3d& antenna_lever_arm_body_m,
                         const std::array<bool, gnss::kConstellationCount>& clock_estimated, EpochSolution* solution);

/// The snapshot propagated to `time` with `preintegration` (from the snapshot's time to `time`, at the
/// snapshot's biases): state, propagated covariance (predictCovariance()) and the outage rule's status.
EpochSolution predictFromSnapshot(const PredictionSnapshot& snapshot, const imu::Preintegration& preintegration,
                                  const gnss::GnssTime& time, double nominal_interval_s, bool epoch_missing);

}  // namespace rfgo::estimator
