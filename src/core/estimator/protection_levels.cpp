#include "rfgo/estimator/protection_levels.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace rfgo::estimator {
namespace {

// Phi^-1(p) for p in (0.5, 1): bisection on erfc (ample for a per-epoch call).
double normalQuantile(double p) {
  double low = 0.0, high = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double middle = 0.5 * (low + high);
    (0.5 * std::erfc(-middle / std::sqrt(2.0)) < p ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

}  // namespace

ProtectionLevels computeProtectionLevels(const Eigen::Matrix3d& covariance, const ProtectionLevelOptions& options) {
  const double risk = std::clamp(options.integrity_risk, 1e-12, 0.5);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> horizontal(covariance.topLeftCorner<2, 2>());
  const double sigma_major = std::sqrt(std::max(horizontal.eigenvalues().maxCoeff(), 0.0));
  ProtectionLevels levels;
  levels.horizontal_m = std::sqrt(-2.0 * std::log(risk)) * sigma_major;
  levels.vertical_m = normalQuantile(1.0 - 0.5 * risk) * std::sqrt(std::max(covariance(2, 2), 0.0));
  levels.alert = levels.horizontal_m > options.horizontal_alert_limit_m || levels.vertical_m > options.vertical_alert_limit_m;
  return levels;
}

}  // namespace rfgo::estimator
