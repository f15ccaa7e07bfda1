#include "rfgo/gnss/spp.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "rfgo/common/geodesy.h"
#include "rfgo/robust/robust_kernels.h"

namespace rfgo::gnss {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Iterations after which the set of satellites that pass the masks is frozen.
constexpr int kFreezeSetAfterIterations = 4;
/// Position update below which the linearization point is close enough for the elevation mask [m].
constexpr double kMaskActivationUpdateM = 1000.0;

/// Clock slot of a constellation.
Constellation clockConstellation(Constellation constellation, const SppOptions& options) {
  return receiverClockOf(constellation, options.qzss_shares_gps_clock);
}

struct Estimate {
  bool valid = false;
  std::string failure_reason;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::array<double, kConstellationCount> clocks{};
  std::vector<Constellation> clock_constellations;
  Eigen::MatrixXd covariance;
  int iterations = 0;
  int used = 0;
  double weighted_sum_squares = 0.0;
  std::vector<double> residuals;   ///< per measurement index (NaN if unused)
  std::vector<bool> used_flags;
};

/// Rows of the current linearization, and the constellations with a clock.
struct Linearization {
  std::vector<std::size_t> rows;  ///< measurement indices
  std::vector<Constellation> clock_constellations;
  std::array<int, kConstellationCount> clock_column{};
};

Linearization linearize(const std::vector<PreparedMeasurement>& measurements, const std::set<SatelliteId>& excluded,
                        const SppOptions& options) {
  Linearization lin;
  lin.clock_column.fill(-1);
  for (std::size_t i = 0; i < measurements.size(); ++i) {
    const PreparedMeasurement& m = measurements[i];
    if (!m.usable || excluded.count(m.satellite)) continue;
    lin.rows.push_back(i);
    const auto slot = static_cast<std::size_t>(clockConstellation(m.satellite.constellation, options));
    if (lin.clock_column[slot] < 0) {
      lin.clock_column[slot] = 3 + static_cast<int>(lin.clock_constellations.size());
      lin.clock_constellations.push_back(static_cast<Constellation>(slot));
    }
  }
  return lin;
}

/// Gauss-Newton weighted least squares. `robust_weights` (per measurement index, may be null: all 1) scale
/// the inverse variances (IRLS).
Estimate estimate(std::vector<PreparedMeasurement>* measurements, const GnssTime& time,
                  const IonosphereCoefficients& ionosphere, const SppOptions& options,
                  const Eigen::Vector3d& initial_position, const std::set<SatelliteId>& excluded,
                  const std::vector<double>* robust_weights = nullptr) {
  auto variance_of = [&](std::size_t index) {
    const double weight = robust_weights ? std::max((*robust_weights)[index], 1e-12) : 1.0;
    return (*measurements)[index].pseudorange_variance_m2 / weight;
  };
  Estimate result;
  result.position = initial_position;
  result.clocks.fill(0.0);
  std::vector<bool> previous_usable;
  double last_update_m = std::numeric_limits<double>::infinity();
  int masked_iterations = 0;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    applyReceiverGeometry(result.position, time, ionosphere, options.measurement, measurements);
    // The elevation mask only applies once the linearization point is close (last update < 1 km): far from
    // the solution the elevations are wrong and masking could drop satellites the solution needs.
    const bool mask_active = last_update_m <= kMaskActivationUpdateM;
    if (!mask_active) {
      for (PreparedMeasurement& m : *measurements) {
        if (m.satellite_valid && m.rejection == MeasurementRejection::kBelowElevationMask) m.usable = true;
      }
    } else {
      ++masked_iterations;
    }
    // Once the solution is near, freeze the satellite set: a satellite at the mask edge could otherwise
    // enter and leave on alternate iterations and prevent convergence.
    if (masked_iterations > kFreezeSetAfterIterations && previous_usable.size() == measurements->size()) {
      for (std::size_t i = 0; i < measurements->size(); ++i) {
        PreparedMeasurement& m = (*measurements)[i];
        if (m.satellite_valid) m.usable = previous_usable[i];
      }
    }
    previous_usable.resize(measurements->size());
    for (std::size_t i = 0; i < measurements->size(); ++i) previous_usable[i] = (*measurements)[i].usable;
    const Linearization lin = linearize(*measurements, excluded, options);
    const int unknowns = 3 + static_cast<int>(lin.clock_constellations.size());
    const int rows = static_cast<int>(lin.rows.size());
    if (rows < unknowns || rows < 4) {
      result.failure_reason = "only " + std::to_string(rows) + " usable satellites for " + std::to_string(unknowns) +
                              " unknowns (3 + " + std::to_string(lin.clock_constellations.size()) + " clocks)";
      return result;
    }
    Eigen::MatrixXd weighted_design(rows, unknowns);
    Eigen::VectorXd weighted_residual(rows);
    weighted_design.setZero();
    for (int r = 0; r < rows; ++r) {
      const PreparedMeasurement& m = (*measurements)[lin.rows[r]];
      const auto slot = static_cast<std::size_t>(clockConstellation(m.satellite.constellation, options));
      const double sigma = std::sqrt(variance_of(lin.rows[r]));
      const double predicted = m.geometric_range_m + result.clocks[slot];
      weighted_residual(r) = (m.corrected_pseudorange_m - predicted) / sigma;
      weighted_design.block<1, 3>(r, 0) = m.range_gradient_receiver_ecef.transpose() / sigma;
      weighted_design(r, lin.clock_column[slot]) = 1.0 / sigma;
    }
    const Eigen::MatrixXd normal = weighted_design.transpose() * weighted_design;
    const Eigen::LDLT<Eigen::MatrixXd> factor(normal);
    if (factor.info() != Eigen::Success || factor.rcond() < 1e-14) {
      result.failure_reason = "singular geometry";
      return result;
    }
    const Eigen::VectorXd dx = factor.solve(weighted_design.transpose() * weighted_residual);
    result.position += dx.head<3>();
    for (std::size_t c = 0; c < lin.clock_constellations.size(); ++c) {
      result.clocks[static_cast<std::size_t>(lin.clock_constellations[c])] += dx(3 + static_cast<int>(c));
    }
    result.iterations = iteration + 1;
    last_update_m = dx.head<3>().norm();
    if (!result.position.allFinite()) {
      result.failure_reason = "diverged";
      return result;
    }
    if (dx.norm() < options.convergence_threshold_m && mask_active) {
      // Final geometry at the solution: residuals, covariance, az/el.
      applyReceiverGeometry(result.position, time, ionosphere, options.measurement, measurements);
      if (masked_iterations > kFreezeSetAfterIterations) {
        for (std::size_t i = 0; i < measurements->size(); ++i) {
          PreparedMeasurement& m = (*measurements)[i];
          if (m.satellite_valid) m.usable = previous_usable[i];
        }
      }
      const Linearization final_lin = linearize(*measurements, excluded, options);
      const int final_rows = static_cast<int>(final_lin.rows.size());
      const int final_unknowns = 3 + static_cast<int>(final_lin.clock_constellations.size());
      if (final_rows < final_unknowns) {
        result.failure_reason = "satellites fell below the mask at the solution";
        return result;
      }
      Eigen::MatrixXd design = Eigen::MatrixXd::Zero(final_rows, final_unknowns);
      result.residuals.assign(measurements->size(), kNaN);
      result.used_flags.assign(measurements->size(), false);
      result.weighted_sum_squares = 0.0;
      for (int r = 0; r < final_rows; ++r) {
        const std::size_t index = final_lin.rows[r];
        const PreparedMeasurement& m = (*measurements)[index];
        const auto slot = static_cast<std::size_t>(clockConstellation(m.satellite.constellation, options));
        const double sigma = std::sqrt(variance_of(index));
        const double residual = m.corrected_pseudorange_m - (m.geometric_range_m + result.clocks[slot]);
        result.residuals[index] = residual;
        result.used_flags[index] = true;
        result.weighted_sum_squares += residual * residual / variance_of(index);
        design.block<1, 3>(r, 0) = m.range_gradient_receiver_ecef.transpose() / sigma;
        design(r, final_lin.clock_column[slot]) = 1.0 / sigma;
      }
      result.covariance = (design.transpose() * design).ldlt().solve(
          Eigen::MatrixXd::Identity(final_unknowns, final_unknowns));
      result.clock_constellations = final_lin.clock_constellations;
      result.used = final_rows;
      result.valid = true;
      return result;
    }
  }
  result.failure_reason = "no convergence in " + std::to_string(options.max_iterations) + " iterations";
  return result;
}

