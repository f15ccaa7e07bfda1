#include "rfgo/estimator/imu_prediction.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rfgo/estimator/keyframe_prediction.h"
#include "rfgo/common/number_text.h"

namespace rfgo::estimator {
namespace {

constexpr double kOutageIntervals = 1.5;    ///< nominal intervals past the keyframe before an outage
constexpr double kMinimumOutageS = 0.5;     ///< and at least this [s]

}  // namespace

bool predictionThroughOutage(double span_s, double nominal_interval_s, bool epoch_missing) {
  if (epoch_missing) return true;
  return span_s > std::max(kOutageIntervals * std::max(nominal_interval_s, 0.0), kMinimumOutageS);
}

bool isPrediction(const EpochSolution& solution) {
  return solution.status_reason == StatusReason::kPredicted || solution.status_reason == StatusReason::kPredictedThroughOutage ||
         solution.status_reason == StatusReason::kNoStateToPropagate ||
         solution.status_reason == StatusReason::kNoImuForPrediction;
}

void fillStateOfKeyframe(const KeyframeBlocks& blocks, const geodesy::LocalEnuFrame& frame,
                         const Eigen::Vector3d& antenna_lever_arm_body_m,
                         const std::array<bool, gnss::kConstellationCount>& clock_estimated, EpochSolution* solution) {
  solution->valid = true;
  solution->position_enu_m = Eigen::Map<const Eigen::Vector3d>(blocks.position_enu_m);
  solution->velocity_enu_m_per_s = Eigen::Map<const Eigen::Vector3d>(blocks.velocity_enu_m_per_s);
  solution->orientation_body_to_enu = Eigen::Map<const Eigen::Quaterniond>(blocks.orientation_xyzw).normalized();
  solution->accelerometer_bias_m_per_s2 = Eigen::Map<const Eigen::Vector3d>(blocks.imu_biases);
  solution->gyro_bias_rad_per_s = Eigen::Map<const Eigen::Vector3d>(blocks.imu_biases + 3);
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    solution->receiver_clock_bias_m[s] = clock_estimated[s] ? blocks.clock_bias_m[s] : std::numeric_limits<double>::quiet_NaN();
  }
  solution->receiver_clock_drift_m_per_s = blocks.clock_drift_m_per_s[0];
  const Eigen::Vector3d antenna_enu = solution->position_enu_m + solution->orientation_body_to_enu * antenna_lever_arm_body_m;
  solution->position_ecef_m = frame.enuToEcef(antenna_enu);
  solution->position_geodetic = geodesy::ecefToGeodetic(solution->position_ecef_m);
  solution->enu_origin = frame.originGeodetic();
}

EpochSolution predictFromSnapshot(const PredictionSnapshot& snapshot, const imu::Preintegration& preintegration,
                                  const gnss::GnssTime& time, double nominal_interval_s, bool epoch_missing) {
  EpochSolution solution;
  solution.time = time;
  const KeyframeBlocks predicted = predictKeyframe(snapshot.blocks, preintegration, snapshot.gravity_enu);
  fillStateOfKeyframe(predicted, snapshot.frame, snapshot.antenna_lever_arm_body_m,
                      snapshot.clock_estimated, &solution);
  solution.window_keyframes = snapshot.window_keyframes;
  solution.window_span_s = time - snapshot.window_start;
  solution.imu_time_offset_s = snapshot.imu_time_offset_s;
  solution.imu_time_offset_estimated = snapshot.imu_time_offset_estimated;
  if (snapshot.covariance_valid) {
    solution.covariance_valid = true;
    solution.covariance_position_velocity_orientation = predictCovariance(snapshot.covariance, snapshot.blocks, preintegration);
    for (int i = 0; i < 3; ++i) {
      solution.position_std_enu_m(i) = std::sqrt(solution.covariance_position_velocity_orientation(i, i));
    }
  }
  const double span_s = time - snapshot.time;
  if (predictionThroughOutage(span_s, nominal_interval_s, epoch_missing)) {
    describeSolution(EstimatorState::kDegraded, StatusReason::kPredictedThroughOutage,
                     "for " + numberText(span_s, 1) + " s", &solution);
  } else {
    describeSolution(snapshot.state, StatusReason::kPredicted, "", &solution);
  }
  return solution;
}

}  // namespace rfgo::estimator
