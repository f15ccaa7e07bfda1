#include "rfgo/app/solution_trajectory.h"

#include "rfgo/common/geodesy.h"

namespace rfgo::app {

eval::TrajectoryPoint toTrajectoryPoint(const estimator::EpochSolution& solution) {
  using geodesy::ecefToEnuRotation;
  eval::TrajectoryPoint point;
  point.time = solution.time;
  point.position_ecef_m = solution.position_ecef_m;
  // Velocity and attitude from the anchor's ENU axes to the local-level ENU at the point.
  const Eigen::Matrix3d anchor_to_ecef =
      ecefToEnuRotation(solution.enu_origin.latitude_rad, solution.enu_origin.longitude_rad).transpose();
  const Eigen::Matrix3d ecef_to_local =
      ecefToEnuRotation(solution.position_geodetic.latitude_rad, solution.position_geodetic.longitude_rad);
  const Eigen::Matrix3d anchor_to_local = ecef_to_local * anchor_to_ecef;
  point.velocity_enu_m_per_s = anchor_to_local * solution.velocity_enu_m_per_s;
  if (solution.gnss_only) return point;  // no attitude before alignment
  // The estimator's body and the rfgo trajectory's are both forward-left-up.
  point.attitude_enu_body = Eigen::Quaterniond(anchor_to_local * solution.orientation_body_to_enu.toRotationMatrix());
  if (solution.position_std_enu_m.allFinite()) point.position_std_enu_m = solution.position_std_enu_m;
  if (solution.covariance_valid && std::isfinite(solution.covariance_position_velocity_orientation(0, 1))) {
    point.position_covariance_east_north_m2 = solution.covariance_position_velocity_orientation(0, 1);
  }
  if (std::isfinite(solution.horizontal_protection_level_m)) {
    point.horizontal_protection_level_m = solution.horizontal_protection_level_m;
    point.vertical_protection_level_m = solution.vertical_protection_level_m;
  }
  return point;
}

eval::Trajectory toTrajectory(const std::vector<estimator::EpochSolution>& solutions, const std::string& name) {
  eval::Trajectory trajectory;
  trajectory.name = name;
  for (const estimator::EpochSolution& solution : solutions) {
    if (solution.valid) trajectory.points.push_back(toTrajectoryPoint(solution));
  }
  return trajectory;
}

}  // namespace rfgo::app
