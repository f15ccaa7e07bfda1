#include "rfgo/sim/route.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rfgo::sim {
namespace {

constexpr double kGridStepM = 0.25;

/// One node of the arc-length grid.
struct Node {
  double distance_m = 0.0;
  double curvature_per_m = 0.0;   ///< positive = turning left
  double grade = 0.0;
  double speed_limit_m_per_s = 0.0;
  double stop_duration_s = -1.0;  ///< >= 0: the vehicle stops here for this long
  int segment_index = 0;
  double heading_rad = 0.0, east_m = 0.0, north_m = 0.0, up_m = 0.0;
  double speed_m_per_s = 0.0, time_s = 0.0;  ///< time of arrival (a stop's dwell follows it)
};

void validate(const RouteOptions& options) {
  if (options.segments.empty()) throw std::invalid_argument("planRoute: the route has no segments");
  for (const RouteSegment& segment : options.segments) {
    if (segment.type == RouteSegment::Type::kStop) {
      if (!(segment.stop_duration_s >= 0.0)) throw std::invalid_argument("planRoute: stop duration must be >= 0");
      continue;
    }
    if (!(segment.speed_m_per_s > 0.0)) throw std::invalid_argument("planRoute: segment speed must be positive");
    if (segment.type == RouteSegment::Type::kStraight && !(segment.length_m > 0.0)) {
      throw std::invalid_argument("planRoute: straight length must be positive");
    }
    if (segment.type == RouteSegment::Type::kTurn && !(segment.radius_m > 0.0)) {
      throw std::invalid_argument("planRoute: turn radius must be positive");
    }
  }
  if (!(options.max_acceleration_m_per_s2 > 0.0) || !(options.max_deceleration_m_per_s2 > 0.0) ||
      !(options.max_lateral_acceleration_m_per_s2 > 0.0) || !(options.sample_interval_s > 0.0)) {
    throw std::invalid_argument("planRoute: limits and sample interval must be positive");
  }
}

/// Lays the segments out on the arc-length grid (curvature, grade, speed limit, stops).
std::vector<Node> layOut(const RouteOptions& options) {
  std::vector<Node> nodes(1);
  nodes.front().stop_duration_s = 0.0;  // start at rest
  double distance = 0.0;
  for (std::size_t index = 0; index < options.segments.size(); ++index) {
    const RouteSegment& segment = options.segments[index];
    if (segment.type == RouteSegment::Type::kStop) {
      nodes.back().stop_duration_s = std::max(0.0, nodes.back().stop_duration_s) + segment.stop_duration_s;
      continue;
    }
    double length = segment.length_m;
    double transition = 0.0, peak_curvature = 0.0, speed_limit = segment.speed_m_per_s;
    if (segment.type == RouteSegment::Type::kTurn) {
      const double arc = std::abs(segment.turn_angle_rad) * segment.radius_m;
      transition = std::min(options.transition_length_m, arc);
      length = arc + transition;  // clothoid in + arc (arc - transition) + clothoid out
      peak_curvature = (segment.turn_angle_rad >= 0.0 ? 1.0 : -1.0) / segment.radius_m;
      speed_limit = std::min(speed_limit, std::sqrt(options.max_lateral_acceleration_m_per_s2 * segment.radius_m));
    }
    const int steps = std::max(1, static_cast<int>(std::ceil(length / kGridStepM)));
    const double step = length / steps;
    for (int k = 1; k <= steps; ++k) {
      Node node;
      const double along = k * step;
      node.distance_m = distance + along;
      node.segment_index = static_cast<int>(index);
      node.speed_limit_m_per_s = speed_limit;
      node.grade = segment.type == RouteSegment::Type::kStraight ? segment.grade : 0.0;
      if (segment.type == RouteSegment::Type::kTurn) {
        const double mid = along - 0.5 * step;  // curvature of the cell ending at this node
        double ramp = 1.0;
        if (transition > 0.0) ramp = std::min({1.0, mid / transition, (length - mid) / transition});
        node.curvature_per_m = peak_curvature * std::max(0.0, ramp);
      }
      nodes.push_back(node);
    }
    distance += length;
  }
  nodes.back().stop_duration_s = std::max(1.0, nodes.back().stop_duration_s);  // end at rest, at least 1 s
  // Blend the grade over the transition length (a moving average), so the slope changes linearly.
  const int half_window = std::max(0, static_cast<int>(0.5 * options.transition_length_m / kGridStepM));
  std::vector<double> blended(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    double sum = 0.0;
    int count = 0;
    for (int j = -half_window; j <= half_window; ++j) {
      const long index = static_cast<long>(i) + j;
      if (index < 0 || index >= static_cast<long>(nodes.size())) continue;
      sum += nodes[static_cast<std::size_t>(index)].grade;
      ++count;
    }
    blended[i] = sum / count;
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i].grade = blended[i];
  return nodes;
}

void integrateGeometry(const RouteOptions& options, std::vector<Node>* nodes) {
  Node& first = nodes->front();
  first.heading_rad = options.initial_heading_rad;
  first.up_m = options.antenna_height_m;
  for (std::size_t i = 1; i < nodes->size(); ++i) {
    const Node& previous = (*nodes)[i - 1];
    Node& node = (*nodes)[i];
    const double step = node.distance_m - previous.distance_m;
    node.heading_rad = previous.heading_rad - node.curvature_per_m * step;  // left turn = heading decreases
    const double mid_heading = 0.5 * (previous.heading_rad + node.heading_rad);
    node.east_m = previous.east_m + std::sin(mid_heading) * step;
    node.north_m = previous.north_m + std::cos(mid_heading) * step;
    node.up_m = previous.up_m + 0.5 * (previous.grade + node.grade) * step;
  }
}

void planSpeed(const RouteOptions& options, std::vector<Node>* nodes) {
  const std::size_t count = nodes->size();
  for (Node& node : *nodes) node.speed_m_per_s = node.stop_duration_s >= 0.0 ? 0.0 : node.speed_limit_m_per_s;
  for (std::size_t i = 1; i < count; ++i) {  // acceleration limit
    Node& node = (*nodes)[i];
    const Node& previous = (*nodes)[i - 1];
    const double step = node.distance_m - previous.distance_m;
    node.speed_m_per_s = std::min(node.speed_m_per_s, std::sqrt(previous.speed_m_per_s * previous.speed_m_per_s +
                                                                2.0 * options.max_acceleration_m_per_s2 * step));
  }
  for (std::size_t i = count - 1; i-- > 0;) {  // deceleration limit
    Node& node = (*nodes)[i];
    const Node& next = (*nodes)[i + 1];
    const double step = next.distance_m - node.distance_m;
    node.speed_m_per_s = std::min(node.speed_m_per_s, std::sqrt(next.speed_m_per_s * next.speed_m_per_s +
                                                                2.0 * options.max_deceleration_m_per_s2 * step));
  }
  (*nodes)[0].time_s = 0.0;
  for (std::size_t i = 1; i < count; ++i) {
    const Node& previous = (*nodes)[i - 1];
    Node& node = (*nodes)[i];
    const double step = node.distance_m - previous.distance_m;
    // Constant acceleration within a cell: dt = 2 ds / (v0 + v1).
    const double speed_sum = std::max(previous.speed_m_per_s + node.speed_m_per_s, 1e-6);
    node.time_s = previous.time_s + std::max(0.0, previous.stop_duration_s) + 2.0 * step / speed_sum;
  }
}

}  // namespace

