#include "rfgo/estimator/initial_alignment.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace rfgo::estimator {

bool imuShowsRest(const std::vector<imu::ImuSample>& samples, const InitializationOptions& options) {
  if (samples.size() < 10) return false;
  Eigen::Vector3d mean_force = Eigen::Vector3d::Zero(), mean_rate_vector = Eigen::Vector3d::Zero();
  for (const imu::ImuSample& sample : samples) {
    mean_force += sample.specific_force_m_per_s2;
    mean_rate_vector += sample.angular_rate_rad_per_s;
  }
  const double count = static_cast<double>(samples.size());
  mean_force /= count;
  const double mean_rate = (mean_rate_vector / count).norm();
  double spread = 0.0;
  for (const imu::ImuSample& sample : samples) spread += (sample.specific_force_m_per_s2 - mean_force).squaredNorm();
  spread = std::sqrt(spread / count);
  return mean_rate < options.static_gyro_threshold_rad_per_s && spread < options.static_accelerometer_std_m_per_s2;
}

namespace {
// Samples are kept this much longer than the averaging window: the sequencer delivers the IMU up to a lead
// (or a gap) past the epoch before the epoch itself.
constexpr double kKeptBeyondAveragingS = 5.0;
// Tilt sigma of an alignment that cannot separate the vehicle acceleration from gravity: 2 m/s^2 / g [rad].
constexpr double kUnknownAccelerationTiltStdRad = 0.2;
}  // namespace

void InitialAlignment::addImuSample(const imu::ImuSample& body_sample) {
  recent_samples_.push_back(body_sample);
  while (!recent_samples_.empty() &&
         recent_samples_.front().time_s < body_sample.time_s - options_.accelerometer_averaging_s - kKeptBeyondAveragingS) {
    recent_samples_.pop_front();
  }
}

std::vector<imu::ImuSample> InitialAlignment::averagingWindow(double time_s) const {
  std::vector<imu::ImuSample> window;
  for (const imu::ImuSample& sample : recent_samples_) {
    if (sample.time_s >= time_s - options_.accelerometer_averaging_s && sample.time_s <= time_s + options_.maximum_imu_lag_s) {
      window.push_back(sample);
    }
  }
  return window;
}

bool InitialAlignment::imuShowsRestAt(double time_s) const { return imuShowsRest(averagingWindow(time_s), options_); }

void InitialAlignment::reset() {
  have_previous_velocity_ = false;
}

