#include "rfgo/eval/error_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfgo::eval {
namespace {

// The reference velocity at point `index` [m/s, ENU at the point]: its own, or the central difference of its
// neighbours' positions.
std::optional<Eigen::Vector3d> referenceVelocity(const std::vector<TrajectoryPoint>& points, std::size_t index,
                                                 const Eigen::Matrix3d& ecef_to_enu, double max_interval_s) {
  if (points[index].velocity_enu_m_per_s) return points[index].velocity_enu_m_per_s;
  if (index == 0 || index + 1 >= points.size()) return std::nullopt;
  const TrajectoryPoint& before = points[index - 1];
  const TrajectoryPoint& after = points[index + 1];
  const double before_s = points[index].time - before.time, after_s = after.time - points[index].time;
  if (!(before_s > 0.0 && after_s > 0.0) || before_s > max_interval_s || after_s > max_interval_s) return std::nullopt;
  return Eigen::Vector3d(ecef_to_enu * (after.position_ecef_m - before.position_ecef_m) / (before_s + after_s));
}

// The estimate's ENU position covariance from its standard deviations and east-north covariance.
std::optional<Eigen::Matrix3d> positionCovariance(const TrajectoryPoint& point) {
  if (!point.position_std_enu_m) return std::nullopt;
  const Eigen::Vector3d& sigma = *point.position_std_enu_m;
  if (!(sigma.array() > 0.0).all()) return std::nullopt;
  Eigen::Matrix3d covariance = sigma.cwiseAbs2().asDiagonal();
  if (point.position_covariance_east_north_m2) {
    covariance(0, 1) = covariance(1, 0) = *point.position_covariance_east_north_m2;
  }
  return covariance;
}

}  // namespace

MatchResult matchToReference(const Trajectory& estimate, const Trajectory& reference, const MatchOptions& options) {
  MatchResult result;
  const std::vector<TrajectoryPoint>& points = estimate.points;
  for (std::size_t index = 0; index < reference.points.size(); ++index) {
    const TrajectoryPoint& truth = reference.points[index];
    if (options.start_time && truth.time < *options.start_time) continue;
    if (options.end_time && truth.time > *options.end_time) continue;
    if (options.reference_step_s > 0.0) {
      const double cycles = (static_cast<double>(truth.time.wholeSeconds() % 604800) + truth.time.fractionSeconds()) /
                            options.reference_step_s;
      if (std::abs(cycles - std::round(cycles)) * options.reference_step_s > options.time_tolerance_s) continue;
    }
    ++result.reference_epoch_count;
    // First estimate not before the reference time; the nearest is it or the one before.
    const auto after = std::lower_bound(points.begin(), points.end(), truth.time,
                                        [](const TrajectoryPoint& point, const gnss::GnssTime& time) { return point.time < time; });
    const TrajectoryPoint* nearest = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (auto candidate = after == points.begin() ? after : after - 1;
         candidate != points.end() && candidate <= after; ++candidate) {
      const double difference = std::abs(candidate->time - truth.time);
      if (difference < best) {
        best = difference;
        nearest = &*candidate;
      }
    }
    if (nearest == nullptr || best > options.time_tolerance_s) continue;
    MatchedEpoch epoch;
    epoch.time = truth.time;
    epoch.time_difference_s = nearest->time - truth.time;
    epoch.reference_ecef_m = truth.position_ecef_m;
    epoch.estimate_ecef_m = nearest->position_ecef_m;
    const geodesy::Geodetic at = geodesy::ecefToGeodetic(truth.position_ecef_m);
    const Eigen::Matrix3d ecef_to_enu = geodesy::ecefToEnuRotation(at.latitude_rad, at.longitude_rad);
    epoch.error_enu_m = ecef_to_enu * (nearest->position_ecef_m - truth.position_ecef_m);
    epoch.position_covariance_enu_m2 = positionCovariance(*nearest);
    epoch.horizontal_protection_level_m = nearest->horizontal_protection_level_m;
    epoch.vertical_protection_level_m = nearest->vertical_protection_level_m;
    if (nearest->velocity_enu_m_per_s) {
      const std::optional<Eigen::Vector3d> velocity =
          referenceVelocity(reference.points, index, ecef_to_enu, options.max_velocity_difference_interval_s);
      if (velocity) epoch.velocity_error_enu_m_per_s = *nearest->velocity_enu_m_per_s - *velocity;
    }
    result.epochs.push_back(epoch);
  }
  if (options.remove_mean_offset && !result.epochs.empty()) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const MatchedEpoch& epoch : result.epochs) mean += epoch.error_enu_m;
    mean /= static_cast<double>(result.epochs.size());
    result.removed_offset_enu_m = mean;
    for (MatchedEpoch& epoch : result.epochs) epoch.error_enu_m -= mean;
  }
  for (MatchedEpoch& epoch : result.epochs) {
    epoch.horizontal_error_m = epoch.error_enu_m.head<2>().norm();
    epoch.spatial_error_m = epoch.error_enu_m.norm();
    if (epoch.position_covariance_enu_m2) {
      const Eigen::Matrix3d& covariance = *epoch.position_covariance_enu_m2;
      const Eigen::Vector2d horizontal = epoch.error_enu_m.head<2>();
      const Eigen::Matrix2d horizontal_covariance = covariance.topLeftCorner<2, 2>();
      if (horizontal_covariance.determinant() > 0.0) {
        epoch.nees_2d = horizontal.dot(horizontal_covariance.ldlt().solve(horizontal));
        epoch.nees_3d = epoch.error_enu_m.dot(covariance.ldlt().solve(epoch.error_enu_m));
      }
    }
  }
  return result;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double position = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, values.size() - 1);
  return values[lower] + (position - static_cast<double>(lower)) * (values[upper] - values[lower]);
}