VehicleTrajectoryOptions RouteOptions::defaultRouteTrajectoryOptions() {
  VehicleTrajectoryOptions options;
  options.position_std_m = 0.01;
  options.position_spline = {0.1, 20.0};
  // A passenger car: about a quarter of a degree of side slip per m/s^2 of lateral acceleration.
  options.side_slip_rad_per_m_per_s2 = 0.25 * M_PI / 180.0;
  return options;
}

Route planRoute(const RouteOptions& options) {
  validate(options);
  std::vector<Node> nodes = layOut(options);
  integrateGeometry(options, &nodes);
  planSpeed(options, &nodes);

  Route route;
  route.total_length_m = nodes.back().distance_m;
  route.duration_s = nodes.back().time_s + nodes.back().stop_duration_s;
  const auto sample_count = static_cast<std::size_t>(std::floor(route.duration_s / options.sample_interval_s)) + 1;
  std::size_t cell = 0;
  for (std::size_t k = 0; k < sample_count; ++k) {
    const double t = static_cast<double>(k) * options.sample_interval_s;
    // Advance to the cell [node cell, node cell+1] whose travel covers t (dwell at node cell first).
    while (cell + 1 < nodes.size() && nodes[cell + 1].time_s <= t) ++cell;
    const Node& node = nodes[cell];
    PlannedSample sample;
    sample.time_s = options.start_time_s + t;
    sample.segment_index = node.segment_index;
    double fraction = 0.0;
    if (cell + 1 < nodes.size()) {
      const Node& next = nodes[cell + 1];
      const double depart_s = node.time_s + std::max(0.0, node.stop_duration_s);
      const double tau = std::max(0.0, t - depart_s);
      const double step = next.distance_m - node.distance_m;
      const double acceleration = (next.speed_m_per_s * next.speed_m_per_s - node.speed_m_per_s * node.speed_m_per_s) / (2.0 * step);
      const double travelled = std::min(step, node.speed_m_per_s * tau + 0.5 * acceleration * tau * tau);
      fraction = travelled / step;
      sample.speed_m_per_s = tau > 0.0 ? node.speed_m_per_s + acceleration * tau : node.speed_m_per_s;
      sample.segment_index = next.segment_index;
      sample.distance_m = node.distance_m + travelled;
      sample.heading_rad = node.heading_rad + fraction * (next.heading_rad - node.heading_rad);
      sample.position_enu_m = Eigen::Vector3d(node.east_m + fraction * (next.east_m - node.east_m),
                                              node.north_m + fraction * (next.north_m - node.north_m),
                                              node.up_m + fraction * (next.up_m - node.up_m));
    } else {
      sample.distance_m = node.distance_m;
      sample.heading_rad = node.heading_rad;
      sample.position_enu_m = Eigen::Vector3d(node.east_m, node.north_m, node.up_m);
    }
    route.planned.push_back(sample);
  }
  std::vector<double> times;
  std::vector<Eigen::Vector3d> positions;
  for (const PlannedSample& sample : route.planned) {
    times.push_back(sample.time_s);
    positions.push_back(sample.position_enu_m);
  }
  VehicleTrajectoryOptions trajectory_options = options.trajectory;
  trajectory_options.default_heading_rad = options.initial_heading_rad;
  route.trajectory = VehicleTrajectory::fitToPositions(geodesy::LocalEnuFrame(options.origin), times, positions, trajectory_options);
  return route;
}

}  // namespace rfgo::sim
