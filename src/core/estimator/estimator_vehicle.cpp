// EstimatorCore: the vehicle constraints (vehicle.*): wheel speed and non-holonomic factors on the keyframes,
// and the keyframes that bridge a GNSS outage with them.
#include <cmath>

#include "estimator_core.h"
#include "rfgo/imu/imu_buffer.h"

namespace rfgo::estimator::internal {

bool EstimatorCore::addWheelSpeedSample(const vehicle::WheelSpeedSample& sample) { return wheel_speed_buffer_.add(sample); }

void EstimatorCore::attachVehicleFactors(const std::vector<imu::ImuSample>& samples, const Keyframe& previous,
                                         Keyframe* keyframe) const {
  const VehicleOptions& vehicle = options_.vehicle;
  if (!vehicle.any()) return;
  const double time_s = keyframe->time.gpsSeconds();
  OdometerGeometry geometry;
  geometry.lever_arm_body_m = vehicle.odometer_lever_arm_body_m;
  geometry.angular_rate_body_rad_per_s = imu::angularRateAt(samples, time_s);
  if (vehicle.wheel_speed.enabled) {
    keyframe->odometer_scale_factor = std::make_unique<OdometerScaleRandomWalkFactor>(
        keyframe->time - previous.time, vehicle.wheel_speed.scale_random_walk_per_sqrt_s);
    const std::optional<double> speed = wheel_speed_buffer_.speedAt(time_s, vehicle.wheel_speed.lookup);
    if (speed) {
      keyframe->wheel_speed_factor =
          std::make_unique<WheelSpeedFactor>(*speed, vehicle.wheel_speed.speed_std_m_per_s, geometry);
    }
  }
  if (vehicle.non_holonomic.enabled) {
    // Side slip grows with the lateral acceleration, ~ speed * yaw rate (predicted state, gyro at the keyframe).
    const NonHolonomicOptions& nhc = vehicle.non_holonomic;
    const double speed = Eigen::Map<const Eigen::Vector3d>(keyframe->blocks.velocity_enu_m_per_s).norm();
    const double lateral_acceleration = speed * std::abs(geometry.angular_rate_body_rad_per_s.z());
    const double slip_m_per_s = speed * nhc.side_slip_rad_per_m_per_s2 * lateral_acceleration;
    keyframe->non_holonomic_factor = std::make_unique<NonHolonomicFactor>(
        std::hypot(nhc.lateral_std_m_per_s, slip_m_per_s), nhc.vertical_std_m_per_s, geometry);
  }
}

EpochSolution EstimatorCore::processMissingEpoch(const gnss::GnssTime& time, double nominal_interval_s) {
  const bool tracking = !window_.empty() && !status_.aligning() && status_.state() != EstimatorState::kWaitingForEphemeris;
  if (!tracking || !options_.vehicle.any() || !options_.vehicle.keyframes_in_outages) {
    return predictAt(time, nominal_interval_s, true);
  }
  EpochSolution solution;
  solution.time = time;
  auto attach = [](const std::vector<imu::ImuSample>&, Keyframe*, EpochSolution*) { return false; };
  // After an IMU gap the estimator re-initializes; there is no epoch to align with: the next one will.
  auto realign = [](EpochSolution unaligned) { return unaligned; };
  return trackKeyframe(time, attach, realign, std::move(solution));
}

void EstimatorCore::reportVehicleConstraints(EpochSolution* solution) const {
  const Keyframe& newest = *window_.back();
  const KeyframeBlocks& b = newest.blocks;
  if (options_.vehicle.wheel_speed.enabled) solution->odometer_scale = b.odometer_scale[0];
  if (newest.wheel_speed_factor) {
    solution->wheel_speed_used = true;
    solution->wheel_speed_m_per_s = newest.wheel_speed_factor->measuredSpeed();
    double residual = 0.0;
    const double* blocks[] = {b.orientation_xyzw, b.velocity_enu_m_per_s, b.imu_biases, b.odometer_scale};
    newest.wheel_speed_factor->Evaluate(blocks, &residual, nullptr);
    solution->wheel_speed_residual_m_per_s = residual * newest.wheel_speed_factor->sigma();
  }
  if (newest.non_holonomic_factor) {
    solution->non_holonomic_used = true;
    double residuals[2] = {0.0, 0.0};
    const double* blocks[] = {b.orientation_xyzw, b.velocity_enu_m_per_s, b.imu_biases};
    newest.non_holonomic_factor->Evaluate(blocks, residuals, nullptr);
    solution->lateral_velocity_m_per_s = residuals[0] * newest.non_holonomic_factor->lateralSigma();
  }
}

}  // namespace rfgo::estimator::internal