DilutionOfPrecision computeDop(const std::vector<PreparedMeasurement>& measurements, const std::vector<bool>& used,
                               const Eigen::Vector3d& position, int clocks, const std::vector<int>& clock_index) {
  DilutionOfPrecision dop;
  const geodesy::Geodetic geodetic = geodesy::ecefToGeodetic(position);
  const Eigen::Matrix3d rotation = geodesy::ecefToEnuRotation(geodetic.latitude_rad, geodetic.longitude_rad);
  std::vector<Eigen::RowVectorXd> rows;
  for (std::size_t i = 0; i < measurements.size(); ++i) {
    if (!used[i]) continue;
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(3 + clocks);
    row.head<3>() = -(rotation * measurements[i].line_of_sight_ecef).transpose();
    row(3 + clock_index[i]) = 1.0;
    rows.push_back(row);
  }
  Eigen::MatrixXd design(static_cast<int>(rows.size()), 3 + clocks);
  for (std::size_t r = 0; r < rows.size(); ++r) design.row(static_cast<int>(r)) = rows[r];
  const Eigen::MatrixXd q = (design.transpose() * design).ldlt().solve(Eigen::MatrixXd::Identity(3 + clocks, 3 + clocks));
  dop.geometric = std::sqrt(q.trace());
  dop.position = std::sqrt(q(0, 0) + q(1, 1) + q(2, 2));
  dop.horizontal = std::sqrt(q(0, 0) + q(1, 1));
  dop.vertical = std::sqrt(q(2, 2));
  dop.time = std::sqrt(q(3, 3));
  return dop;
}

