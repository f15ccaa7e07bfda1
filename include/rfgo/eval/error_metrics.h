#pragma once
/// @file error_metrics.h
/// Matching an estimated trajectory to a reference by time, and the error statistics rfgo_eval reports
/// per method (as in the paper's Tables I-II): availability; 2D and 3D RMSE, mean, max, SD, median and
/// 95th percentile; per-axis ENU RMSE.
///
/// Errors are estimate - reference, in the local-level ENU frame at the reference point.
/// Velocity errors (when the estimate has a velocity): against the reference's velocity, or, for a reference
/// of positions only (SPAN CSV), the central difference of its neighbouring positions (both within
/// max_velocity_difference_interval_s; the error of the difference is a third of the jerk times dt^2 / 2).
/// SD is the population standard deviation of the error magnitudes; the median and the 95th percentile
/// interpolate linearly between order statistics (the "linear" rule of numpy.percentile).

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "rfgo/eval/trajectory.h"

namespace rfgo::eval {

struct MatchOptions {
  double time_tolerance_s = 0.05;           ///< an estimate matches a reference epoch within this time
  std::optional<gnss::GnssTime> start_time;  ///< evaluation window (reference epochs inside it count)
  std::optional<gnss::GnssTime> end_time;
  /// > 0: only reference epochs on this time grid (GPST multiples of the step, within the tolerance) count,
  /// e.g. 1 s to score 1 Hz solutions against a 10 Hz reference.
  double reference_step_s = 0.0;
  bool remove_mean_offset = false;          ///< subtract the mean ENU error (for references with a known datum offset)
  /// Reference velocities from differenced positions only across neighbours this close [s].
  double max_velocity_difference_interval_s = 1.5;
};

struct MatchedEpoch {
  gnss::GnssTime time;                      ///< reference epoch
  double time_difference_s = 0.0;           ///< estimate time - reference time
  Eigen::Vector3d reference_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d estimate_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d error_enu_m = Eigen::Vector3d::Zero();
  double horizontal_error_m = 0.0;          ///< |error east, north|
  double spatial_error_m = 0.0;             ///< |error|
  /// Estimate velocity - reference velocity in ENU [m/s], when both are known.
  std::optional<Eigen::Vector3d> velocity_error_enu_m_per_s;
  /// The estimate's position covariance in ENU [m^2] (std_*; the east-north term when given), when it has one.
  std::optional<Eigen::Matrix3d> position_covariance_enu_m2;
  /// Normalized estimation error squared e^T P^-1 e of the horizontal (2 dof) and the 3D (3 dof) error.
  std::optional<double> nees_2d, nees_3d;
  std::optional<double> horizontal_protection_level_m, vertical_protection_level_m;  ///< the estimate's
};

struct MatchResult {
  std::size_t reference_epoch_count = 0;    ///< reference epochs in the window (the availability denominator)
  std::vector<MatchedEpoch> epochs;
  Eigen::Vector3d removed_offset_enu_m = Eigen::Vector3d::Zero();
};

/// Matches each reference epoch to the nearest estimate within the tolerance.
MatchResult matchToReference(const Trajectory& estimate, const Trajectory& reference, const MatchOptions& options);

struct ErrorStatistics {
  std::size_t count = 0;
  double rmse_m = 0.0, mean_m = 0.0, max_m = 0.0, standard_deviation_m = 0.0, median_m = 0.0, percentile95_m = 0.0;
};

/// Statistics of non-negative error magnitudes (all zero for an empty list).
ErrorStatistics describeErrors(std::vector<double> errors_m);
/// The p-th percentile (0..100) with linear interpolation; NaN for an empty list.
double percentile(std::vector<double> values, double p);

/// How well the reported covariance and protection levels describe the errors.
struct ConsistencyStatistics {
  std::size_t count = 0;                ///< epochs with a covariance
  double nees_2d_mean = 0.0, nees_2d_median = 0.0, nees_3d_mean = 0.0;
  /// Share of the epochs inside the reported 95 % ellipse (2D NEES <= 5.991, the chi-square(2) 95 % point) [%].
  double inside_95_percent_2d = 0.0;
  std::size_t protection_level_count = 0;  ///< epochs with protection levels
  double hpl_median_m = 0.0, vpl_median_m = 0.0;
  /// Misleading information: epochs whose horizontal (vertical) error exceeds the protection level.
  std::size_t misleading_horizontal = 0, misleading_vertical = 0;
};
/// The NEES of each epoch (and its protection levels) into the statistics.
ConsistencyStatistics describeConsistency(const MatchResult& match);

struct MethodMetrics {
  std::string method;
  std::size_t reference_epochs = 0;
  std::size_t matched_epochs = 0;
  double availability_percent = 0.0;   ///< matched / reference epochs in the window
  ErrorStatistics horizontal;          ///< 2D
  ErrorStatistics spatial;             ///< 3D
  ErrorStatistics velocity;            ///< 3D velocity error magnitudes [m/s] (count 0 without velocities)
  ConsistencyStatistics consistency;   ///< NEES and protection levels (count 0 without covariances)
  Eigen::Vector3d rmse_enu_m = Eigen::Vector3d::Zero();  ///< per axis
  Eigen::Vector3d mean_enu_m = Eigen::Vector3d::Zero();  ///< per axis (bias)
  Eigen::Vector3d removed_offset_enu_m = Eigen::Vector3d::Zero();
};



MethodMetrics computeMetrics(const std::string& method, const MatchResult& match);

}  // namespace rfgo::eval
