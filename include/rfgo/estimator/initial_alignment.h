#pragma once
/// @file initial_alignment.h
/// GNSS-only initialization of the first keyframe:
///   - position and receiver clocks from single-point positioning, velocity and clock drift from Doppler;
///   - roll and pitch from gravity: the mean specific force over the `accelerometer_averaging_s` before the
///     epoch, minus the acceleration from two consecutive Doppler velocities, gives the up direction in the
///     body frame (so alignment needs two consecutive fixes). Samples older than that window are dropped,
///     and an epoch the IMU data does not reach (within `maximum_imu_lag_s`) is not aligned: a stopped IMU
///     stream leaves the estimator in GNSS-only fixes instead of aligning on stale samples;
///   - yaw from the velocity heading once the speed exceeds `minimum_speed_for_yaw_m_per_s`
///     (body x = forward along the velocity, no sideslip); a vehicle at rest (IMU and Doppler agree) is
///     aligned with an unknown yaw that the estimator fixes when it starts moving (static_alignment).
/// The ENU frame is anchored at the first aligned position and kept for the whole run.

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "rfgo/common/geodesy.h"
#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/estimator/estimator_options.h"
#include "rfgo/estimator/keyframe.h"
#include "rfgo/gnss/spp.h"

namespace rfgo::estimator {

/// Whether IMU samples (body frame) show a vehicle at rest: the mean angular rate (not the mean of |rate|,
/// which white noise alone would push up) below static_gyro_threshold_rad_per_s and the spread of the
/// specific force below static_accelerometer_std_m_per_s2. Needs at least 10 samples.
bool imuShowsRest(const std::vector<imu::ImuSample>& samples, const InitializationOptions& options);

/// What an alignment starts from.
enum class AlignmentFixKind {
  /// A single-point fix of raw measurements: satellites counted, Doppler velocity, vehicle acceleration from
  /// two consecutive velocities.
  kSinglePoint,
  /// A fix made of a receiver's position fix (position_fix.h): no satellite count, the velocity from the
  /// displacement of the fixes (or zero at rest) with its covariance. Its difference is too noisy for the
  /// acceleration: roll and pitch come from the specific force alone (an accelerating vehicle tilts them by
  /// about a / g), and the velocity and yaw priors take the fix velocity's sigma.
  kPositionFix,
};

/// The aligned first keyframe and the 1-sigma of its prior.
struct AlignmentResult {
  KeyframeBlocks blocks;
  Eigen::Vector3d position_std_m = Eigen::Vector3d::Zero();   ///< ENU
  Eigen::Vector3d velocity_std_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_std_rad = Eigen::Vector3d::Zero();  ///< right perturbation, body axes
  std::array<bool, gnss::kConstellationCount> clock_estimated{};
  /// Aligned standing still: the yaw is arbitrary (0) until the vehicle moves.
  bool heading_unknown = false;
  /// The IMU showed rest at the aligning epoch (the first keyframe is at a standstill).
  bool at_rest = false;
};

class InitialAlignment {
 public:
  /// `antenna_lever_arm_body_m`: the GNSS antenna in the body frame [m]; the fix is the antenna's, the
  /// aligned state the body's (position p_ant - R l, velocity v_ant - R (omega x l)).
  explicit InitialAlignment(const InitializationOptions& options,
                            const Eigen::Vector3d& antenna_lever_arm_body_m = Eigen::Vector3d::Zero())
      : options_(options), antenna_lever_arm_body_m_(antenna_lever_arm_body_m) {}

  /// A body-frame IMU sample (already rotated into the body frame).
  void addImuSample(const imu::ImuSample& body_sample);

  /// Tries to align at an epoch with the given SPP fix. Returns nothing (and sets `reason` and `detail`) when the fix
  /// is not good enough, the vehicle is too slow for yaw, or there is no IMU data yet.
  /// `frame` is the ENU anchor; when it is not yet set it is anchored at this fix.
  std::optional<AlignmentResult> tryAlign(const gnss::SppSolution& fix, std::optional<geodesy::LocalEnuFrame>* frame,
                                          StatusReason* reason, std::string* detail,
                                          AlignmentFixKind kind = AlignmentFixKind::kSinglePoint);

  /// Forgets the accumulated velocity history (after a re-initialization).
  void reset();

  /// Whether the IMU samples of the averaging window before `time_s` show a vehicle at rest.
  bool imuShowsRestAt(double time_s) const;

 private:
  /// The samples from accelerometer_averaging_s before `time_s` to maximum_imu_lag_s after it.
  std::vector<imu::ImuSample> averagingWindow(double time_s) const;

  InitializationOptions options_;
  Eigen::Vector3d antenna_lever_arm_body_m_;
  std::deque<imu::ImuSample> recent_samples_;
  bool have_previous_velocity_ = false;
  double previous_time_s_ = 0.0;
  Eigen::Vector3d previous_velocity_enu_ = Eigen::Vector3d::Zero();
};

}  // namespace rfgo::estimator
