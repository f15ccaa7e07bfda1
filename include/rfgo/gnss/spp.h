#pragma once
/// @file spp.h
/// Weighted-least-squares single-point positioning on the measurement model of measurement_model.h.
///
/// State: ECEF position [m] and one receiver clock [m] per constellation present (an inter-system bias model;
/// QZSS shares the GPS clock by default since QZSST = GPST). Gauss-Newton from `initial_position` (or the
/// Earth's centre), re-linearizing the geometry, mask, atmosphere and variances at each iteration, until the
/// update is below `convergence_threshold_m`. Weights are 1/variance of the measurement model.
/// A solution needs at least 3 + (number of clocks) usable satellites; otherwise there is none and
/// `failure_reason` says why. By default the fix is robust: iteratively reweighted least squares with a Cauchy
/// kernel (scale 2.385 whitened residuals, 95 % efficiency under Gaussian noise): from the WLS solution,
/// each pseudorange is re-weighted by rho'(u^2) of its whitened residual u and the fix solved again until it
/// moves less than `irls_convergence_m`. Measured on UrbanNav TST (GPS+BeiDou, 485 SPAN epochs, 2D RMSE):
/// plain WLS 23.69 m, RAIM FDE 24.68 m, IRLS Huber 1.345 19.99 m, IRLS Cauchy 2.385 19.79 m (all 100 %
/// available, 1742 of 1760 epochs solved). RAIM FDE stays available (`enable_raim_fde`): while the normalized sum of squared residuals
/// exceeds the chi-square quantile for `raim_false_alarm_probability`, the satellite whose exclusion leaves the
/// smallest sum is removed (at most `raim_max_exclusions`, keeping one redundant measurement); IRLS, when also
/// set, runs after it. SppOptions::plainWls() (and rtklibCompatible()) is the paper's plain weighted least
/// squares without any rejection or re-weighting, for comparisons.
/// The design rows are observation_model.h's range gradients.
/// Velocity: weighted least squares on the corrected range rates (Doppler) for the ECEF velocity and one
/// receiver clock drift, at the solved position.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rfgo/gnss/measurement_model.h"
#include "rfgo/gnss/observation_model.h"

namespace rfgo::gnss {

/// The robust kernel of the iteratively reweighted least squares (robust_kernels.h).
enum class SppRobustKernel : std::uint8_t { kNone, kHuber, kCauchy };

/// Tunables of single-point positioning.
struct SppOptions {
  MeasurementModelOptions measurement;   ///< signals, masks, corrections, variances
  int max_iterations = 10;               ///< Gauss-Newton iterations
  double convergence_threshold_m = 1e-4; ///< stop when |dx| is below [m]
  bool qzss_shares_gps_clock = true;     ///< QZSS uses the GPS receiver clock
  bool enable_raim_fde = false;          ///< chi-square fault detection and exclusion
  double raim_false_alarm_probability = 1e-3;  ///< of the chi-square test
  int raim_max_exclusions = 3;           ///< satellites RAIM may exclude per epoch
  /// IRLS after the (RAIM) solution: each pseudorange re-weighted by rho'(u^2) of its whitened residual u
  /// (default Cauchy: the robust fix; kNone with enable_raim_fde false: plain WLS).
  SppRobustKernel irls_kernel = SppRobustKernel::kCauchy;
  double irls_threshold = 2.385;         ///< kernel scale a [whitened residual, -]
  int irls_iterations = 50;              ///< re-weightings at most
  double irls_convergence_m = 1e-3;      ///< stop when the position moves less [m]
  bool solve_velocity = true;            ///< Doppler velocity and clock drift
  /// Initial linearization point when none is given: the Earth's centre (the first iteration keeps every
  /// satellite and applies no atmosphere, exactly as RTKLIB does).
  Eigen::Vector3d default_initial_position_m = Eigen::Vector3d::Zero();

