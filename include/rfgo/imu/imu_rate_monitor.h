#pragma once
/// @file imu_rate_monitor.h
/// The IMU sample rate as seen in the stamps, for diagnostics: a fast moving average (about the last 50
/// samples) and the usual rate (60 s time constant in stamp time) that it is compared with. A rate that
/// stays away from the usual one by more than a factor 2 for 60 s becomes the usual one (a reconfigured
/// IMU); a burst or a thinning stands out until then.

namespace rfgo::imu {

class ImuRateMonitor {
 public:
  /// One forwarded sample's time [s]; spacings outside (0, 0.5) s (gaps, jumps) do not count.
  void addSampleTime(double time_s);
  /// Forgets everything (a reset stream).
  void reset();
  double rateHz() const { return rate_hz_; }              ///< fast average; 0 before two samples
  double usualRateHz() const { return usual_rate_hz_; }   ///< slow average; 0 before two samples

 private:
  double previous_time_s_ = -1e300;
  double rate_hz_ = 0.0, usual_rate_hz_ = 0.0;
  double rate_changed_s_ = 0.0;  ///< time since which the rate is off its usual value [s]
};

}  // namespace rfgo::imu
