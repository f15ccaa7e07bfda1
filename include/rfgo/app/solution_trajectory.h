#pragma once
/// @file solution_trajectory.h
/// Estimator solutions as an rfgo::eval::Trajectory (what rfgo_replay writes and rfgo_eval scores):
/// velocity and attitude are turned from the estimator's anchored ENU frame into the local-level ENU at each
/// point (the body is forward-left-up in both).

#include <string>
#include <vector>

#include "rfgo/estimator/epoch_solution.h"
#include "rfgo/eval/trajectory.h"

namespace rfgo::app {

/// One solution (must be valid); GNSS-only solutions carry no attitude.
eval::TrajectoryPoint toTrajectoryPoint(const estimator::EpochSolution& solution);

/// Every valid solution, in order.
eval::Trajectory toTrajectory(const std::vector<estimator::EpochSolution>& solutions, const std::string& name);

}  // namespace rfgo::app