  /// The settings that reproduce RTKLIB 2.4.3 `rnx2rtkp -p 0` with Klobuchar and Saastamoinen: GPS Klobuchar
  /// for every constellation, no C/N0 variance term, Doppler weights equal in Hz, RTKLIB's default Klobuchar
  /// set when the navigation files carry none, Saastamoinen cut off outside -100 m..10 km.
  /// Plain WLS, RTKLIB's sign of the Sagnac range rate (observation_model.h) and no RAIM.
  static SppOptions rtklibCompatible();
  /// The defaults with plain weighted least squares (no fault exclusion): the paper's baseline.
  static SppOptions plainWls();
};

/// One satellite in a solution.
struct SppSatelliteResidual {
  SatelliteId satellite;
  std::string signal_code;
  bool used = false;              ///< in the final fix
  bool excluded_by_raim = false;
  MeasurementRejection rejection = MeasurementRejection::kNone;  ///< why not used
  std::string reason;             ///< measurementRejectionText(rejection), for display
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;
  double residual_m = 0.0;        ///< corrected pseudorange - model at the solution [m]; also given for an
                                  ///< unused satellite whose constellation has a clock, else NaN
  double variance_m2 = 0.0;
  double robust_weight = 0.0;     ///< IRLS weight in the fix (1 without IRLS; 0 when not used)
  double range_rate_residual_m_per_s = 0.0;  ///< when the velocity was solved and the Doppler used
  double cn0_dbhz = kNotAvailable;
};

/// Dilutions of precision (from the unweighted geometry, ENU).
struct DilutionOfPrecision {
  double geometric = 0.0, position = 0.0, horizontal = 0.0, vertical = 0.0, time = 0.0;
};

/// A single-point solution.
struct SppSolution {
  bool valid = false;
  std::string failure_reason;
  GnssTime time;                                     ///< receiver time tag of the epoch
  Eigen::Vector3d position_ecef_m = Eigen::Vector3d::Zero();
  /// Receiver clock per constellation [m] (NaN for a constellation without a clock in this fix).
  std::array<double, kConstellationCount> receiver_clock_m{};
  Eigen::Matrix3d position_covariance_ecef_m2 = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d position_covariance_enu_m2 = Eigen::Matrix3d::Zero();
  Eigen::MatrixXd state_covariance;                  ///< [x y z, clocks in the order of clock_constellations]
  std::vector<Constellation> clock_constellations;
  DilutionOfPrecision dop;
  int satellites_used = 0;
  int iterations = 0;
  double weighted_residual_sum_squares = 0.0;        ///< sum w r^2 / sigma^2 of the used satellites (w: IRLS weight)
  std::vector<SppSatelliteResidual> satellites;      ///< every satellite of the epoch
  std::vector<SatelliteId> raim_excluded;

  bool velocity_valid = false;
  std::string velocity_failure_reason;
  Eigen::Vector3d velocity_ecef_m_per_s = Eigen::Vector3d::Zero();
  double clock_drift_m_per_s = 0.0;
  Eigen::Matrix3d velocity_covariance_ecef_m2_per_s2 = Eigen::Matrix3d::Zero();
  int dopplers_used = 0;
};

/// The receiver clock a constellation's pseudoranges refer to: its own, except QZSS on the GPS clock when
/// `qzss_shares_gps_clock`. The one rule of the single-point fix, the window, the EKF and the batch graph.
Constellation receiverClockOf(Constellation constellation, bool qzss_shares_gps_clock);
/// receiverClockOf() as an index into the per-constellation clock arrays (0 .. kConstellationCount - 1).
inline int receiverClockIndex(Constellation constellation, bool qzss_shares_gps_clock) {
  return static_cast<int>(receiverClockOf(constellation, qzss_shares_gps_clock));
}

/// Solves one epoch. `initial_position_m` may be null (then options.default_initial_position_m).
SppSolution solveSpp(const ObservationEpoch& epoch, const EphemerisStore& store, const SppOptions& options,
                     const Eigen::Vector3d* initial_position_m = nullptr);

/// Solves the position from already computed satellites (computeSatellites), e.g. by the estimator.
SppSolution solveSppFromSatellites(std::vector<PreparedMeasurement> measurements, const GnssTime& time,
                                   const IonosphereCoefficients& ionosphere, const SppOptions& options,
                                   const Eigen::Vector3d* initial_position_m = nullptr);

/// Doppler velocity and clock drift at the given (solved) geometry; fills the velocity fields of `solution`.
/// The range-rate model is observation_model.h's, with the given Sagnac-rate form.
void solveVelocity(const std::vector<PreparedMeasurement>& measurements, SppSolution* solution,
                   SagnacRateForm sagnac_rate_form = SagnacRateForm::kTimeDerivative);

/// Upper quantile of the chi-square distribution: x with P(X > x) = probability for `dof` degrees of freedom.
double chiSquareUpperQuantile(int dof, double probability);

}  // namespace rfgo::gnss
