// The smooth vehicle trajectory and its true IMU outputs, checked against independent references:
// numerical differentiation of the attitude and position, a stationary vehicle, and the strapdown
// mechanization (which must reproduce the trajectory from the synthesized samples).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "rfgo/sim/earth_model.h"
#include "rfgo/sim/imu_synthesis.h"
#include "rfgo/sim/strapdown.h"
#include "rfgo/sim/vehicle_trajectory.h"

namespace rfgo::sim {
namespace {

constexpr double kStart = 2051 * 604800.0 + 46700.0;

/// A figure-of-eight-like drive: accelerate, curve left and right, climb a gentle slope.
VehicleTrajectory curvyTrajectory(const geodesy::LocalEnuFrame& frame) {
  std::vector<double> times;
  std::vector<Eigen::Vector3d> positions;
  for (int k = 0; k <= 1200; ++k) {
    const double t = 0.1 * k;
    const double s = 10.0 * t - 30.0 * std::sin(t / 30.0);  // speed 10 - 10 cos(t/30)
    positions.emplace_back(s, 40.0 * std::sin(s / 80.0), 0.02 * s);
    times.push_back(kStart + t);
  }
  VehicleTrajectoryOptions options;
  options.position_std_m = 1e-3;
  options.position_spline = {0.1, 100.0};
  return VehicleTrajectory::fitToPositions(frame, times, positions, options);
}

TEST(VehicleTrajectory, AngularRateMatchesNumericalDerivativeOfAttitude) {
  const geodesy::LocalEnuFrame frame(geodesy::Geodetic{geodesy::degToRad(22.3), geodesy::degToRad(114.18), 10.0});
  const VehicleTrajectory trajectory = curvyTrajectory(frame);
  for (double t = kStart + 5.0; t < kStart + 115.0; t += 7.25) {  // exactly representable times
    const double delta = 1.0 / 64.0;  // exact in binary, so no time quantization
    const VehicleState before = trajectory.state(t - delta), now = trajectory.state(t), after = trajectory.state(t + delta);
    // omega_eb^b from the change of C_eb; add the Earth rate to get omega_ib^b.
    const Eigen::AngleAxisd change(before.rotation_ecef_body.transpose() * after.rotation_ecef_body);
    const Eigen::Vector3d omega_eb = change.axis() * change.angle() / (2.0 * delta);
    const Eigen::Vector3d expected = omega_eb + now.rotation_ecef_body.transpose() * earthRotationEcef();
    EXPECT_LT((expected - now.angular_rate_body_rad_per_s).norm(), 1e-6) << "t=" << t - kStart;
    // Heading follows the course (no sideslip): the velocity has no body-right component.
    const Eigen::Vector3d velocity_body = now.rotation_enu_body.transpose() * now.velocity_enu_m_per_s;
    EXPECT_LT(std::abs(velocity_body.y()), 0.01 * velocity_body.norm() + 1e-3);
    EXPECT_LT(std::abs(velocity_body.z()), 0.01 * velocity_body.norm() + 1e-3);
    // Velocity is the derivative of position.
    const Eigen::Vector3d numerical_velocity = (after.position_ecef_m - before.position_ecef_m) / (2.0 * delta);
    EXPECT_LT((numerical_velocity - now.velocity_ecef_m_per_s).norm(), 1e-4);
  }
}

TEST(VehicleTrajectory, StationaryVehicleSensesGravityAndEarthRate) {
  const geodesy::Geodetic origin{geodesy::degToRad(45.0), geodesy::degToRad(7.0), 300.0};
  const geodesy::LocalEnuFrame frame(origin);
  std::vector<double> times;
  std::vector<Eigen::Vector3d> positions;
  for (int k = 0; k < 20; ++k) {
    times.push_back(kStart + k);
    positions.emplace_back(Eigen::Vector3d::Zero());
  }
  VehicleTrajectoryOptions options;
  options.default_heading_rad = 0.0;  // facing north
  const VehicleState state = VehicleTrajectory::fitToPositions(frame, times, positions, options).state(kStart + 10.0);
  const double gravity = geodesy::normalGravity(origin.latitude_rad, origin.height_m);
  // FLU body facing north, level: the accelerometer reads +g on z (up); the gyro reads the Earth rate
  // Omega cos(lat) forward (north) and Omega sin(lat) up.
  EXPECT_NEAR(state.specific_force_body_m_per_s2.z(), gravity, 1e-9);
  EXPECT_NEAR(state.specific_force_body_m_per_s2.head<2>().norm(), 0.0, 1e-9);
  const double earth_rate = geodesy::Wgs84::kEarthRotationRateRadPerS;
  EXPECT_NEAR(state.angular_rate_body_rad_per_s.x(), earth_rate * std::cos(origin.latitude_rad), 1e-12);
  EXPECT_NEAR(state.angular_rate_body_rad_per_s.y(), 0.0, 1e-12);
  EXPECT_NEAR(state.angular_rate_body_rad_per_s.z(), earth_rate * std::sin(origin.latitude_rad), 1e-12);
}

TEST(VehicleTrajectory, StrapdownOfNoiseFreeImuReproducesTrajectory) {
  const geodesy::LocalEnuFrame frame(geodesy::Geodetic{geodesy::degToRad(22.3), geodesy::degToRad(114.18), 10.0});
  const VehicleTrajectory trajectory = curvyTrajectory(frame);
  ImuSynthesisOptions options;
  options.rate_hz = 100.0;
  options.add_noise = false;
  const SynthesizedImu imu = synthesizeImu(trajectory, trajectory.startTime(), trajectory.endTime(), options);
  const VehicleState initial = trajectory.state(imu.samples.front().time_s);
  const StrapdownState start{initial.time_s, Eigen::Quaterniond(initial.rotation_ecef_body),
                             initial.velocity_ecef_m_per_s, initial.position_ecef_m};
  double worst_m = 0.0;
  integrateStrapdown(start, imu.samples, [&](const StrapdownState& state) {
    worst_m = std::max(worst_m, (state.position_ecef_m - trajectory.state(state.time_s).position_ecef_m).norm());
  });
  EXPECT_LT(worst_m, 0.001) << "120 s of noise-free strapdown";
}

}  // namespace
}  // namespace rfgo::sim
