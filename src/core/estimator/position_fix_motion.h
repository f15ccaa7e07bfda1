#pragma once
// Internal: the recent position fixes of a run without raw epochs, and the velocity their displacement
// shows (for the heading of an alignment; position_fix.h).
#include <Eigen/Core>

#include <deque>
#include <optional>

#include "rfgo/estimator/position_fix.h"

namespace rfgo::estimator::internal {

/// The mean velocity between two fixes (ECEF) and its covariance from theirs (independent fixes).
struct FixDisplacementVelocity {
  Eigen::Vector3d velocity_ecef_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance_ecef_m2_per_s2 = Eigen::Matrix3d::Zero();
  double horizontal_speed_m_per_s = 0.0;
  double horizontal_speed_std_m_per_s = 0.0;  ///< 1-sigma of the horizontal velocity per axis
  double span_s = 0.0;
};

class PositionFixMotion {
 public:
  /// Keeps the fixes of the last `baseline_s` (and the one just before, so that a span of baseline_s exists).
  explicit PositionFixMotion(double baseline_s = 3.0) : baseline_s_(baseline_s) {}

  /// Adds a fix (fixes not after the newest one restart the history).
  void add(const PositionFix& fix);
  /// The velocity from the oldest kept fix to the newest, when they are at least baseline_s apart.
  std::optional<FixDisplacementVelocity> velocity() const;
  void clear() { fixes_.clear(); }

 private:
  double baseline_s_;
  std::deque<PositionFix> fixes_;
};

}  // namespace rfgo::estimator::internal
