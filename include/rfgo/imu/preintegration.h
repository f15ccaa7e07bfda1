#pragma once
/// @file preintegration.h
/// IMU preintegration on SO(3) between two keyframes (Forster et al., "On-Manifold Preintegration for
/// Real-Time Visual-Inertial Odometry", T-RO 2016; section IV-C of the paper), with the integration
/// scheme chosen behind one interface (as IC-GVINS does for its preintegration variants).
///
/// Preintegrated quantities, in the body frame of keyframe i (times t_i, t_j, Δt = t_j − t_i):
///   ΔR_ij = R_iᵀ R_j,  Δv_ij = R_iᵀ(v_j − v_i − g Δt),  Δp_ij = R_iᵀ(p_j − p_i − v_i Δt − ½ g Δt²)
/// computed from bias-corrected samples â = ã − b_a, ω̂ = ω̃ − b_g held at the linearisation bias.
///
/// Schemes, for one interval [t_k, t_k+1] of length δt between consecutive samples A and B:
///   kMidpoint (default): φ = ½(ω̂_A + ω̂_B)·δt + (1/12)(ω̂_A δt) × (ω̂_B δt)   (two-sample coning term,
///                        the second Magnus term for linearly varying rate), R_k+1 = R_k·Exp(φ);
///                        a_A = R_k â_A, a_B = R_k+1 â_B;  Δv += ½(a_A + a_B)·δt (trapezoid);
///                        Δp += Δv·δt + (2a_A + a_B)·δt²/6 (exact for linear acceleration).
///                        Global error O(δt²).
///   kEuler:              Forster's sample-and-hold: φ = ω̂_A δt, a = R_k â_A, Δp += Δv δt + ½aδt²,
///                        Δv += aδt. Global error O(δt); for comparison.
///
/// Noise. White noise is continuous-time with the densities of ImuNoiseParameters (SI units); over an
/// interval of length δt it enters as the interval-averaged measurement error with covariance
/// density²/δt·I (Forster eq. 40). That matches an IMU whose per-sample noise is white with variance
/// density²·rate. The 9×9 covariance of (δθ, δv, δp) (δθ a right perturbation: ΔR_true = ΔR·Exp(δθ)) is
/// propagated with the scheme's own linearisation; the bias random walk enters the IMU factor as
/// density²·Δt on the bias-change residuals (factorCovariance()).
///
/// Bias. First-order bias Jacobians ∂(δθ, Δv, Δp)/∂(b_a, b_g) are accumulated, so
/// corrected(bias) gives ΔR·Exp(J_R^g δb_g), Δv + J_v^a δb_a + J_v^g δb_g, Δp + ... without
/// re-integration. When the bias moves from the linearisation point by more than the thresholds,
/// needsRepropagation() says so and repropagate(bias) re-integrates the stored samples.
///
/// Samples. addSample() accepts samples in time order: irregular spacing is fine; a sample within
/// duplicate_tolerance_s of the newest one is a duplicate, one older than that is out of order; both are
/// rejected and counted. Keyframe times between samples are handled by linear interpolation of the two
/// bracketing samples: samples at or before start_time_s only serve to interpolate the start; finish()
/// interpolates the end sample between the last sample before and the first sample after end_time_s.
/// Without a bracketing sample the nearest sample is held (counted as extrapolated). Results are
/// complete after finish(); the IMU factor requires a finished preintegration.
///
/// Streaming keyframes: feed samples as they arrive; when keyframe t_j is due and a sample at or after
/// t_j has been added, call finish(t_j), create the next Preintegration at start t_j and feed it
/// handoverSamples() (the raw samples bracketing t_j), then continue with the stream.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <vector>

#include "rfgo/imu/imu_bias.h"
#include "rfgo/imu/imu_sample.h"

namespace rfgo::imu {

enum class IntegrationScheme { kMidpoint, kEuler };

/// Tunables of the preintegration.
struct PreintegrationOptions {
  IntegrationScheme scheme = IntegrationScheme::kMidpoint;
  /// Samples closer than this to the newest accepted sample are duplicates [s]; 1 us is 5x the
  /// resolution of a GPST double (~0.24 us).
  double duplicate_tolerance_s = 1e-6;
  /// Intervals longer than this are still integrated but counted in SampleStatistics::long_gaps [s].
  double max_sample_interval_s = 0.05;
  /// Re-integrate when |b_a − b_a,lin|_∞ exceeds this [m/s^2] (Δv, Δp are linear in b_a except through
  /// the small cross terms with b_g, so this can be loose).
  double repropagation_threshold_accelerometer_m_per_s2 = 0.05;
  /// Re-integrate when |b_g − b_g,lin|_∞ exceeds this [rad/s]: second-order error ~ (δb_g·Δt)²/2.
  double repropagation_threshold_gyroscope_rad_per_s = 2e-3;
};

/// What happened to one sample given to addSample().
enum class SampleStatus { kIntegrated, kBeforeStart, kDuplicate, kOutOfOrder, kAfterFinish, kInvalid };

/// Counters over all addSample() calls.
struct SampleStatistics {
  int accepted = 0;            ///< samples used (integrated or used to interpolate the start)
  int duplicates = 0;          ///< rejected: same time as the newest sample (within the tolerance)
  int out_of_order = 0;        ///< rejected: older than the newest sample
  int invalid = 0;             ///< rejected: non-finite time or values
  int after_finish = 0;        ///< rejected: arrived after finish()
  int long_gaps = 0;           ///< integrated intervals longer than max_sample_interval_s
  bool start_extrapolated = false;  ///< no sample at or before the start: the first sample was held back
  bool end_extrapolated = false;    ///< no sample at or after the end: the last sample was held forward
};

/// Preintegration between two keyframes. Create with Preintegration::create(); not copyable.
class Preintegration {
 public:
  static std::unique_ptr<Preintegration> create(const PreintegrationOptions& options,
                                                const ImuNoiseParameters& noise,
                                                const ImuBias& linearization_bias, double start_time_s);
  virtual ~Preintegration() = default;
  Preintegration(const Preintegration&) = delete;
  Preintegration& operator=(const Preintegration&) = delete;

