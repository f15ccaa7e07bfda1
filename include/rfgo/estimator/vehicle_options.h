#pragma once
/// @file vehicle_options.h
/// The vehicle constraints (YAML section `vehicle:`): wheel speed and the non-holonomic constraint
/// (vehicle_motion_factors.h; docs/estimator.md, "Vehicle constraints"). Both are off by default: a pedestrian
/// or a drone neither has wheels nor moves like a car.

#include <Eigen/Core>

#include "rfgo/robust/robust_loss.h"
#include "rfgo/vehicle/wheel_speed.h"

namespace rfgo::estimator {

/// Wheel odometry: one forward-speed factor per keyframe, with an odometer-scale state.
struct WheelSpeedOptions {
  bool enabled = false;
  /// 1-sigma of the measured speed [m/s]: the odometer's noise and quantization, interpolated to the keyframe.
  double speed_std_m_per_s = 0.05;
  /// 1-sigma of the odometer scale before any data (true = scale * measured), around 1 [-]: tyre wear and
  /// pressure make a few per cent.
  double initial_scale_std = 0.05;
  /// Random walk of the odometer scale [1/sqrt(s)] (load and tyre temperature change it slowly).
  double scale_random_walk_per_sqrt_s = 1e-4;
  /// Added to every wheel-speed stamp: GNSS time = stamp + this [s].
  double time_offset_s = 0.0;
  vehicle::WheelSpeedLookupOptions lookup;  ///< which samples give the speed at a keyframe
};

/// The non-holonomic constraint: no lateral and no vertical velocity at the odometer.
struct NonHolonomicOptions {
  bool enabled = false;
  /// 1-sigma of the lateral velocity when driving straight [m/s] (tyre side slip, a bumpy road).
  double lateral_std_m_per_s = 0.1;
  /// Added (in quadrature) in turns: the side-slip angle per lateral acceleration [rad per m/s^2] times the
  /// speed and the lateral acceleration (speed * yaw rate). 0.01 rad (0.57 deg) per m/s^2 is about twice the
  /// side-slip gradient of a passenger car's rear axle.
  double side_slip_rad_per_m_per_s2 = 0.01;
  double vertical_std_m_per_s = 0.05;  ///< 1-sigma of the vertical velocity [m/s] (suspension, road bumps)
  /// Robust loss on the whitened residuals: a wheel spinning on ice, a car on a ferry or a lift break the
  /// constraint for a while.
  robust::RobustKernelOptions loss = robust::makeKernelOptions("huber", 2.0, 3.0);
};

struct VehicleOptions {
  WheelSpeedOptions wheel_speed;
  NonHolonomicOptions non_holonomic;
  /// The odometer's reference point in the body frame [m]: the point whose forward speed the wheels measure and
  /// whose lateral and vertical velocity are zero (a car: the middle of the rear axle, on the ground).
  Eigen::Vector3d odometer_lever_arm_body_m = Eigen::Vector3d::Zero();
  /// During a GNSS outage, a keyframe (without GNSS) at each missing epoch of the grid, so that the constraints
  /// above bridge the outage; false: IMU-only predictions there, as without the constraints.
  bool keyframes_in_outages = true;

  bool any() const { return wheel_speed.enabled || non_holonomic.enabled; }
};

}  // namespace rfgo::estimator