ErrorStatistics describeErrors(std::vector<double> errors_m) {
  ErrorStatistics statistics;
  statistics.count = errors_m.size();
  if (errors_m.empty()) return statistics;
  double sum = 0.0, sum_squared = 0.0;
  for (const double error : errors_m) {
    sum += error;
    sum_squared += error * error;
    statistics.max_m = std::max(statistics.max_m, error);
  }
  const double count = static_cast<double>(errors_m.size());
  statistics.mean_m = sum / count;
  statistics.rmse_m = std::sqrt(sum_squared / count);
  double spread = 0.0;
  for (const double error : errors_m) spread += (error - statistics.mean_m) * (error - statistics.mean_m);
  statistics.standard_deviation_m = std::sqrt(spread / count);
  statistics.median_m = percentile(errors_m, 50.0);
  statistics.percentile95_m = percentile(std::move(errors_m), 95.0);
  return statistics;
}

ConsistencyStatistics describeConsistency(const MatchResult& match) {
  ConsistencyStatistics statistics;
  std::vector<double> nees_2d, hpl, vpl;
  double sum_3d = 0.0;
  std::size_t inside = 0;
  for (const MatchedEpoch& epoch : match.epochs) {
    if (epoch.nees_2d && epoch.nees_3d) {
      nees_2d.push_back(*epoch.nees_2d);
      sum_3d += *epoch.nees_3d;
      inside += *epoch.nees_2d <= 5.991464547 ? 1 : 0;  // chi-square(2) at 0.95
    }
    if (epoch.horizontal_protection_level_m && epoch.vertical_protection_level_m) {
      hpl.push_back(*epoch.horizontal_protection_level_m);
      vpl.push_back(*epoch.vertical_protection_level_m);
      statistics.misleading_horizontal += epoch.horizontal_error_m > *epoch.horizontal_protection_level_m ? 1 : 0;
      statistics.misleading_vertical += std::abs(epoch.error_enu_m.z()) > *epoch.vertical_protection_level_m ? 1 : 0;
    }
  }
  statistics.count = nees_2d.size();
  if (!nees_2d.empty()) {
    double sum_2d = 0.0;
    for (const double value : nees_2d) sum_2d += value;
    statistics.nees_2d_mean = sum_2d / static_cast<double>(nees_2d.size());
    statistics.nees_3d_mean = sum_3d / static_cast<double>(nees_2d.size());
    statistics.nees_2d_median = percentile(nees_2d, 50.0);
    statistics.inside_95_percent_2d = 100.0 * static_cast<double>(inside) / static_cast<double>(nees_2d.size());
  }
  statistics.protection_level_count = hpl.size();
  if (!hpl.empty()) {
    statistics.hpl_median_m = percentile(hpl, 50.0);
    statistics.vpl_median_m = percentile(vpl, 50.0);
  }
  return statistics;
}

MethodMetrics computeMetrics(const std::string& method, const MatchResult& match) {
  MethodMetrics metrics;
  metrics.method = method;
  metrics.reference_epochs = match.reference_epoch_count;
  metrics.matched_epochs = match.epochs.size();
  metrics.availability_percent =
      match.reference_epoch_count > 0 ? 100.0 * static_cast<double>(match.epochs.size()) / match.reference_epoch_count : 0.0;
  metrics.removed_offset_enu_m = match.removed_offset_enu_m;
  std::vector<double> horizontal, spatial, velocity;
  Eigen::Vector3d sum_squared = Eigen::Vector3d::Zero(), sum = Eigen::Vector3d::Zero();
  for (const MatchedEpoch& epoch : match.epochs) {
    horizontal.push_back(epoch.horizontal_error_m);
    spatial.push_back(epoch.spatial_error_m);
    if (epoch.velocity_error_enu_m_per_s) velocity.push_back(epoch.velocity_error_enu_m_per_s->norm());
    sum += epoch.error_enu_m;
    sum_squared += epoch.error_enu_m.cwiseAbs2();
  }
  metrics.horizontal = describeErrors(std::move(horizontal));
  metrics.spatial = describeErrors(std::move(spatial));
  metrics.velocity = describeErrors(std::move(velocity));
  metrics.consistency = describeConsistency(match);
  if (!match.epochs.empty()) {
    const double count = static_cast<double>(match.epochs.size());
    metrics.rmse_enu_m = (sum_squared / count).cwiseSqrt();
    metrics.mean_enu_m = sum / count;
  }
  return metrics;
}

}  // namespace rfgo::eval
