#pragma once
/// @file keyframe.h
/// One keyframe of the sliding window (one per GNSS epoch): the Ceres parameter blocks and the factors
/// that connect it to its predecessor. Keyframes are held by pointer so that the block addresses, which
/// are the blocks' identities in Ceres and in the marginalization prior, never move.

#include <ceres/loss_function.h>

#include <array>
#include <memory>
#include <vector>

#include "rfgo/estimator/body_origin_antenna_factors.h"
#include "rfgo/estimator/clock_factors.h"
#include "rfgo/estimator/doppler_factor.h"
#include "rfgo/estimator/gnss_measurement.h"
#include "rfgo/estimator/loosely_coupled_factor.h"
#include "rfgo/estimator/pseudorange_factor.h"
#include "rfgo/estimator/time_differenced_carrier_phase_factor.h"
#include "rfgo/estimator/time_offset_factors.h"
#include "rfgo/estimator/vehicle_motion_factors.h"
#include "rfgo/estimator/zero_velocity_factor.h"
#include "rfgo/gnss/gnss_time.h"
#include "rfgo/imu/imu_factor.h"
#include "rfgo/imu/preintegration.h"

namespace rfgo::estimator {

/// The estimated quantities of a keyframe, laid out as the Ceres parameter blocks.
struct KeyframeBlocks {
  double position_enu_m[3] = {0.0, 0.0, 0.0};
  double orientation_xyzw[4] = {0.0, 0.0, 0.0, 1.0};   ///< body to ENU (imu/orientation_manifold.h)
  double velocity_enu_m_per_s[3] = {0.0, 0.0, 0.0};
  double imu_biases[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};  ///< accel [m/s^2], gyro [rad/s]
  /// Receiver clock bias per constellation [m] (one 1-D block each; only constellations with data are used).
  std::array<double, gnss::kConstellationCount> clock_bias_m{};
  double clock_drift_m_per_s[1] = {0.0};                ///< shared receiver clock drift [m/s]
  /// Odometer scale: true forward speed = this * measured (in the problem only with vehicle.wheel_speed).
  double odometer_scale[1] = {1.0};
};

/// One signal fused at a keyframe: its measurement, its factors, its receiver clock and its report.
struct UsedSignal {
  GnssMeasurement measurement;
  std::unique_ptr<PseudorangeFactor> pseudorange_factor;
  std::unique_ptr<DopplerFactor> doppler_factor;  ///< nullptr where there is no Doppler
  /// With the online time offset (time_offset_factors.h): the same factors on the time-shifted state; the
  /// window uses these instead of the plain ones.
  std::unique_ptr<TimeShiftedPseudorangeFactor> shifted_pseudorange_factor;
  std::unique_ptr<TimeShiftedDopplerFactor> shifted_doppler_factor;
  /// With a zero lever arm: the plain factors on only the blocks they depend on (body_origin_antenna_factors.h);
  /// the window uses these instead of the plain ones.
  std::unique_ptr<BodyOriginPseudorangeFactor> body_origin_pseudorange_factor;
  std::unique_ptr<BodyOriginDopplerFactor> body_origin_doppler_factor;
  /// The receiver clock block the signal's factors use (a constellation index; QZSS may use the GPS clock).
  int clock_index = 0;
  /// Index of the signal's entry in the epoch's EpochSolution::residuals.
  std::size_t report_index = 0;
};

/// One satellite's time-differenced carrier phase from the previous keyframe to this one.
struct CarrierPhaseLink {
  int clock_index = 0;  ///< the receiver clock block at both keyframes (the signal's)
  std::size_t report_index = 0;  ///< the current signal's entry in EpochSolution::residuals
  std::unique_ptr<TimeDifferencedCarrierPhaseFactor> factor;
  /// With a zero lever arm: the same factor on the positions and clocks only; the window uses it instead.
  std::unique_ptr<BodyOriginTimeDifferencedCarrierPhaseFactor> body_origin_factor;
};

struct Keyframe {
  gnss::GnssTime time;
  KeyframeBlocks blocks;

  /// The epoch's fused signals.
  std::vector<UsedSignal> signals;

  /// Link to the previous keyframe (empty for the first keyframe of the window).
  std::shared_ptr<imu::Preintegration> preintegration;
  std::unique_ptr<imu::ImuFactor> imu_factor;
  /// Clock bias random walk per constellation (ClockModel::kIndependentPerConstellation), or of the reference
  /// constellation only (kSharedClockWithInterSystemBias).
  std::array<std::unique_ptr<ClockBiasRandomWalkFactor>, gnss::kConstellationCount> clock_bias_factors;
  /// Inter-system bias random walk of each non-reference constellation (kSharedClockWithInterSystemBias).
  std::array<std::unique_ptr<InterSystemBiasRandomWalkFactor>, gnss::kConstellationCount> inter_system_bias_factors;
  std::unique_ptr<ClockDriftRandomWalkFactor> clock_drift_factor;
  /// TDCP factors to the previous keyframe (carrier_phase.enabled), one per satellite with continuous phase.
  std::vector<CarrierPhaseLink> carrier_phase_links;
  /// Vehicle constraints (vehicle.*, vehicle_motion_factors.h): the wheel speed at the keyframe (null when off
  /// or without a sample near the keyframe), the non-holonomic constraint, and the odometer scale's random walk
  /// from the previous keyframe (with the wheel speed on).
  std::unique_ptr<WheelSpeedFactor> wheel_speed_factor;
  std::unique_ptr<NonHolonomicFactor> non_holonomic_factor;
  std::unique_ptr<OdometerScaleRandomWalkFactor> odometer_scale_factor;
  /// Standstill (IMU at rest, estimated speed ~0): a zero-velocity factor on this keyframe, and, when the
  /// interval from the previous keyframe is at rest too, a zero-rotation link to it (null otherwise).
  std::unique_ptr<ZeroVelocityFactor> zero_velocity_factor;
  std::unique_ptr<ZeroRotationFactor> zero_rotation_factor;
  /// At a standstill the pseudorange errors (multipath, NLOS) repeat instead of averaging out: the
  /// pseudorange factors of such a keyframe use the robust loss scaled by the fraction of an independent
  /// epoch that it adds (null: the plain robust loss).
  std::unique_ptr<ceres::LossFunction> standstill_pseudorange_loss;
  /// Clock of a constellation stepped at this keyframe (no random-walk link to the previous one). With the
  /// shared clock, a receiver clock jump resets the reference constellation only (the inter-system biases
  /// stay linked), and a constellation seen for the first time resets its own clock.
  std::array<bool, gnss::kConstellationCount> clock_reset{};
  /// Loosely coupled (loosely_coupled.enabled): the epoch's SPP position/velocity factor replaces the
  /// pseudorange and Doppler factors of `signals` in the problem (null when the epoch has no fix).
  bool loosely_coupled = false;
  std::unique_ptr<PositionVelocityFactor> position_velocity_factor;
  /// The keyframe of a position fix (position_fix.h): `position_velocity_factor` is the fix's position
  /// factor (velocity rows off) with the position_fix loss; there are no signals and no receiver clocks.
  bool from_position_fix = false;

  /// Whether the receiver clock of a constellation (its clock index) has a pseudorange factor at this keyframe.
  bool observes(gnss::Constellation clock) const {
    for (const UsedSignal& signal : signals) {
      if (signal.clock_index == static_cast<int>(clock)) return true;
    }
    return false;
  }
};

}  // namespace rfgo::estimator
