#include "rfgo/estimator/protection_levels.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>

namespace rfgo::estimator {
namespace {

// The smallest eigenvalue of a satellite set's residual energy E_S [1/m^2]: below it the window cannot see that
// bias, which is then sqrt(lambda / 1e-9) ~ 2e5 m, beyond any alert limit.
constexpr double kSmallestResidualEnergy = 1e-9;

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Phi^-1(p) for p in (0.5, 1): bisection on erfc (ample for a per-epoch call).
double normalQuantile(double p) {
  double low = 0.0, high = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double middle = 0.5 * (low + high);
    (normalCdf(middle) < p ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

// P(X < threshold) for X non-central chi-square with 1 or 2 degrees of freedom and non-centrality lambda.
double nonCentralChiSquareCdf(int degrees_of_freedom, double lambda, double threshold) {
  if (degrees_of_freedom == 1) {
    const double root_t = std::sqrt(threshold), root_lambda = std::sqrt(lambda);
    return normalCdf(root_t - root_lambda) - normalCdf(-root_t - root_lambda);
  }
  // Two degrees: the Poisson(lambda / 2) mixture of central chi-squares of 2 + 2j degrees, whose CDF is
  // 1 - exp(-t/2) sum_{i <= j} (t/2)^i / i!.
  const double half_t = 0.5 * threshold, half_lambda = 0.5 * lambda;
  double poisson = std::exp(-half_lambda), term = std::exp(-half_t), partial = term, cdf = 0.0;
  for (int j = 0; j < 2000; ++j) {
    cdf += poisson * (1.0 - partial);
    poisson *= half_lambda / (j + 1);
    term *= half_t / (j + 1);
    partial += term;
    if (j > half_lambda && poisson < 1e-18) break;
  }
  return cdf;
}

struct SetShift {
  double horizontal_m = 0.0, vertical_m = 0.0, horizontal_bias_m = 0.0;
};

// The largest shifts an undetected bias on the N satellites `set` can cause (protection_levels.h, H_S and V_S);
// fixed-size, as it runs for every satellite and every pair at every epoch.
template <int N>
SetShift undetectedShift(const SatelliteBiasSensitivity& sensitivity, const std::array<int, N>& set, double lambda) {
  Eigen::Matrix<double, N, N> energy;
  Eigen::Matrix<double, 3, N> shift;
  for (int a = 0; a < N; ++a) {
    shift.col(a) = sensitivity.position_shift_enu.col(set[a]);
    for (int b = 0; b < N; ++b) energy(a, b) = sensitivity.residual_energy_per_m2(set[a], set[b]);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eigen(0.5 * (energy + energy.transpose()));
  const Eigen::Matrix<double, N, N> inverse =
      eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(kSmallestResidualEnergy).cwiseInverse().asDiagonal() *
      eigen.eigenvectors().transpose();
  const Eigen::Matrix<double, 2, N> horizontal_shift = shift.template topRows<2>();
  const Eigen::Matrix2d horizontal = horizontal_shift * inverse * horizontal_shift.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> worst(Eigen::Matrix2d(0.5 * (horizontal + horizontal.transpose())));
  const double largest = std::max(worst.eigenvalues()(1), 0.0);
  SetShift result;
  result.horizontal_m = std::sqrt(lambda * largest);
  if (largest > 0.0) {  // the bias that causes it: sqrt(lambda / largest) E^-1 G_EN^T w
    const Eigen::Matrix<double, N, 1> bias = inverse * horizontal_shift.transpose() * worst.eigenvectors().col(1);
    result.horizontal_bias_m = std::sqrt(lambda / largest) * bias.norm();
  }
  const Eigen::Matrix<double, 1, N> up = shift.row(2);
  result.vertical_m = std::sqrt(lambda * std::max((up * inverse * up.transpose())(0, 0), 0.0));
  return result;
}

// The largest shifts over every set of N satellites, into `levels` (the limiting set) and the running maxima.
template <int N>
void largestUndetectedShifts(const SatelliteBiasSensitivity& satellites, double lambda, ProtectionLevels* levels,
                             double* horizontal_shift_m, double* vertical_shift_m) {
  const int count = static_cast<int>(satellites.satellites.size());
  std::array<int, N> set{};
  const auto visit = [&]() {
    const SetShift shift = undetectedShift<N>(satellites, set, lambda);
    if (shift.horizontal_m > *horizontal_shift_m) {
      *horizontal_shift_m = shift.horizontal_m;
      levels->horizontal_limiting_satellites.clear();
      for (int index : set) levels->horizontal_limiting_satellites.push_back(satellites.satellites[index]);
      levels->horizontal_limiting_bias_m = shift.horizontal_bias_m;
    }
    *vertical_shift_m = std::max(*vertical_shift_m, shift.vertical_m);
  };
  for (set[0] = 0; set[0] < count; ++set[0]) {
    if constexpr (N == 1) {
      visit();
    } else {
      for (set[1] = set[0] + 1; set[1] < count; ++set[1]) visit();
    }
  }
}

}  // namespace

std::string satelliteSetName(const std::vector<gnss::SatelliteId>& satellites) {
  std::string name;
  for (const gnss::SatelliteId& satellite : satellites) name += (name.empty() ? "" : "+") + satellite.toString();
  return name;
}

double detectableNonCentrality(int degrees_of_freedom, double false_alarm, double missed_detection) {
  const double threshold = degrees_of_freedom == 1 ? std::pow(normalQuantile(1.0 - 0.5 * false_alarm), 2)
                                                   : -2.0 * std::log(false_alarm);
  double low = 0.0, high = 1e4;
  for (int i = 0; i < 80; ++i) {
    const double middle = 0.5 * (low + high);
    (nonCentralChiSquareCdf(degrees_of_freedom, middle, threshold) > missed_detection ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

ProtectionLevels computeProtectionLevels(const Eigen::Matrix3d& covariance, const ProtectionLevelOptions& options,
                                         const SatelliteBiasSensitivity& satellites) {
  const double risk = std::clamp(options.integrity_risk, 1e-12, 0.5);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> horizontal(covariance.topLeftCorner<2, 2>());
  const double sigma_major = std::sqrt(std::max(horizontal.eigenvalues().maxCoeff(), 0.0));
  ProtectionLevels levels;
  levels.horizontal_fault_free_m = std::sqrt(-2.0 * std::log(risk)) * sigma_major;
  levels.vertical_fault_free_m = normalQuantile(1.0 - 0.5 * risk) * std::sqrt(std::max(covariance(2, 2), 0.0));
  const int count = static_cast<int>(satellites.satellites.size());
  const int faults = std::min(std::clamp(options.simultaneous_satellite_faults, 0, 2), count);
  double horizontal_shift_m = 0.0, vertical_shift_m = 0.0;
  if (faults >= 1) {
    largestUndetectedShifts<1>(satellites, detectableNonCentrality(1, risk, risk), &levels, &horizontal_shift_m,
                               &vertical_shift_m);
  }
  if (faults >= 2) {
    largestUndetectedShifts<2>(satellites, detectableNonCentrality(2, risk, risk), &levels, &horizontal_shift_m,
                               &vertical_shift_m);
  }
  // Residuals sqrt(F) wider than the model's hide a bias sqrt(F) times larger (E / F in place of E).
  const double widening = std::sqrt(std::max(satellites.residual_variance_factor, 1.0));
  levels.horizontal_limiting_bias_m *= widening;
  levels.horizontal_m = levels.horizontal_fault_free_m + widening * horizontal_shift_m;
  levels.vertical_m = levels.vertical_fault_free_m + widening * vertical_shift_m;
  levels.alert = levels.horizontal_m > options.horizontal_alert_limit_m || levels.vertical_m > options.vertical_alert_limit_m;
  return levels;
}

}  // namespace rfgo::estimator
