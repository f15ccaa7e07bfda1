#include "rfgo/estimator/position_fix.h"

#include <Eigen/Cholesky>

#include <cmath>

#include "rfgo/common/geodesy.h"

namespace rfgo::estimator {
namespace {

void addIssue(InputReport* report, const std::string& source, const std::string& field, const std::string& what) {
  if (report) report->add({source, 0, field, what});
}

bool checkPosition(const PositionFixReading& reading, const std::string& source, InputReport* report) {
  bool ok = true;
  const auto check = [&](double value, const char* field, double bound) {
    if (std::isfinite(value) && std::abs(value) <= bound) return;
    addIssue(report, source, field, std::isfinite(value) ? "out of range: " + std::to_string(value) : "not finite");
    ok = false;
  };
  check(reading.latitude_deg, "latitude", 90.0);
  check(reading.longitude_deg, "longitude", 360.0);
  check(reading.altitude_m, "altitude", 1.0e5);
  return ok;
}

bool checkCovariance(const Eigen::Matrix3d& covariance, const std::string& source, InputReport* report) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double value = covariance(i, j);
      const std::string field = "position_covariance[" + std::to_string(3 * i + j) + "]";
      if (!std::isfinite(value)) {
        addIssue(report, source, field, "not finite");
        return false;
      }
      if (i == j && !(value > 0.0)) {
        addIssue(report, source, field, "variance not positive: " + std::to_string(value) + " m^2");
        return false;
      }
    }
  }
  if (Eigen::LLT<Eigen::Matrix3d>(covariance).info() != Eigen::Success) {
    addIssue(report, source, "position_covariance", "not positive definite");
    return false;
  }
  return true;
}

}  // namespace

bool makePositionFix(const PositionFixReading& reading, const PositionFixOptions& options, const std::string& source,
                     PositionFix* fix, InputReport* report) {
  if (!reading.has_fix) {
    addIssue(report, source, "status", "receiver reports no fix");
    return false;
  }
  if (!checkPosition(reading, source, report)) return false;
  Eigen::Matrix3d covariance;
  if (reading.covariance_known) {
    covariance = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(reading.covariance_enu_m2.data());
    if (!checkCovariance(covariance, source, report)) return false;
    covariance = 0.5 * (covariance + covariance.transpose()).eval();
  } else {
    const double horizontal = options.default_horizontal_std_m * options.default_horizontal_std_m;
    covariance = Eigen::Vector3d(horizontal, horizontal, options.default_vertical_std_m * options.default_vertical_std_m)
                     .asDiagonal();
  }
  const double floor = options.position_sigma_floor_m * options.position_sigma_floor_m;
  for (int i = 0; i < 3; ++i) covariance(i, i) = std::max(covariance(i, i), floor);
  fix->time = reading.time;
  fix->position_ecef_m = geodesy::geodeticToEcef(
      {geodesy::degToRad(reading.latitude_deg), geodesy::degToRad(reading.longitude_deg), reading.altitude_m});
  fix->covariance_enu_m2 = covariance;
  fix->covariance_from_default = !reading.covariance_known;
  return true;
}

}  // namespace rfgo::estimator
