// EstimatorCore: the online IMU-GNSS time offset (time_offset_factors.h) and the factor lists that include it.
#include <Eigen/Geometry>

#include "estimator_core.h"

namespace rfgo::estimator::internal {

WindowFactorContext EstimatorCore::factorContext(double pseudorange_prior_minimum_weight) {
  WindowFactorContext context{&pseudorange_loss_, &doppler_loss_, &orientation_manifold_, pseudorange_prior_minimum_weight};
  context.carrier_phase = &carrier_phase_loss_;
  context.position_fix = &position_fix_loss_;
  context.non_holonomic = &non_holonomic_loss_;
  context.odometer_scale_estimated = options_.vehicle.wheel_speed.enabled;
  context.carrier_phase_prior_minimum_weight = options_.carrier_phase.marginalization_minimum_robust_weight;
  const bool clustered = options_.covariance.enabled &&
                         options_.covariance.uncertainty == CovarianceOptions::Uncertainty::kClusteredSandwich;
  context.persistent_satellite_errors = clustered && options_.covariance.persistent_satellite_errors;
  context.correlated_multipath = clustered && options_.covariance.correlated_multipath;
  context.multipath_street_sides = context.correlated_multipath && options_.covariance.multipath_street_sides;
  context.multipath_in_prior = context.correlated_multipath && options_.covariance.multipath_correlation_time_s > 0.0;
  if (options_.time_offset_estimation.enabled) {
    context.time_offset_s = time_offset_correction_s_;
    context.time_offset_bound_s = options_.time_offset_estimation.maximum_abs_s;
    context.time_offset_prior = time_offset_prior_in_window_ ? time_offset_prior_.get() : nullptr;
  }
  return context;
}

void EstimatorCore::attachTimeShiftedFactors(const std::vector<imu::ImuSample>& samples, double time_s,
                                             Keyframe* keyframe) const {
  // The IMU sample nearest the epoch gives the gyro rate (body) and, with the predicted attitude and bias,
  // the acceleration in ENU: a = R (f - b_a) + g.
  Eigen::Vector3d angular_rate = Eigen::Vector3d::Zero(), specific_force = -gravity_enu_;
  double nearest = 1e300;
  for (const imu::ImuSample& sample : samples) {
    if (std::abs(sample.time_s - time_s) < nearest) {
      nearest = std::abs(sample.time_s - time_s);
      angular_rate = sample.angular_rate_rad_per_s;
      specific_force = sample.specific_force_m_per_s2;
    }
  }
  const Eigen::Map<const Eigen::Vector3d> accelerometer_bias(keyframe->blocks.imu_biases);
  const Eigen::Map<const Eigen::Vector3d> gyro_bias(keyframe->blocks.imu_biases + 3);
  const Eigen::Quaterniond orientation = Eigen::Map<const Eigen::Quaterniond>(keyframe->blocks.orientation_xyzw).normalized();
  const Eigen::Vector3d acceleration_enu = orientation * (specific_force - accelerometer_bias) + gravity_enu_;
  for (UsedSignal& signal : keyframe->signals) {
    signal.shifted_pseudorange_factor =
        std::make_unique<TimeShiftedPseudorangeFactor>(signal.pseudorange_factor.get(), angular_rate - gyro_bias, acceleration_enu);
    if (signal.doppler_factor) {
      signal.shifted_doppler_factor = std::make_unique<TimeShiftedDopplerFactor>(signal.doppler_factor.get(), acceleration_enu);
    }
  }
}

double EstimatorCore::pseudorangeResidualMetres(const Keyframe& keyframe, const UsedSignal& signal) const {
  const KeyframeBlocks& b = keyframe.blocks;
  if (options_.time_offset_estimation.enabled && signal.shifted_pseudorange_factor) {
    return signal.shifted_pseudorange_factor->residualMetres(b.position_enu_m, b.orientation_xyzw,
                                                             &b.clock_bias_m[signal.clock_index], b.velocity_enu_m_per_s,
                                                             time_offset_correction_s_);
  }
  return signal.pseudorange_factor->residualMetres(b.position_enu_m, b.orientation_xyzw, &b.clock_bias_m[signal.clock_index]);
}

}  // namespace rfgo::estimator::internal
