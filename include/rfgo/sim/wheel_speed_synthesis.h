#pragma once
/// @file wheel_speed_synthesis.h
/// Simulated wheel odometry of a drive (rfgo_sim's wheel_speed.csv): the true forward speed at the odometer,
/// with the errors of a real one: a scale error (tyre radius), white noise and quantization.
///   measured = quantize((1 + scale_error) * (e_x . (R^T v + w x l_odo)) + noise, resolution)
/// The true body velocity includes the trajectory's side slip in turns (vehicle_trajectory.h), which the
/// wheels do not measure and the non-holonomic constraint must allow.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "rfgo/sim/vehicle_trajectory.h"
#include "rfgo/vehicle/wheel_speed.h"

namespace rfgo::sim {

struct WheelSpeedSynthesisOptions {
  double rate_hz = 10.0;                 ///< sample rate [Hz] (a CAN wheel-speed message)
  double scale_error = 0.015;            ///< measured / true - 1: a tyre 1.5 % smaller than the nominal one
  double noise_std_m_per_s = 0.03;       ///< white noise of one sample [m/s]
  double resolution_m_per_s = 0.02;      ///< quantization step [m/s]; 0: none
  /// The odometer's reference point in the body frame [m]: beneath the trajectory point (the antenna/IMU point,
  /// antenna_height_m above the road), where the simulated vehicle has no lateral velocity but its side slip.
  Eigen::Vector3d odometer_lever_arm_body_m = Eigen::Vector3d(0.0, 0.0, -1.5);
  std::uint64_t seed = 1;                ///< the random stream (same seed = same samples)
};

/// Samples on the rate grid from `start_time_s` to `end_time_s` (GPST seconds). Throws std::invalid_argument
/// for a rate that is not positive or a negative resolution.
std::vector<vehicle::WheelSpeedSample> synthesizeWheelSpeed(const VehicleTrajectory& trajectory, double start_time_s,
                                                            double end_time_s, const WheelSpeedSynthesisOptions& options);

/// The true forward speed at the odometer of a state (no errors) [m/s].
double trueOdometerSpeed(const VehicleState& state, const Eigen::Vector3d& odometer_lever_arm_body_m);

}  // namespace rfgo::sim
