#pragma once
/// @file node_options_schema.h
/// The keys of rfgo_node's options (see common/options_schema.h): the `node` section of config/rfgo.yaml.

#include "rfgo/app/node_options.h"
#include "rfgo/common/options_schema.h"

namespace rfgo::app {

template <typename Visitor>
void visit(Visitor& v, NodeOptions& o) {
  using schema::Range;
  v.integer("imu_output_decimation", o.imu_output_decimation, "odometry/imu every this many IMU samples (1: IMU rate)",
            Range::atLeast(1));
  v.number("imu_output_budget_samples_per_s", o.imu_output_budget_samples_per_s,
           "IMU-rate outputs are thinned to integrate at most this many IMU samples per second (GNSS outage) [1/s]",
           Range::positive());
  v.flag("tf_at_imu_rate", o.tf_at_imu_rate, "TF at the IMU rate instead of the epoch rate");
  v.integer("path_max_poses", o.path_max_poses, "nav_msgs/Path length bound", Range::atLeast(1));
  v.number("path_min_spacing_m", o.path_min_spacing_m, "a path pose after moving this far [m]", Range::nonNegative());
  v.flag("use_datum", o.use_datum, "map_frame anchored at `datum` (else at the first fix)");
  v.numberList("datum", o.datum.data(), 3, "ENU datum: latitude [deg], longitude [deg], height [m]");
  v.integer("imu_queue_size", o.imu_queue_size, "IMU samples queued for the solver thread", Range::atLeast(1));
  v.integer("epoch_queue_size", o.epoch_queue_size, "GNSS epochs queued for the solver thread", Range::atLeast(1));
  v.integer("navigation_queue_size", o.navigation_queue_size, "ephemeris/ionosphere messages queued", Range::atLeast(1));
  v.number("input_warn_clear_after_s", o.input_warn_clear_after_s,
           "an input WARN clears once the input was clean this long [s]", Range::positive());
  v.number("ephemeris_wait_error_after_s", o.ephemeris_wait_error_after_s,
           "waiting this long for ephemerides after the first epoch is an ERROR [s]", Range::positive());
}

}  // namespace rfgo::app
