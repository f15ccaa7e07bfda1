#include "rfgo/sim/wheel_speed_synthesis.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <stdexcept>

namespace rfgo::sim {
namespace {
constexpr double kStandingSpeedM_per_s = 0.01;  ///< below it the wheels do not turn
}  // namespace

double trueOdometerSpeed(const VehicleState& state, const Eigen::Vector3d& odometer_lever_arm_body_m) {
  const Eigen::Vector3d velocity_body = state.rotation_enu_body.transpose() * state.velocity_enu_m_per_s;
  return (velocity_body + state.angular_rate_body_rad_per_s.cross(odometer_lever_arm_body_m)).x();
}

std::vector<vehicle::WheelSpeedSample> synthesizeWheelSpeed(const VehicleTrajectory& trajectory, double start_time_s,
                                                            double end_time_s, const WheelSpeedSynthesisOptions& options) {
  if (!(options.rate_hz > 0.0)) throw std::invalid_argument("synthesizeWheelSpeed: rate must be positive");
  if (!(options.resolution_m_per_s >= 0.0)) throw std::invalid_argument("synthesizeWheelSpeed: negative resolution");
  std::mt19937_64 random(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<vehicle::WheelSpeedSample> samples;
  const auto count = static_cast<long>(std::floor((end_time_s - start_time_s) * options.rate_hz + 1e-9));
  samples.reserve(static_cast<std::size_t>(std::max(0L, count + 1)));
  for (long k = 0; k <= count; ++k) {
    const double time_s = start_time_s + static_cast<double>(k) / options.rate_hz;
    const double true_speed = trueOdometerSpeed(trajectory.state(time_s), options.odometer_lever_arm_body_m);
    const double noise = options.noise_std_m_per_s * normal(random);  // drawn always: one stream for every drive
    // Wheels that stand still read exactly zero.
    double measured = std::abs(true_speed) < kStandingSpeedM_per_s ? 0.0 : (1.0 + options.scale_error) * true_speed + noise;
    if (options.resolution_m_per_s > 0.0) {
      measured = options.resolution_m_per_s * std::round(measured / options.resolution_m_per_s);
    }
    samples.push_back({time_s, measured});
  }
  return samples;
}

}  // namespace rfgo::sim