/// Regularized upper incomplete gamma Q(a, x).
double upperRegularizedGamma(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double log_prefix = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 1000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-15) break;
    }
    return 1.0 - sum * std::exp(log_prefix);
  }
  // Continued fraction (modified Lentz).
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int n = 1; n < 1000; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return std::exp(log_prefix) * h;
}

}  // namespace

Constellation receiverClockOf(Constellation constellation, bool qzss_shares_gps_clock) {
  if (constellation == Constellation::kQzss && qzss_shares_gps_clock) return Constellation::kGps;
  return constellation;
}

double chiSquareUpperQuantile(int dof, double probability) {
  const double a = 0.5 * dof;
  double low = 0.0, high = std::max(10.0, 10.0 * dof);
  while (upperRegularizedGamma(a, 0.5 * high) > probability) high *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (low + high);
    if (upperRegularizedGamma(a, 0.5 * mid) > probability) low = mid; else high = mid;
  }
  return 0.5 * (low + high);
}

SppOptions SppOptions::rtklibCompatible() {
  SppOptions options;
  options.measurement.ionosphere_source = IonosphereModelSource::kGpsForAll;
  options.measurement.variance.cn0_std_m = 0.0;
  options.measurement.variance.minimum_elevation_rad = 0.0;
  options.measurement.fallback_gps_klobuchar = broadcastKlobucharFallback();
  options.measurement.troposphere.zero_outside_heights = true;
  options.measurement.variance.doppler_std_hz = 1.0;
  options.measurement.rtklib_compatible_sagnac_rate = true;
  options.enable_raim_fde = false;  // rnx2rtkp's default: plain weighted least squares
  options.irls_kernel = SppRobustKernel::kNone;
  return options;
}

