#pragma once
/// @file baseline_options.h
/// The options of the comparison baselines that go beyond the shared EstimatorOptions (the `baselines`
/// section of config/rfgo.yaml, keys in baseline_options_schema.h). Plain data, so that the configuration
/// (app/rfgo_configuration.h) can hold them without depending on the baselines' code.

namespace rfgo::baselines {

/// The tightly coupled EKF (tc_ekf.h).
struct EkfOptions {
  /// Re-weight the pseudoranges with the estimator's pseudorange loss (robust EKF); false: plain L2 EKF.
  /// rfgo_benchmark sets it per row (EKF, EKF-Barron).
  bool robust = false;
  /// Gauss-Newton / reweighting passes of the update (1 = the classic EKF update).
  int iterations = 3;
};

/// The batch factor graph (batch_factor_graph.h).
struct BatchOptions {
  int max_iterations = 50;   ///< Levenberg-Marquardt iterations of the one solve
  int passes = 2;            ///< solves; between them the preintegrations are re-integrated at the new biases
};

struct BaselineOptions {
  EkfOptions ekf;
  BatchOptions batch;
};

}  // namespace rfgo::baselines
