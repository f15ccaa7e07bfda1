// EstimatorCore: position fixes of a receiver without raw measurements (position_fix.h), loosely coupled:
// the same alignment, tracking step, health checks and marginalization as an epoch, with one robust
// position factor per fix instead of the pseudoranges.
#include <cmath>
#include <limits>

#include "estimator_core.h"
#include "rfgo/common/number_text.h"

namespace rfgo::estimator::internal {

EpochSolution EstimatorCore::processPositionFix(const PositionFix& fix) {
  EpochSolution solution = processPositionFixStep(fix);
  solution.from_position_fix = true;
  return solution;
}

EpochSolution EstimatorCore::processPositionFixStep(const PositionFix& fix) {
  EpochSolution solution;
  solution.time = fix.time;
  solution.loss_name = robust::kernelName(position_fix_loss_.options().type);
  solution.robust_scale = position_fix_loss_.options().scale;
  solution.robust_alpha = position_fix_loss_.options().type == robust::KernelType::kBarron
                              ? position_fix_loss_.options().alpha
                              : std::numeric_limits<double>::quiet_NaN();
  position_fix_motion_.add(fix);
  // A position fix needs no ephemeris.
  if (status_.state() == EstimatorState::kWaitingForEphemeris) status_.ephemerisAvailable();
  if (status_.aligning()) return alignWithFix(alignmentFixOf(fix), AlignmentFixKind::kPositionFix, std::move(solution));
  auto attach = [&](const std::vector<imu::ImuSample>&, Keyframe* keyframe, EpochSolution*) {
    attachPositionFix(fix, keyframe);
    return true;
  };
  auto realign = [&](EpochSolution unaligned) {
    return alignWithFix(alignmentFixOf(fix), AlignmentFixKind::kPositionFix, std::move(unaligned));
  };
  return trackKeyframe(fix.time, attach, realign, std::move(solution));
}

gnss::SppSolution EstimatorCore::alignmentFixOf(const PositionFix& fix) const {
  gnss::SppSolution spp;
  spp.valid = true;
  spp.time = fix.time;
  spp.position_ecef_m = fix.position_ecef_m;
  const geodesy::LocalEnuFrame at_fix(fix.position_ecef_m);
  const Eigen::Matrix3d& ecef_to_enu = at_fix.ecefToEnuRotation();
  spp.position_covariance_enu_m2 = fix.covariance_enu_m2;
  spp.position_covariance_ecef_m2 = ecef_to_enu.transpose() * fix.covariance_enu_m2 * ecef_to_enu;
  spp.receiver_clock_m.fill(std::numeric_limits<double>::quiet_NaN());  // no clock: the fix is a position
  if (alignment_.imuShowsRestAt(fix.time.gpsSeconds())) {
    spp.velocity_valid = true;  // at rest: the velocity is zero, the IMU says so better than the fixes
    spp.velocity_covariance_ecef_m2_per_s2 = Eigen::Matrix3d::Identity() * std::pow(options_.initialization.velocity_std_m_per_s, 2);
    return spp;
  }
  const std::optional<FixDisplacementVelocity> motion = position_fix_motion_.velocity();
  const PositionFixOptions& fix_options = options_.position_fix;
  const double needed_m_per_s = motion ? std::max(options_.initialization.minimum_speed_for_yaw_m_per_s,
                                                  fix_options.heading_speed_sigmas * motion->horizontal_speed_std_m_per_s)
                                       : 0.0;
  if (!motion || motion->horizontal_speed_m_per_s < needed_m_per_s) {
    spp.velocity_failure_reason =
        motion ? "the fixes moved " + numberText(motion->horizontal_speed_m_per_s, 2) + " m/s over " +
                     numberText(motion->span_s, 1) + " s, the heading needs " + numberText(needed_m_per_s, 2) + " m/s"
               : "fewer than " + numberText(fix_options.heading_baseline_s, 1) + " s of consecutive fixes";
    return spp;
  }
  spp.velocity_valid = true;
  spp.velocity_ecef_m_per_s = motion->velocity_ecef_m_per_s;
  spp.velocity_covariance_ecef_m2_per_s2 = motion->covariance_ecef_m2_per_s2;
  return spp;
}

void EstimatorCore::attachPositionFix(const PositionFix& fix, Keyframe* keyframe) const {
  // The fix's covariance is in the axes at the fix; the window's ENU axes are the frame's (kilometres away
  // they differ by a fraction of a degree: rotated through ECEF).
  const geodesy::LocalEnuFrame at_fix(fix.position_ecef_m);
  const Eigen::Matrix3d fix_to_frame = frame_->ecefToEnuRotation() * at_fix.ecefToEnuRotation().transpose();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
  covariance.topLeftCorner<3, 3>() = fix_to_frame * fix.covariance_enu_m2 * fix_to_frame.transpose();
  keyframe->loosely_coupled = true;
  keyframe->from_position_fix = true;
  keyframe->position_velocity_factor = std::make_unique<PositionVelocityFactor>(
      frame_->ecefToEnu(fix.position_ecef_m), Eigen::Vector3d::Zero(), covariance, false, options_.antenna_lever_arm_body_m);
}

}  // namespace rfgo::estimator::internal
