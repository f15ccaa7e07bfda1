#include "rfgo/estimator/time_offset_acquisition.h"

#include "rfgo/estimator/steady_sensor_vertical.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

namespace rfgo::estimator {

const char* timeOffsetSearchVerdictName(TimeOffsetSearchVerdict verdict) {
  switch (verdict) {
    case TimeOffsetSearchVerdict::kFound: return "found";
    case TimeOffsetSearchVerdict::kUncertain: return "not yet sharp";
    case TimeOffsetSearchVerdict::kNoMotion: return "no motion";
    case TimeOffsetSearchVerdict::kFlat: return "flat correlation";
    case TimeOffsetSearchVerdict::kAmbiguous: return "ambiguous correlation";
    case TimeOffsetSearchVerdict::kOutOfRange: return "minimum beyond the search range";
    case TimeOffsetSearchVerdict::kInconsistent: return "the gyro and the accelerometer disagree";
  }
  return "?";
}

namespace {

/// One GNSS interval as the search compares it.
struct IntervalTerm {
  GnssMotionInterval interval;
  Eigen::Vector3d sensor_up;
  bool moving = false;
  bool steady_vertical = false;  ///< the vertical is from steady intervals: the acceleration term holds
  double course_rate_rad_per_s = 0.0, course_rate_std = 0.0;
  double acceleration_m_per_s2 = 0.0, acceleration_std = 0.0;
  /// Rate of the lateral acceleration (speed times course rate) from the neighbouring intervals, the regressor
  /// of the side slip's share of the course rate [m/s^3]; 0 where a neighbour is missing.
  double lateral_jerk_m_per_s3 = 0.0;
};

/// A vehicle's side slip grows with its lateral acceleration (slip angle = k a_lat), so its GNSS course turns
/// by k d(a_lat)/dt more than its heading: at a steady speed v a shift of the yaw rate by k v, which would bias
/// the course-rate term by k v (0.035 s at 8 m/s and 0.25 deg per m/s^2). The regressor of k per interval.
void addLateralJerk(std::vector<IntervalTerm>* terms, double interval_s) {
  std::vector<double> lateral(terms->size(), 0.0);
  for (std::size_t i = 0; i < terms->size(); ++i) {
    const GnssMotionInterval& interval = (*terms)[i].interval;
    const double speed = 0.5 * (interval.start_velocity_enu_m_per_s.head<2>().norm() + interval.end_velocity_enu_m_per_s.head<2>().norm());
    lateral[i] = speed * (*terms)[i].course_rate_rad_per_s;
  }
  for (std::size_t i = 1; i + 1 < terms->size(); ++i) {
    IntervalTerm& term = (*terms)[i];
    const IntervalTerm& before = (*terms)[i - 1];
    const IntervalTerm& after = (*terms)[i + 1];
    const double span_s = 0.5 * (after.interval.start_s + after.interval.end_s - before.interval.start_s - before.interval.end_s);
    if (!term.moving || !before.moving || !after.moving || span_s <= 0.0 || span_s > 3.0 * interval_s) continue;
    term.lateral_jerk_m_per_s3 = (lateral[i + 1] - lateral[i - 1]) / span_s;
  }
}

std::vector<IntervalTerm> intervalTerms(const CalibrationRecord& record, const TimeOffsetAcquisitionOptions& options) {
  std::vector<IntervalTerm> terms;
  const std::vector<GnssMotionInterval> intervals = record.intervals(options.interval_s);
  const SteadySensorVertical vertical(record, intervals, options.steady_acceleration_m_per_s2, options.search_range_s, 0.0);
  for (const GnssMotionInterval& interval : intervals) {
    IntervalTerm term;
    term.interval = interval;
    const double centre_s = 0.5 * (interval.start_s + interval.end_s);
    int steady_intervals = 0;
    if (!vertical.up(centre_s - options.gravity_half_window_s, centre_s + options.gravity_half_window_s, &term.sensor_up,
                     &steady_intervals)) {
      continue;
    }
    term.steady_vertical = steady_intervals > 0;
    const double velocity_difference_std = std::sqrt(2.0) * interval.velocity_std_m_per_s / interval.duration_s();
    term.acceleration_m_per_s2 = interval.horizontalAcceleration().norm();
    term.acceleration_std = std::hypot(velocity_difference_std, options.acceleration_std_floor_m_per_s2);
    const double speed = interval.minimumHorizontalSpeed();
    term.moving = speed > options.minimum_speed_m_per_s;
    if (term.moving) {
      term.course_rate_rad_per_s = interval.courseRate();
      term.course_rate_std = std::hypot(velocity_difference_std / speed, options.course_rate_std_floor_rad_per_s);
    }
    terms.push_back(term);
  }
  addLateralJerk(&terms, options.interval_s);
  return terms;
}

/// Which residuals a search uses.
enum class Terms { kBoth, kAcceleration, kCourseRate };

/// J(correction) and the number of its terms; `signal_only`: the cost of a zero IMU signal (no slip either).
/// The slip gradient k (addLateralJerk) is profiled out of the course-rate residuals c - w - k j with its prior
/// N(0, slip_std^2): their sum of squares less S_jc^2 / (S_jj + 1 / slip_std^2).
double cost(const CalibrationRecord& record, const std::vector<IntervalTerm>& terms, double correction_s,
            bool signal_only, double slip_std, Terms which, int* count) {
  double total = 0.0, s_jc = 0.0, s_jj = 0.0;
  *count = 0;
  for (const IntervalTerm& term : terms) {
    Eigen::Vector3d rate = Eigen::Vector3d::Zero(), force = Eigen::Vector3d::Zero();
    if (!signal_only &&
        !record.imuMeans(term.interval.start_s - correction_s, term.interval.end_s - correction_s, &rate, &force)) {
      continue;
    }
    if (term.steady_vertical && which != Terms::kCourseRate) {
      const double horizontal_force = signal_only ? 0.0 : (force - force.dot(term.sensor_up) * term.sensor_up).norm();
      const double acceleration_residual = (term.acceleration_m_per_s2 - horizontal_force) / term.acceleration_std;
      total += acceleration_residual * acceleration_residual;
      ++*count;
    }
    if (!term.moving || which == Terms::kAcceleration) continue;
    const double yaw_rate = signal_only ? 0.0 : rate.dot(term.sensor_up);
    const double course_residual = (term.course_rate_rad_per_s - yaw_rate) / term.course_rate_std;
    const double regressor = term.lateral_jerk_m_per_s3 / term.course_rate_std;
    total += course_residual * course_residual;
    s_jc += regressor * course_residual;
    s_jj += regressor * regressor;
    ++*count;
  }
  if (!signal_only && slip_std > 0.0) total -= s_jc * s_jc / (s_jj + 1.0 / (slip_std * slip_std));
  return total;
}

/// The best other local minimum of `costs` further than `separation` grid points from `best`.
double bestOtherMinimum(const std::vector<double>& costs, std::size_t best, std::size_t separation) {
  double other = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i + 1 < costs.size(); ++i) {
    const std::size_t distance = i > best ? i - best : best - i;
    if (distance <= separation) continue;
    if (costs[i] <= costs[i - 1] && costs[i] <= costs[i + 1]) other = std::min(other, costs[i]);
  }
  return other;
}

/// Grid points each side of 0: two beyond the range, so that a minimum at its end is refined by a parabola like
/// any other.
int gridSteps(const TimeOffsetAcquisitionOptions& options) {
  return static_cast<int>(std::round(options.search_range_s / options.search_step_s)) + 2;
}

/// The search with the residuals of `which` (searchTimeOffset() without the agreement of the two terms).
/// `rise_sigmas`, if given: on the grid (from -range - 2 steps), how many sigma each correction's cost lies
/// above the minimum, sqrt((J - J_min) / chi-square scale).
TimeOffsetSearchResult searchTerms(const CalibrationRecord& record, const std::vector<IntervalTerm>& terms,
                                   const TimeOffsetAcquisitionOptions& options, Terms which,
                                   std::vector<double>* rise_sigmas = nullptr) {
  TimeOffsetSearchResult result;
  result.moving_intervals = static_cast<int>(std::count_if(terms.begin(), terms.end(), [](const IntervalTerm& t) { return t.moving; }));
  if (result.moving_intervals < options.minimum_moving_intervals) return result;
  const int steps = gridSteps(options);
  std::vector<double> costs;
  std::vector<int> counts;
  for (int k = -steps; k <= steps; ++k) {
    int count = 0;
    costs.push_back(cost(record, terms, k * options.search_step_s, false, options.side_slip_gradient_std_rad_per_m_per_s2, which, &count));
    counts.push_back(count);
  }
  // Candidates with fewer terms (the IMU does not cover every interval) are compared on their mean cost.
  const int full = *std::max_element(counts.begin(), counts.end());
  for (std::size_t i = 0; i < costs.size(); ++i) costs[i] = counts[i] > 0 ? costs[i] * full / counts[i] : 1e300;
  const std::size_t best = std::min_element(costs.begin(), costs.end()) - costs.begin();
  const std::size_t edge = std::clamp<std::size_t>(best, 1, costs.size() - 2);
  const double left = costs[edge - 1], centre = costs[edge], right = costs[edge + 1];
  const double curvature = (left - 2.0 * centre + right) / (options.search_step_s * options.search_step_s);
  const double shift_steps = curvature > 0.0 ? 0.5 * (left - right) / (left - 2.0 * centre + right) : 0.0;
  result.correction_s = (static_cast<double>(edge) - steps + std::clamp(shift_steps, -1.0, 1.0)) * options.search_step_s;
  const double second_difference = left - 2.0 * centre + right;
  const double minimum_cost = second_difference > 0.0 ? centre - (left - right) * (left - right) / (8.0 * second_difference) : centre;
  result.residuals = full;
  int signal_count = 0;
  const double signal_cost = cost(record, terms, 0.0, true, 0.0, which, &signal_count);
  result.explained_fraction = signal_cost > 0.0 ? 1.0 - std::max(minimum_cost, 0.0) / signal_cost : 0.0;
  const auto separation = static_cast<std::size_t>(std::ceil(options.ambiguity_separation_s / options.search_step_s));
  const double reduced_chi_square = std::max(1.0, minimum_cost / std::max(1, full - 1));
  const double spacing = (terms.back().interval.start_s - terms.front().interval.start_s) / std::max<std::size_t>(1, terms.size() - 1);
  const double overlap = std::max(1.0, options.interval_s / std::max(spacing, 1e-3));
  const double other = bestOtherMinimum(costs, best, separation);
  result.ambiguity_sigmas = std::isfinite(other) ? std::sqrt(std::max(0.0, other - minimum_cost) / (reduced_chi_square * overlap))
                                                 : std::numeric_limits<double>::infinity();
  result.std_s = curvature > 0.0 ? std::sqrt(2.0 / curvature * reduced_chi_square * overlap) : 1e300;
  if (rise_sigmas) {
    rise_sigmas->clear();
    for (const double c : costs) rise_sigmas->push_back(std::sqrt(std::max(0.0, c - minimum_cost) / (reduced_chi_square * overlap)));
  }
  if (result.explained_fraction < options.minimum_explained_fraction) {
    result.verdict = TimeOffsetSearchVerdict::kFlat;
  } else if (result.ambiguity_sigmas < options.ambiguity_sigmas) {
    result.verdict = TimeOffsetSearchVerdict::kAmbiguous;
  } else if (best == 0 || best + 1 == costs.size() ||
             std::abs(result.correction_s) > options.search_range_s + options.search_step_s) {
    result.verdict = TimeOffsetSearchVerdict::kOutOfRange;
  } else if (result.std_s > options.acquisition_std_s) {
    result.verdict = TimeOffsetSearchVerdict::kUncertain;
  } else {
    result.verdict = TimeOffsetSearchVerdict::kFound;
  }
  return result;
}

/// A term alone: its correction and sigma when it has a minimum of its own (else NaN), and how many sigma its
/// cost at `correction_s` lies above its minimum (0 when the term has no data to say).
struct TermCheck {
  double correction_s = std::numeric_limits<double>::quiet_NaN(), std_s = std::numeric_limits<double>::quiet_NaN();
  double rejection_sigmas = 0.0;
};
TermCheck checkTerm(const CalibrationRecord& record, const std::vector<IntervalTerm>& terms,
                    const TimeOffsetAcquisitionOptions& options, Terms which, double correction_s) {
  std::vector<double> rise;
  const TimeOffsetSearchResult alone = searchTerms(record, terms, options, which, &rise);
  TermCheck check;
  if (alone.verdict == TimeOffsetSearchVerdict::kFound || alone.verdict == TimeOffsetSearchVerdict::kUncertain) {
    check.correction_s = alone.correction_s;
    check.std_s = alone.std_s;
  }
  if (rise.size() < 2) return check;
  const double position =
      std::clamp(correction_s / options.search_step_s + gridSteps(options), 0.0, static_cast<double>(rise.size() - 1));
  const std::size_t below = std::min(static_cast<std::size_t>(position), rise.size() - 2);
  const double fraction = position - static_cast<double>(below);
  check.rejection_sigmas = (1.0 - fraction) * rise[below] + fraction * rise[below + 1];
  return check;
}

}  // namespace