  /// Feeds one sample (see the file comment for what is accepted).
  SampleStatus addSample(const ImuSample& sample);
  /// Closes the interval at end_time_s (> start time, >= the second-newest sample time). After this,
  /// further samples are rejected. Throws std::invalid_argument if end_time_s is not after the start or
  /// lies before already integrated samples, std::logic_error if there was no sample at all.
  void finish(double end_time_s);
  /// Streaming without a keyframe end (an IMU-rate predictor): integrates the newest sample now instead of
  /// holding it for finish()'s interpolation, so that the deltas reach the newest sample's time. The result
  /// equals finish(newest sample time) while further samples can still be added.
  void integrateNewest();
  bool finished() const { return finished_; }

  /// Re-integrates the stored samples at a new linearisation bias (and resets the bias Jacobians).
  void repropagate(const ImuBias& bias);
  /// Whether `bias` is far enough from the linearisation bias for repropagate() to be worth it.
  bool needsRepropagation(const ImuBias& bias) const;

  double startTime() const { return start_time_s_; }
  double endTime() const { return integrated_time_s_; }
  /// Δt = t_j − t_i [s], summed over the intervals.
  double deltaTime() const { return delta_time_s_; }
  const ImuBias& linearizationBias() const { return linearization_bias_; }
  const Eigen::Quaterniond& deltaRotation() const { return delta_rotation_; }
  Eigen::Matrix3d deltaRotationMatrix() const { return delta_rotation_.toRotationMatrix(); }
  const Eigen::Vector3d& deltaVelocity() const { return delta_velocity_; }
  const Eigen::Vector3d& deltaPosition() const { return delta_position_; }

  /// The preintegrated values first-order corrected to another bias.
  struct Delta {
    Eigen::Quaterniond rotation;
    Eigen::Vector3d velocity;
    Eigen::Vector3d position;
  };
  Delta corrected(const ImuBias& bias) const;

  /// ∂(δθ, Δv, Δp)/∂(b_a, b_g): rows (rotation, velocity, position), columns (accelerometer, gyroscope).
  const Eigen::Matrix<double, 9, 6>& biasJacobian() const { return bias_jacobian_; }
  /// Covariance of (δθ, δv, δp) from white noise [rad², (m/s)², m²].
  const Eigen::Matrix<double, 9, 9>& covariance() const { return covariance_; }
  /// The IMU factor's 15×15 covariance: covariance() (plus the time-shift term of setTimeShiftStd()) and
  /// diag(σ_ba²·Δt·I, σ_bg²·Δt·I) for the bias changes, in residual order (rotation, velocity, position, accel-bias change, gyro-bias change).
  Eigen::Matrix<double, 15, 15> factorCovariance() const;
  /// ∂(δθ, Δv, Δp)/∂τ at τ = 0, where the deltas of τ integrate the same samples over [t_i + τ, t_j + τ]: what an
  /// error τ in the IMU-to-keyframe time offset does to the deltas (a sample stamped τ early is integrated τ too
  /// early). From the bias-corrected angular rate ω and specific force a at both ends (straight lines fitted to
  /// the first and last 0.1 s, taken at the ends) and the deltas:
  ///   ∂δθ/∂τ = ω_j − ΔRᵀ ω_i,   ∂Δv/∂τ = ΔR a_j − a_i + Δv × ω_i,   ∂Δp/∂τ = Δv − Δt a_i + Δp × ω_i.
  /// Zero without integrated samples.
  Eigen::Matrix<double, 9, 1> timeShiftJacobian() const;
  /// Models an unknown IMU-to-keyframe time offset of 1-sigma `std_s` [s] in the factor, so that it gives way
  /// where the motion changes (an onset of acceleration, a turn) by what such an offset would move the deltas
  /// there. With u = `up_body` (the unit vertical in the body frame at the start), P = I − u uᵀ and
  /// J = timeShiftJacobian(), factorCovariance() gains
  ///   rotation: std_s² (uᵀ J_θ)² u uᵀ,   velocity: std_s² |P J_v|² P,   position: std_s² |P J_p|² P.
  /// What is kept are the changes that last: of the yaw rate (a turn) and of the horizontal acceleration
  /// (pulling away, braking). A vehicle's vertical acceleration and its roll and pitch rates only oscillate
  /// (suspension, a walker's steps); an offset's errors of those cancel from one interval to the next (over
  /// consecutive intervals they sum to std_s times the change over the whole span), and modelling them as
  /// independent would free what the GNSS holds poorly (the height). The horizontal part goes in every
  /// horizontal direction, not only along J: at start-up, when the offset is not known, neither are the
  /// heading (at rest) nor the mounting about the vertical, and a factor stiff across J would hold the state
  /// on the IMU's own, possibly turned, direction of motion. std_s 0 (the default): not modelled.
  void setTimeShiftStd(double std_s, const Eigen::Vector3d& up_body);
  double timeShiftStd() const { return time_shift_std_s_; }
  /// Upper-triangular L with Lᵀ·L = factorCovariance()⁻¹ (computed at finish() and repropagate()).
  /// If that covariance is singular (zero noise densities), its diagonal is floored at
  /// max(1e-12·largest variance, 1e-30) first.
  const Eigen::Matrix<double, 15, 15>& sqrtInformation() const { return sqrt_information_; }

