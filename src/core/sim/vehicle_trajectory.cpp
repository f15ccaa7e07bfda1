#include "rfgo/sim/vehicle_trajectory.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rfgo/sim/earth_model.h"

namespace rfgo::sim {
namespace {

double wrapToPi(double angle_rad) { return std::remainder(angle_rad, 2.0 * geodesy::kPi); }

/// Axes forward-left-up -> forward-right-down (its own inverse).
const Eigen::Matrix3d kFrdFromFlu = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();

}  // namespace

Eigen::Matrix3d enuFromBodyRotation(double heading_rad, double pitch_rad, double roll_rad) {
  Eigen::Matrix3d enu_from_ned;
  enu_from_ned << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  // The Euler angles are those of the forward-right-down axes w.r.t. NED (aerospace convention); the body
  // is forward-left-up: FRD = diag(1, -1, -1) * FLU.
  const Eigen::Matrix3d ned_from_frd =
      (Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return enu_from_ned * ned_from_frd * kFrdFromFlu;
}

Eigen::Matrix3d ecefFromEnuRotation(const geodesy::Geodetic& position) {
  return geodesy::ecefToEnuRotation(position.latitude_rad, position.longitude_rad).transpose();
}

VehicleTrajectory VehicleTrajectory::fitToPositions(const geodesy::LocalEnuFrame& frame,
                                                    const std::vector<double>& times_s,
                                                    const std::vector<Eigen::Vector3d>& positions_enu_m,
                                                    const VehicleTrajectoryOptions& options) {
  if (times_s.size() < 4 || times_s.size() != positions_enu_m.size()) {
    throw std::invalid_argument("VehicleTrajectory: need at least 4 positions, one per time");
  }
  VehicleTrajectory trajectory;
  trajectory.frame_ = frame;
  trajectory.reference_time_s_ = times_s.front();

  std::vector<double> relative_times_s(times_s.size());
  Eigen::MatrixXd positions(static_cast<Eigen::Index>(times_s.size()), 3);
  for (std::size_t k = 0; k < times_s.size(); ++k) {
    relative_times_s[k] = times_s[k] - trajectory.reference_time_s_;
    positions.row(static_cast<Eigen::Index>(k)) = positions_enu_m[k].transpose();
  }
  const double position_weight = 1.0 / (options.position_std_m * options.position_std_m);
  trajectory.position_spline_ = UniformCubicSpline::fit(
      relative_times_s, positions, std::vector<double>(times_s.size(), position_weight), options.position_spline);

  // Sample the course (heading of the velocity) and the slope; stopped stretches hold the last attitude.
  const double span_s = relative_times_s.back();
  const int attitude_sample_count =
      std::max(4, static_cast<int>(std::ceil(span_s / options.attitude_sample_interval_s)) + 1);
  std::vector<double> attitude_times_s(static_cast<std::size_t>(attitude_sample_count));
  std::vector<double> attitude_weights(attitude_times_s.size(), 0.0);
  Eigen::MatrixXd attitude_values = Eigen::MatrixXd::Zero(attitude_sample_count, 2);
  std::vector<bool> moving(attitude_times_s.size(), false);
  std::vector<bool> reliable(attitude_times_s.size(), false);  // fast enough to hold the course
  const double course_weight = 1.0 / (options.course_std_rad * options.course_std_rad);
  const double held_weight = 1.0 / (options.held_attitude_std_rad * options.held_attitude_std_rad);
  for (int k = 0; k < attitude_sample_count; ++k) {
    const double t = std::min(span_s, k * span_s / (attitude_sample_count - 1));
    attitude_times_s[static_cast<std::size_t>(k)] = t;
    const Eigen::Vector3d position_ecef = frame.enuToEcef(trajectory.position_spline_.evaluate(t, 0));
    const Eigen::Vector3d velocity_ecef = frame.rotateEnuToEcef(trajectory.position_spline_.evaluate(t, 1));
    const geodesy::Geodetic geodetic = geodesy::ecefToGeodetic(position_ecef);
    const Eigen::Vector3d velocity_enu =
        geodesy::ecefToEnuRotation(geodetic.latitude_rad, geodetic.longitude_rad) * velocity_ecef;
    const double horizontal_speed = std::hypot(velocity_enu.x(), velocity_enu.y());
    if (horizontal_speed > options.minimum_speed_m_per_s) {
      moving[static_cast<std::size_t>(k)] = true;
      // Heading clockwise from north; a left turn (positive lateral acceleration) turns the nose further left.
      const Eigen::Vector3d acceleration_enu = trajectory.position_spline_.evaluate(t, 2);
      const double lateral_acceleration =
          (velocity_enu.x() * acceleration_enu.y() - velocity_enu.y() * acceleration_enu.x()) / horizontal_speed;
      attitude_values(k, 0) =
          std::atan2(velocity_enu.x(), velocity_enu.y()) - options.side_slip_rad_per_m_per_s2 * lateral_acceleration;
      attitude_values(k, 1) = std::atan2(velocity_enu.z(), horizontal_speed);
      const double ratio = std::min(1.0, horizontal_speed / options.full_weight_speed_m_per_s);
      attitude_weights[static_cast<std::size_t>(k)] = course_weight * ratio * ratio * ratio * ratio;
      reliable[static_cast<std::size_t>(k)] = horizontal_speed >= options.hold_speed_m_per_s;
    }
  }
  // Unwrap the heading along the moving samples and fill the stopped ones with the held attitude.
  // The first trusted course (or, failing that, the first moving one) is held before it.
  auto first_index = [](const std::vector<bool>& flags) {
    return static_cast<Eigen::Index>(std::find(flags.begin(), flags.end(), true) - flags.begin());
  };
  Eigen::Index first = first_index(reliable);
  if (first == attitude_sample_count) first = first_index(moving);
  double held_heading = options.default_heading_rad;
  double held_pitch = 0.0;
  if (first < attitude_sample_count) {
    held_heading = attitude_values(first, 0);
    held_pitch = attitude_values(first, 1);
  }
  // Each sample contributes its course (weighted by speed) and, below the hold speed, also the held
  // attitude, so a creeping vehicle keeps its heading instead of following the noisy course.
  std::vector<double> fit_times_s, fit_weights;
  std::vector<Eigen::Vector2d> fit_values;
  for (int k = 0; k < attitude_sample_count; ++k) {
    const auto index = static_cast<std::size_t>(k);
    if (moving[index]) {
      attitude_values(k, 0) = held_heading + wrapToPi(attitude_values(k, 0) - held_heading);
      fit_times_s.push_back(attitude_times_s[index]);
      fit_values.emplace_back(attitude_values(k, 0), attitude_values(k, 1));
      fit_weights.push_back(attitude_weights[index]);
      if (reliable[index]) {
        held_heading = attitude_values(k, 0);
        held_pitch = attitude_values(k, 1);
        continue;
      }
    }
    fit_times_s.push_back(attitude_times_s[index]);
    fit_values.emplace_back(held_heading, held_pitch);
    fit_weights.push_back(held_weight);
  }
  Eigen::MatrixXd fit_matrix(static_cast<Eigen::Index>(fit_values.size()), 2);
  for (std::size_t i = 0; i < fit_values.size(); ++i) fit_matrix.row(static_cast<Eigen::Index>(i)) = fit_values[i].transpose();
  trajectory.heading_spline_ =
      UniformCubicSpline::fit(fit_times_s, fit_matrix.col(0), fit_weights, options.heading_spline);
  trajectory.pitch_spline_ =
      UniformCubicSpline::fit(fit_times_s, fit_matrix.col(1), fit_weights, options.pitch_spline);
  return trajectory;
}

VehicleState VehicleTrajectory::state(double time_s) const {
  VehicleState state;
  state.time_s = time_s;
  const double t = time_s - reference_time_s_;
  state.position_enu_m = position_spline_.evaluate(t, 0);
  state.position_ecef_m = frame_.enuToEcef(state.position_enu_m);
  state.velocity_ecef_m_per_s = frame_.rotateEnuToEcef(position_spline_.evaluate(t, 1));
  state.acceleration_ecef_m_per_s2 = frame_.rotateEnuToEcef(position_spline_.evaluate(t, 2));
  state.geodetic = geodesy::ecefToGeodetic(state.position_ecef_m);
  const Eigen::Matrix3d enu_from_ecef =
      geodesy::ecefToEnuRotation(state.geodetic.latitude_rad, state.geodetic.longitude_rad);
  state.velocity_enu_m_per_s = enu_from_ecef * state.velocity_ecef_m_per_s;

  const Eigen::Vector2d attitude(heading_spline_.evaluate(t, 0)[0], pitch_spline_.evaluate(t, 0)[0]);
  const Eigen::Vector2d attitude_rate(heading_spline_.evaluate(t, 1)[0], pitch_spline_.evaluate(t, 1)[0]);
  state.heading_rad = wrapToPi(attitude[0]);
  state.pitch_rad = attitude[1];
  state.roll_rad = 0.0;
  state.rotation_enu_body = enuFromBodyRotation(attitude[0], attitude[1], 0.0);
  state.rotation_ecef_body = enu_from_ecef.transpose() * state.rotation_enu_body;

  // omega_ib^b = omega_nb^b (Euler-angle rates, roll = 0; written in FRD axes, turned to FLU)
  //             + C_bn (omega_en^n + omega_ie^n).
  const double heading_rate = attitude_rate[0];
  const double pitch_rate = attitude_rate[1];
  const Eigen::Vector3d body_wrt_level =
      kFrdFromFlu * Eigen::Vector3d(-std::sin(attitude[1]) * heading_rate, pitch_rate, std::cos(attitude[1]) * heading_rate);
  const Eigen::Vector3d level_wrt_inertial_enu =
      transportRateEnu(state.geodetic, state.velocity_enu_m_per_s) + enu_from_ecef * earthRotationEcef();
  state.angular_rate_body_rad_per_s = body_wrt_level + state.rotation_enu_body.transpose() * level_wrt_inertial_enu;

  // f = a_e + 2 omega_ie x v_e - gravity(r_e), in body axes.
  const Eigen::Vector3d specific_force_ecef = state.acceleration_ecef_m_per_s2 +
                                              2.0 * earthRotationEcef().cross(state.velocity_ecef_m_per_s) -
                                              normalGravityEcef(state.position_ecef_m);
  state.specific_force_body_m_per_s2 = state.rotation_ecef_body.transpose() * specific_force_ecef;
  return state;
}

}  // namespace rfgo::sim