TimeOffsetSearchResult searchTimeOffset(const CalibrationRecord& record, const TimeOffsetAcquisitionOptions& options) {
  const std::vector<IntervalTerm> terms = intervalTerms(record, options);
  TimeOffsetSearchResult result = searchTerms(record, terms, options, Terms::kBoth);
  if (result.verdict != TimeOffsetSearchVerdict::kFound && result.verdict != TimeOffsetSearchVerdict::kUncertain) return result;
  if (options.term_agreement_sigmas <= 0.0) return result;  // not checked: no search of each term alone
  // The course rate checks the gyro, the acceleration the accelerometer: one offset must fit both. A term
  // rejects the combined correction when its own cost there lies more than term_agreement_sigmas above its
  // minimum (it need not have a sharp minimum of its own to say so).
  const TermCheck acceleration = checkTerm(record, terms, options, Terms::kAcceleration, result.correction_s);
  const TermCheck course_rate = checkTerm(record, terms, options, Terms::kCourseRate, result.correction_s);
  result.acceleration_correction_s = acceleration.correction_s;
  result.acceleration_std_s = acceleration.std_s;
  result.course_rate_correction_s = course_rate.correction_s;
  result.course_rate_std_s = course_rate.std_s;
  if (std::max(acceleration.rejection_sigmas, course_rate.rejection_sigmas) > options.term_agreement_sigmas) {
    result.verdict = TimeOffsetSearchVerdict::kInconsistent;
  }
  return result;
}

}  // namespace rfgo::estimator
