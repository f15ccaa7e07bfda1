#include "position_fix_motion.h"

#include <cmath>

#include "rfgo/common/geodesy.h"

namespace rfgo::estimator::internal {

void PositionFixMotion::add(const PositionFix& fix) {
  if (!fixes_.empty() && !(fix.time > fixes_.back().time)) fixes_.clear();
  fixes_.push_back(fix);
  // Drop the oldest while the one after it is still baseline_s before the newest.
  while (fixes_.size() > 2 && fix.time - fixes_[1].time >= baseline_s_) fixes_.pop_front();
}

std::optional<FixDisplacementVelocity> PositionFixMotion::velocity() const {
  if (fixes_.size() < 2) return std::nullopt;
  const PositionFix& first = fixes_.front();
  const PositionFix& last = fixes_.back();
  const double span_s = last.time - first.time;
  if (span_s < baseline_s_ || span_s > 2.0 * baseline_s_) return std::nullopt;
  const geodesy::LocalEnuFrame at_last(last.position_ecef_m);
  const Eigen::Matrix3d enu_to_ecef = at_last.ecefToEnuRotation().transpose();
  FixDisplacementVelocity result;
  result.span_s = span_s;
  result.velocity_ecef_m_per_s = (last.position_ecef_m - first.position_ecef_m) / span_s;
  // Both covariances in the ENU axes at the newest fix (the two are metres apart: the axes agree).
  const Eigen::Matrix3d covariance_enu = (first.covariance_enu_m2 + last.covariance_enu_m2) / (span_s * span_s);
  result.covariance_ecef_m2_per_s2 = enu_to_ecef * covariance_enu * enu_to_ecef.transpose();
  const Eigen::Vector3d velocity_enu = at_last.rotateEcefToEnu(result.velocity_ecef_m_per_s);
  result.horizontal_speed_m_per_s = velocity_enu.head<2>().norm();
  result.horizontal_speed_std_m_per_s = std::sqrt(0.5 * (covariance_enu(0, 0) + covariance_enu(1, 1)));
  return result;
}

}  // namespace rfgo::estimator::internal
