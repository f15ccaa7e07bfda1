#pragma once
/// @file clock_factors.h
/// Receiver clock process model between consecutive keyframes i and j (dt = t_j - t_i):
///
///   ClockBiasRandomWalkFactor   r = ( b_j - b_i - d_i * dt ) / sigma_b,   sigma_b^2 = q_bias * dt + q_drift * dt^3 / 3
///   ClockDriftRandomWalkFactor  r = ( d_j - d_i ) / sigma_d,              sigma_d^2 = q_drift * dt
///   InterSystemBiasRandomWalkFactor
///                               r = ( (b_s,j - b_ref,j) - (b_s,i - b_ref,i) ) / sigma_isb,  sigma_isb^2 = q_isb * dt
///
/// b is a receiver clock bias [m] as seen by one constellation and d the (shared) clock drift [m/s]; q_bias
/// [m^2/s] and q_drift [m^2/s^3] are the two-state clock's spectral densities (see ClockModelOptions).
///
/// With the default ClockModel::kSharedClockWithInterSystemBias the receiver has ONE clock: the reference
/// constellation's bias b_ref follows the two-state random walk, and every other constellation's bias is
/// b_s = b_ref + isb_s, with the inter-system bias isb_s a slow random walk of density q_isb. It is
/// parameterized by the per-constellation biases b_s themselves (so the pseudorange factors see one clock
/// block each), and the InterSystemBiasRandomWalkFactor constrains the change of b_s - b_ref.

#include <ceres/sized_cost_function.h>

#include <cstdint>

namespace rfgo::estimator {

/// Spectral densities of the two-state receiver clock, in range units. Defaults: a TCXO, as in u-blox
/// receivers (Allan h0 ~ 2e-19, h-2 ~ 2e-20: q_bias ~ c^2 h0 / 2, q_drift ~ 2 pi^2 c^2 h-2).
/// How the clocks of several constellations are related.
enum class ClockModel : std::uint8_t {
  /// One receiver clock (bias + drift) and an inter-system bias per further constellation (default).
  kSharedClockWithInterSystemBias,
  /// Every constellation's clock bias random-walks on its own at q_bias (the model before rfgo 0.2).
  kIndependentPerConstellation,
};

struct ClockModelOptions {
  ClockModel model = ClockModel::kSharedClockWithInterSystemBias;
  double bias_noise_density_m2_per_s = 0.1;      ///< q_bias [m^2/s]
  double drift_noise_density_m2_per_s3 = 0.1;    ///< q_drift [m^2/s^3]
  /// q_isb [m^2/s]: inter-system biases are hardware delays that change with temperature only (about
  /// 3 cm per sqrt(s) at the default, 0.14 m over a 20 s window).
  double inter_system_bias_noise_density_m2_per_s = 1e-3;
  double minimum_sigma_m = 1e-3;                 ///< floor on every sigma, for dt -> 0 [m]
};

class ClockBiasRandomWalkFactor final : public ceres::SizedCostFunction<1, 1, 1, 1> {
 public:
  /// Parameter blocks: bias_i [1], drift_i [1], bias_j [1].
  ClockBiasRandomWalkFactor(double dt_s, const ClockModelOptions& options);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  double dt_s_;
  double inverse_sigma_;
};

class ClockDriftRandomWalkFactor final : public ceres::SizedCostFunction<1, 1, 1> {
 public:
  /// Parameter blocks: drift_i [1], drift_j [1].
  ClockDriftRandomWalkFactor(double dt_s, const ClockModelOptions& options);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  double inverse_sigma_;
};

class InterSystemBiasRandomWalkFactor final : public ceres::SizedCostFunction<1, 1, 1, 1, 1> {
 public:
  /// Parameter blocks: bias_s,i [1], bias_ref,i [1], bias_s,j [1], bias_ref,j [1] (all [m]).
  InterSystemBiasRandomWalkFactor(double dt_s, const ClockModelOptions& options);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  double inverse_sigma_;
};

}  // namespace rfgo::estimator
