#pragma once
/// @file baseline_options_schema.h
/// The keys of the comparison baselines' own options (see common/options_schema.h): the `baselines` section
/// of config/rfgo.yaml, read by rfgo_benchmark.

#include "rfgo/baselines/baseline_options.h"
#include "rfgo/common/options_schema.h"

namespace rfgo::baselines {

template <typename Visitor>
void visit(Visitor& v, EkfOptions& o) {
  using schema::Range;
  v.flag("robust", o.robust, "re-weight the pseudoranges with robust.pseudorange (rfgo_benchmark sets it per row)");
  v.integer("iterations", o.iterations, "Gauss-Newton / reweighting passes of the update (1: classic EKF)",
            Range::between(1, 50));
}

template <typename Visitor>
void visit(Visitor& v, BatchOptions& o) {
  using schema::Range;
  v.integer("max_iterations", o.max_iterations, "Levenberg-Marquardt iterations of the one batch solve",
            Range::atLeast(1));
  v.integer("passes", o.passes, "batch solves; the preintegrations are re-integrated at the new biases in between",
            Range::between(1, 10));
}

template <typename Visitor>
void visit(Visitor& v, BaselineOptions& o) {
  schema::nested(v, "ekf", "tightly coupled error-state EKF", o.ekf);
  schema::nested(v, "batch", "batch factor graph (offline)", o.batch);
}

}  // namespace rfgo::baselines
