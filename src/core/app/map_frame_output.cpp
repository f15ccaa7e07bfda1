#include "rfgo/app/map_frame_output.h"

#include <cmath>

#include "rfgo/imu/so3.h"

namespace rfgo::app {

namespace {

using imu::skew;

template <int N>
std::array<double, N * N> rowMajor(const Eigen::Matrix<double, N, N>& m) {
  std::array<double, N * N> out{};
  for (int r = 0; r < N; ++r) {
    for (int c = 0; c < N; ++c) out[static_cast<std::size_t>(r * N + c)] = m(r, c);
  }
  return out;
}

bool sameOrigin(const geodesy::Geodetic& a, const geodesy::Geodetic& b) {
  return a.latitude_rad == b.latitude_rad && a.longitude_rad == b.longitude_rad && a.height_m == b.height_m;
}

}  // namespace

void MapDatum::setDatum(const geodesy::Geodetic& datum) {
  frame_ = geodesy::LocalEnuFrame(datum);
  configured_ = have_frame_ = true;
}

std::optional<geodesy::Geodetic> MapDatum::datum() const {
  if (!have_frame_) return std::nullopt;
  return frame_.originGeodetic();
}

void MapDatum::reset() {
  if (!configured_) have_frame_ = false;
  have_origin_ = false;
}

MapState MapDatum::toMap(const estimator::EpochSolution& solution) {
  if (!have_origin_ || !sameOrigin(origin_, solution.enu_origin)) {
    origin_ = solution.enu_origin;
    origin_frame_ = geodesy::LocalEnuFrame(origin_);
    have_origin_ = true;
  }
  if (!have_frame_) {
    frame_ = origin_frame_;
    have_frame_ = true;
  }
  // Estimator ENU -> map ENU: R = R(ecef->map) * R(ecef->origin)^T (identity when the datum is the origin).
  const Eigen::Matrix3d rotation = frame_.ecefToEnuRotation() * origin_frame_.ecefToEnuRotation().transpose();
  MapState state;
  state.position_m = frame_.ecefToEnu(origin_frame_.enuToEcef(solution.position_enu_m));
  state.orientation_body_to_map = Eigen::Quaterniond(rotation) * solution.orientation_body_to_enu;
  state.orientation_body_to_map.normalize();
  state.velocity_map_m_per_s = rotation * solution.velocity_enu_m_per_s;
  state.position_std_m = solution.position_std_enu_m;
  state.covariance_valid = solution.covariance_valid && solution.covariance_position_velocity_orientation.allFinite();
  if (state.covariance_valid) {
    Eigen::Matrix<double, 9, 9> block = Eigen::Matrix<double, 9, 9>::Zero();
    for (int i = 0; i < 3; ++i) block.block<3, 3>(3 * i, 3 * i) = rotation;
    state.covariance = block * solution.covariance_position_velocity_orientation * block.transpose();
  }
  return state;
}

std::array<double, 36> poseCovariance(const MapState& state) {
  Eigen::Matrix<double, 6, 6> pose = Eigen::Matrix<double, 6, 6>::Zero();
  if (state.covariance_valid) {
    pose.block<3, 3>(0, 0) = state.covariance.block<3, 3>(0, 0);
    pose.block<3, 3>(0, 3) = state.covariance.block<3, 3>(0, 6);
    pose.block<3, 3>(3, 0) = state.covariance.block<3, 3>(6, 0);
    pose.block<3, 3>(3, 3) = state.covariance.block<3, 3>(6, 6);
    return rowMajor<6>(pose);
  }
  for (int i = 0; i < 3; ++i) {
    const double std_m = state.position_std_m(i);
    pose(i, i) = std::isfinite(std_m) ? std_m * std_m : kUnknownVariance;
    pose(3 + i, 3 + i) = kUnknownVariance;
  }
  return rowMajor<6>(pose);
}

std::array<double, 36> twistCovariance(const MapState& state) {
  Eigen::Matrix<double, 6, 6> twist = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 3; ++i) twist(3 + i, 3 + i) = kUnknownVariance;
  if (!state.covariance_valid) {
    for (int i = 0; i < 3; ++i) twist(i, i) = kUnknownVariance;
    return rowMajor<6>(twist);
  }
  // v_body = R^T v; with R_true = Exp(theta) R: v_body_true = R^T (v + [v]x theta) to first order.
  const Eigen::Matrix3d rotation_transpose = state.orientation_body_to_map.toRotationMatrix().transpose();
  Eigen::Matrix<double, 3, 6> jacobian;
  jacobian << rotation_transpose, rotation_transpose * skew(state.velocity_map_m_per_s);
  Eigen::Matrix<double, 6, 6> velocity_orientation;
  velocity_orientation << state.covariance.block<3, 3>(3, 3), state.covariance.block<3, 3>(3, 6),
      state.covariance.block<3, 3>(6, 3), state.covariance.block<3, 3>(6, 6);
  twist.block<3, 3>(0, 0) = jacobian * velocity_orientation * jacobian.transpose();
  return rowMajor<6>(twist);
}

FixCovariance fixCovariance(const estimator::EpochSolution& solution) {
  FixCovariance fix;
  if (solution.covariance_valid && solution.covariance_position_velocity_orientation.allFinite()) {
    // Estimator ENU -> ENU at the fix.
    const geodesy::LocalEnuFrame origin(solution.enu_origin), at_fix(solution.position_geodetic);
    const Eigen::Matrix3d rotation = at_fix.ecefToEnuRotation() * origin.ecefToEnuRotation().transpose();
    const Eigen::Matrix3d position = solution.covariance_position_velocity_orientation.block<3, 3>(0, 0);
    fix.covariance = rowMajor<3>(Eigen::Matrix3d(rotation * position * rotation.transpose()));
    fix.type = 3;  // COVARIANCE_TYPE_KNOWN
    return fix;
  }
  if (solution.position_std_enu_m.allFinite()) {
    for (int i = 0; i < 3; ++i) fix.covariance[static_cast<std::size_t>(4 * i)] = std::pow(solution.position_std_enu_m(i), 2);
    fix.type = 2;  // COVARIANCE_TYPE_DIAGONAL_KNOWN
    return fix;
  }
  fix.type = 0;  // COVARIANCE_TYPE_UNKNOWN
  return fix;
}

}  // namespace rfgo::app