SppOptions SppOptions::plainWls() {
  SppOptions options;
  options.enable_raim_fde = false;
  options.irls_kernel = SppRobustKernel::kNone;
  return options;
}

SppSolution solveSppFromSatellites(std::vector<PreparedMeasurement> measurements, const GnssTime& time,
                                   const IonosphereCoefficients& ionosphere, const SppOptions& options,
                                   const Eigen::Vector3d* initial_position_m) {
  const Eigen::Vector3d start = initial_position_m ? *initial_position_m : options.default_initial_position_m;
  std::set<SatelliteId> excluded;
  Estimate best = estimate(&measurements, time, ionosphere, options, start, excluded);

  if (best.valid && options.enable_raim_fde) {
    for (int exclusion = 0; exclusion < options.raim_max_exclusions; ++exclusion) {
      const int dof = best.used - (3 + static_cast<int>(best.clock_constellations.size()));
      if (dof < 1) break;
      if (best.weighted_sum_squares <= chiSquareUpperQuantile(dof, options.raim_false_alarm_probability)) break;
      Estimate candidate_best;
      SatelliteId candidate_satellite;
      for (std::size_t i = 0; i < measurements.size(); ++i) {
        if (!best.used_flags[i]) continue;
        std::set<SatelliteId> trial = excluded;
        trial.insert(measurements[i].satellite);
        std::vector<PreparedMeasurement> copy = measurements;
        Estimate candidate = estimate(&copy, time, ionosphere, options, best.position, trial);
        if (!candidate.valid) continue;
        if (candidate.used - (3 + static_cast<int>(candidate.clock_constellations.size())) < 1) continue;
        if (!candidate_best.valid || candidate.weighted_sum_squares < candidate_best.weighted_sum_squares) {
          candidate_best = candidate;
          candidate_satellite = measurements[i].satellite;
        }
      }
      if (!candidate_best.valid) break;
      excluded.insert(candidate_satellite);
      best = estimate(&measurements, time, ionosphere, options, candidate_best.position, excluded);
      if (!best.valid) break;
    }
  }
  // IRLS: re-solve with the kernel's weight rho'(u^2) of each whitened residual u at the previous solution.
  std::vector<double> robust_weights(measurements.size(), 1.0);
  if (best.valid && options.irls_kernel != SppRobustKernel::kNone) {
    for (int iteration = 0; iteration < options.irls_iterations; ++iteration) {
      for (std::size_t i = 0; i < measurements.size(); ++i) {
        if (!best.used_flags[i]) continue;
        const double squared = best.residuals[i] * best.residuals[i] / measurements[i].pseudorange_variance_m2;
        double rho[3];
        if (options.irls_kernel == SppRobustKernel::kHuber) {
          robust::evaluateHuber(squared, options.irls_threshold, rho);
        } else {
          robust::evaluateCauchy(squared, options.irls_threshold, rho);
        }
        robust_weights[i] = rho[1];
      }
      const Estimate next = estimate(&measurements, time, ionosphere, options, best.position, excluded, &robust_weights);
      if (!next.valid) break;
      const double moved_m = (next.position - best.position).norm();
      best = next;
      if (moved_m < options.irls_convergence_m) break;
    }
  }
  // Leave the measurements linearized at the reported solution.
  if (best.valid) applyReceiverGeometry(best.position, time, ionosphere, options.measurement, &measurements);

  SppSolution solution;
  solution.time = time;
  solution.receiver_clock_m.fill(kNaN);
  solution.valid = best.valid;
  solution.failure_reason = best.failure_reason;
  solution.iterations = best.iterations;
  solution.raim_excluded.assign(excluded.begin(), excluded.end());
  for (std::size_t i = 0; i < measurements.size(); ++i) {
    const PreparedMeasurement& m = measurements[i];
    SppSatelliteResidual residual;
    residual.satellite = m.satellite;
    residual.signal_code = m.signal_code;
    residual.azimuth_rad = m.azimuth_rad;
    residual.elevation_rad = m.elevation_rad;
    residual.variance_m2 = m.pseudorange_variance_m2;
    residual.cn0_dbhz = m.cn0_dbhz;
    residual.excluded_by_raim = excluded.count(m.satellite) > 0;
    residual.used = best.valid && best.used_flags[i];
    residual.robust_weight = residual.used ? robust_weights[i] : 0.0;
    residual.residual_m = residual.used ? best.residuals[i] : kNaN;
    if (!residual.used && best.valid && m.satellite_valid) {
      // Unused but computable (masked, RAIM-excluded): its residual at the solution, for diagnostics.
      const double clock = best.clocks[static_cast<std::size_t>(clockConstellation(m.satellite.constellation, options))];
      const bool has_clock = std::find(best.clock_constellations.begin(), best.clock_constellations.end(),
                                       clockConstellation(m.satellite.constellation, options)) !=
                             best.clock_constellations.end();
      if (has_clock) residual.residual_m = m.corrected_pseudorange_m - (m.geometric_range_m + clock);
    }
    residual.rejection = residual.used               ? MeasurementRejection::kNone
                         : residual.excluded_by_raim ? MeasurementRejection::kExcludedByFaultDetection
                                                     : m.rejection;
    residual.reason = measurementRejectionText(residual.rejection);
    solution.satellites.push_back(residual);
  }
  if (!best.valid) return solution;

  solution.position_ecef_m = best.position;
  solution.clock_constellations = best.clock_constellations;
  for (Constellation c : best.clock_constellations) solution.receiver_clock_m[static_cast<std::size_t>(c)] = best.clocks[static_cast<std::size_t>(c)];
  solution.state_covariance = best.covariance;
  solution.position_covariance_ecef_m2 = best.covariance.topLeftCorner<3, 3>();
  const geodesy::Geodetic geodetic = geodesy::ecefToGeodetic(best.position);
  const Eigen::Matrix3d rotation = geodesy::ecefToEnuRotation(geodetic.latitude_rad, geodetic.longitude_rad);
  solution.position_covariance_enu_m2 = rotation * solution.position_covariance_ecef_m2 * rotation.transpose();
  solution.satellites_used = best.used;
  solution.weighted_residual_sum_squares = best.weighted_sum_squares;
  std::vector<int> clock_index(measurements.size(), 0);
  for (std::size_t i = 0; i < measurements.size(); ++i) {
    const Constellation slot = clockConstellation(measurements[i].satellite.constellation, options);
    const auto found = std::find(best.clock_constellations.begin(), best.clock_constellations.end(), slot);
    clock_index[i] = static_cast<int>(found - best.clock_constellations.begin());
  }
  solution.dop = computeDop(measurements, best.used_flags, best.position,
                            static_cast<int>(best.clock_constellations.size()), clock_index);
  if (options.solve_velocity) {
    solveVelocity(measurements, &solution,
                  options.measurement.rtklib_compatible_sagnac_rate ? SagnacRateForm::kRtklib243
                                                                    : SagnacRateForm::kTimeDerivative);
  }
  return solution;
}

SppSolution solveSpp(const ObservationEpoch& epoch, const EphemerisStore& store, const SppOptions& options,
                     const Eigen::Vector3d* initial_position_m) {
  return solveSppFromSatellites(computeSatellites(epoch, store, options.measurement), epoch.time,
                                store.ionosphere(), options, initial_position_m);
}

}  // namespace rfgo::gnss