std::optional<AlignmentResult> InitialAlignment::tryAlign(const gnss::SppSolution& fix,
                                                          std::optional<geodesy::LocalEnuFrame>* frame,
                                                          StatusReason* reason, std::string* detail,
                                                          AlignmentFixKind kind) {
  const double time_s = fix.time.gpsSeconds();
  const bool position_fix = kind == AlignmentFixKind::kPositionFix;
  if (!fix.valid) {
    *reason = StatusReason::kAligningNoFix;
    *detail = fix.failure_reason;
    have_previous_velocity_ = false;
    return std::nullopt;
  }
  if (!position_fix && fix.satellites_used < options_.minimum_satellites) {
    *reason = StatusReason::kAligningTooFewSatellites;
    *detail = std::to_string(fix.satellites_used) + " satellites, need " +
              std::to_string(options_.minimum_satellites);
    return std::nullopt;
  }
  const double horizontal_std = std::sqrt(fix.position_covariance_enu_m2(0, 0) + fix.position_covariance_enu_m2(1, 1));
  if (!(horizontal_std <= options_.maximum_horizontal_std_m)) {
    *reason = StatusReason::kAligningPoorFix;
    return std::nullopt;
  }
  if (!fix.velocity_valid) {
    *reason = StatusReason::kAligningNoVelocity;
    *detail = fix.velocity_failure_reason;
    return std::nullopt;
  }
  // Only the IMU data of the averaging window up to the epoch counts, and it must reach the epoch (samples
  // after a gap that spans the epoch do not).
  const std::vector<imu::ImuSample> window = averagingWindow(time_s);
  bool imu_reaches_epoch = false;
  for (const imu::ImuSample& sample : window) {
    imu_reaches_epoch = imu_reaches_epoch || std::abs(sample.time_s - time_s) <= options_.maximum_imu_lag_s;
  }
  if (!frame->has_value()) frame->emplace(fix.position_ecef_m);
  const geodesy::LocalEnuFrame& enu = frame->value();
  const Eigen::Vector3d velocity_enu = enu.rotateEcefToEnu(fix.velocity_ecef_m_per_s);
  // The vehicle acceleration (from two Doppler velocities) separates gravity from the specific force.
  const bool acceleration_known = !position_fix &&
      have_previous_velocity_ && time_s - previous_time_s_ > 0.05 && time_s - previous_time_s_ < 5.0;
  const Eigen::Vector3d acceleration_enu =
      acceleration_known ? Eigen::Vector3d((velocity_enu - previous_velocity_enu_) / (time_s - previous_time_s_))
                         : Eigen::Vector3d::Zero();
  previous_velocity_enu_ = velocity_enu;
  previous_time_s_ = time_s;
  have_previous_velocity_ = true;
  if (!imu_reaches_epoch) {
    *reason = StatusReason::kAligningNoImu;
    *detail = window.empty() ? "no IMU samples in the averaging window before the epoch" : "";
    return std::nullopt;
  }
  if (!acceleration_known && !position_fix) {
    *reason = StatusReason::kAligningMeasuringAcceleration;
    return std::nullopt;
  }

  const double speed = velocity_enu.head<2>().norm();
  const bool moving = speed >= options_.minimum_speed_for_yaw_m_per_s;
  const bool imu_at_rest = imuShowsRestAt(time_s);
  const bool at_rest = !moving && options_.static_alignment && imu_at_rest;
  if (!moving && !at_rest) {
    *reason = StatusReason::kAligningWaitingForMotion;
    return std::nullopt;
  }

  // Heading: body x along the horizontal velocity; yaw is measured from East, counter-clockwise.
  // At rest the yaw is unknown: 0 with a prior sigma of pi, fixed by the estimator once it moves.
  const double yaw = moving ? std::atan2(velocity_enu.y(), velocity_enu.x()) : 0.0;
  // Up direction in the body frame from the mean specific force, corrected by the vehicle acceleration
  // expressed in the heading frame (roll and pitch are small for a ground vehicle).
  Eigen::Vector3d mean_force = Eigen::Vector3d::Zero();
  for (const imu::ImuSample& sample : window) mean_force += sample.specific_force_m_per_s2;
  mean_force /= static_cast<double>(window.size());
  const Eigen::Vector3d acceleration_heading =
      Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) * acceleration_enu;
  const Eigen::Vector3d gravity_part = mean_force - acceleration_heading;
  const double roll = std::atan2(gravity_part.y(), gravity_part.z());
  const double pitch = std::atan2(-gravity_part.x(), std::hypot(gravity_part.y(), gravity_part.z()));
  const Eigen::Quaterniond orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());

  AlignmentResult result;
  // The fix is the antenna's: the body is the antenna minus the rotated lever arm, and moves with the
  // antenna velocity minus the rotation-induced R (omega x l) (omega: the mean gyro reading).
  Eigen::Vector3d mean_rate = Eigen::Vector3d::Zero();
  for (const imu::ImuSample& sample : window) mean_rate += sample.angular_rate_rad_per_s;
  mean_rate /= static_cast<double>(window.size());
  const Eigen::Vector3d position_enu = enu.ecefToEnu(fix.position_ecef_m) - orientation * antenna_lever_arm_body_m_;
  const Eigen::Vector3d body_velocity_enu = velocity_enu - orientation * mean_rate.cross(antenna_lever_arm_body_m_);
  for (int i = 0; i < 3; ++i) {
    result.blocks.position_enu_m[i] = position_enu(i);
    result.blocks.velocity_enu_m_per_s[i] = body_velocity_enu(i);
    result.position_std_m(i) = std::max(options_.position_std_floor_m, 2.0 * std::sqrt(fix.position_covariance_enu_m2(i, i)));
  }
  result.blocks.orientation_xyzw[0] = orientation.x();
  result.blocks.orientation_xyzw[1] = orientation.y();
  result.blocks.orientation_xyzw[2] = orientation.z();
  result.blocks.orientation_xyzw[3] = orientation.w();
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    const double clock = fix.receiver_clock_m[s];
    result.clock_estimated[s] = std::isfinite(clock);
    result.blocks.clock_bias_m[s] = std::isfinite(clock) ? clock : 0.0;
  }
  result.blocks.clock_drift_m_per_s[0] = fix.clock_drift_m_per_s;
  // A position fix's velocity (a displacement) is far less certain than a Doppler velocity.
  const double velocity_std = position_fix ? std::max(options_.velocity_std_m_per_s,
                                                      std::sqrt(fix.velocity_covariance_ecef_m2_per_s2.trace() / 3.0))
                                           : options_.velocity_std_m_per_s;
  result.velocity_std_m_per_s.setConstant(velocity_std);
  result.heading_unknown = !moving;
  result.at_rest = imu_at_rest && speed < options_.static_speed_threshold_m_per_s;
  // Without the vehicle acceleration (a position fix while moving) the tilt is off by about a / g.
  const double tilt_std = position_fix && !imu_at_rest ? std::max(options_.roll_pitch_std_rad, kUnknownAccelerationTiltStdRad)
                                                       : options_.roll_pitch_std_rad;
  result.attitude_std_rad << tilt_std, tilt_std,
      moving ? options_.yaw_std_floor_rad + velocity_std / speed : geodesy::kPi;
  return result;
}

}  // namespace rfgo::estimator
