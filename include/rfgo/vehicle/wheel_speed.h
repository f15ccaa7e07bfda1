#pragma once
/// @file wheel_speed.h
/// Wheel odometry as the estimator uses it: the vehicle's forward speed at the odometer, and a time-ordered
/// buffer that gives the speed at a keyframe's time.
///
/// The speed is signed (negative when reversing) and measured along the body x axis (forward, body FLU) at the
/// odometer's reference point (for a car: the middle of the rear axle), with the odometer's own scale error:
/// the true speed is `scale * measured` (the estimator's odometer-scale state, vehicle_motion_factors.h).

#include <cstddef>
#include <deque>
#include <optional>
#include <string>

namespace rfgo::vehicle {

struct WheelSpeedSample {
  double time_s = 0.0;                 ///< GPST seconds since the GPS epoch (as imu::ImuSample::time_s)
  double forward_speed_m_per_s = 0.0;  ///< signed speed along body x at the odometer [m/s]
};

/// The fastest forward speed a wheel reading may give [m/s] (360 km/h); beyond it a reading is a fault.
constexpr double kMaximumPlausibleSpeedM_per_s = 100.0;
/// Why a wheel-speed reading [m/s] cannot be used ("not finite", "implausible: ..."), or empty when it can. Every
/// input (the CSV, the node's odometry topic) applies it.
std::string wheelSpeedProblem(double forward_speed_m_per_s);

/// When a keyframe takes a speed from the buffer.
struct WheelSpeedLookupOptions {
  /// Two samples at most this far apart around the keyframe are interpolated linearly [s].
  double maximum_interpolation_gap_s = 0.5;
  /// Otherwise the nearest sample, if it is at most this far from the keyframe (a late or a slow stream) [s].
  double maximum_nearest_distance_s = 0.1;
};

/// The samples of the last `span_s` seconds, strictly increasing in time.
class WheelSpeedBuffer {
 public:
  explicit WheelSpeedBuffer(double span_s = 30.0) : span_s_(span_s) {}

  /// Adds a sample; one not after the newest (out of order, duplicate) or not finite is rejected and counted.
  bool add(const WheelSpeedSample& sample);
  /// The speed at `time_s` (WheelSpeedLookupOptions), or nothing when the samples do not cover it.
  std::optional<double> speedAt(double time_s, const WheelSpeedLookupOptions& options) const;
  /// The newest sample's time [s]; -1e300 before any.
  double newestTime() const { return samples_.empty() ? -1e300 : samples_.back().time_s; }
  std::size_t rejectedSamples() const { return rejected_; }
  std::size_t size() const { return samples_.size(); }
  void clear() { samples_.clear(); }

 private:
  double span_s_;
  std::deque<WheelSpeedSample> samples_;
  std::size_t rejected_ = 0;
};

}  // namespace rfgo::vehicle