  const SampleStatistics& statistics() const { return statistics_; }
  /// After finish(): the raw samples the next interval (starting at endTime()) needs — the last one at or
  /// before the end and, if it was already added, the first one after it.
  std::vector<ImuSample> handoverSamples() const;
  /// The samples actually integrated, including the interpolated start and end samples.
  const std::vector<ImuSample>& integrationSamples() const { return nodes_; }
  const ImuNoiseParameters& noise() const { return noise_; }
  const PreintegrationOptions& options() const { return options_; }

 protected:
  Preintegration(const PreintegrationOptions& options, const ImuNoiseParameters& noise,
                 const ImuBias& linearization_bias, double start_time_s);

  /// Linearisation of one interval. The error-state transition has the fixed structure
  ///   F = [[A, 0, 0], [B, I, 0], [C, δt·I, I]]   (rows/columns δθ, δv, δp),
  /// and G (9×6) is its Jacobian with respect to (b_a, b_g), which is also the input matrix of the
  /// interval-averaged measurement noise.
  struct IntervalJacobians {
    Eigen::Matrix3d rotation_rotation;  ///< A = ∂δθ'/∂δθ
    Eigen::Matrix3d velocity_rotation;  ///< B = ∂δv'/∂δθ
    Eigen::Matrix3d position_rotation;  ///< C = ∂δp'/∂δθ
    Eigen::Matrix<double, 9, 6> bias_input;
  };

  /// One interval from `from` to `to` (δt = to.time_s − from.time_s > 0) at the linearisation bias:
  /// updates delta_rotation_, delta_velocity_, delta_position_ and fills the interval's Jacobians.
  virtual void integrateInterval(const ImuSample& from, const ImuSample& to, double delta_time_s,
                                 IntervalJacobians* jacobians) = 0;

  ImuBias linearization_bias_;
  Eigen::Quaterniond delta_rotation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d delta_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d delta_position_ = Eigen::Vector3d::Zero();

 private:
  void integrateTo(const ImuSample& sample);
  void propagate(const IntervalJacobians& jacobians, double delta_time_s);
  void resetDeltas();
  void updateSqrtInformation();

  PreintegrationOptions options_;
  ImuNoiseParameters noise_;
  double start_time_s_ = 0.0;
  double integrated_time_s_ = 0.0;
  double delta_time_s_ = 0.0;
  double newest_time_s_ = 0.0;
  bool have_newest_ = false;
  bool have_before_start_ = false;
  ImuSample before_start_;
  bool have_pending_ = false;
  ImuSample pending_;
  bool have_last_raw_ = false;
  ImuSample last_raw_;  // the newest raw (not interpolated) sample integrated so far
  std::vector<ImuSample> handover_;
  bool finished_ = false;
  std::vector<ImuSample> nodes_;
  Eigen::Matrix<double, 9, 6> bias_jacobian_ = Eigen::Matrix<double, 9, 6>::Zero();
  Eigen::Matrix<double, 9, 9> covariance_ = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 15, 15> sqrt_information_ = Eigen::Matrix<double, 15, 15>::Zero();
  double time_shift_std_s_ = 0.0;
  Eigen::Vector3d time_shift_up_body_ = Eigen::Vector3d::UnitZ();
  SampleStatistics statistics_;
};

/// Linear interpolation of two samples at time_s (clamped to [a.time_s, b.time_s]).
ImuSample interpolateSample(const ImuSample& a, const ImuSample& b, double time_s);

/// Convenience: preintegrates a time-ordered buffer over [start_time_s, end_time_s], using the last
/// sample at or before the start and the first at or after the end for interpolation, and finishes it.
std::unique_ptr<Preintegration> preintegrateBuffer(const std::vector<ImuSample>& samples, double start_time_s,
                                                   double end_time_s, const PreintegrationOptions& options,
                                                   const ImuNoiseParameters& noise, const ImuBias& bias);

}  // namespace rfgo::imu
