#include "rfgo/imu/imu_rate_monitor.h"

#include <algorithm>

namespace rfgo::imu {
namespace {

constexpr double kFastWeight = 0.02;          ///< weight of a new spacing in the fast average (~50 samples)
constexpr double kUsualTimeConstantS = 60.0;  ///< of the usual rate, and how long a changed rate takes over [s]
constexpr double kMaximumSpacingS = 0.5;      ///< longer spacings are gaps, not a rate

}  // namespace

void ImuRateMonitor::addSampleTime(double time_s) {
  const double spacing_s = time_s - previous_time_s_;
  previous_time_s_ = time_s;
  if (!(spacing_s > 0.0 && spacing_s < kMaximumSpacingS)) return;
  rate_hz_ = rate_hz_ <= 0.0 ? 1.0 / spacing_s : (1.0 - kFastWeight) * rate_hz_ + kFastWeight / spacing_s;
  const bool usual = usual_rate_hz_ > 0.0 && rate_hz_ < 2.0 * usual_rate_hz_ && rate_hz_ > 0.5 * usual_rate_hz_;
  if (usual_rate_hz_ <= 0.0 || (!usual && time_s - rate_changed_s_ > kUsualTimeConstantS)) {
    usual_rate_hz_ = rate_hz_;
  } else if (usual) {
    usual_rate_hz_ += (rate_hz_ - usual_rate_hz_) * std::min(1.0, spacing_s / kUsualTimeConstantS);
  }
  if (usual || usual_rate_hz_ == rate_hz_) rate_changed_s_ = time_s;
}

void ImuRateMonitor::reset() {
  previous_time_s_ = -1e300;
}

}  // namespace rfgo::imu
