// Doppler velocity and receiver clock drift by weighted least squares on observation_model.h's range rate.
#include <Eigen/Dense>

#include <cmath>

#include "rfgo/gnss/observation_model.h"
#include "rfgo/gnss/spp.h"

namespace rfgo::gnss {

void solveVelocity(const std::vector<PreparedMeasurement>& measurements, SppSolution* solution,
                   SagnacRateForm sagnac_rate_form) {
  solution->velocity_valid = false;
  solution->dopplers_used = 0;
  const Eigen::Vector3d receiver = solution->position_ecef_m;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < measurements.size() && i < solution->satellites.size(); ++i) {
    if (solution->satellites[i].used && measurements[i].hasRangeRate()) rows.push_back(i);
  }
  if (rows.size() < 4) {
    solution->velocity_failure_reason = "only " + std::to_string(rows.size()) + " Doppler measurements";
    return;
  }
  const int n = static_cast<int>(rows.size());
  Eigen::MatrixXd design(n, 4);
  Eigen::VectorXd residual(n);
  for (int r = 0; r < n; ++r) {
    const PreparedMeasurement& m = measurements[rows[r]];
    const double sigma = std::sqrt(m.range_rate_variance_m2_per_s2);
    // The range rate is linear in the receiver velocity: rate(v) = rate(0) + gradient . v.
    Eigen::Vector3d gradient_velocity;
    const double rate_at_rest =
        modelledRangeRateMPerS(m.satellite_state.position_m, m.satellite_state.velocity_m_per_s, receiver,
                               Eigen::Vector3d::Zero(), nullptr, &gradient_velocity, sagnac_rate_form);
    design.block<1, 3>(r, 0) = gradient_velocity.transpose() / sigma;
    design(r, 3) = 1.0 / sigma;
    residual(r) = (m.corrected_range_rate_m_per_s - rate_at_rest) / sigma;
  }
  const Eigen::Matrix4d normal = design.transpose() * design;
  const Eigen::LDLT<Eigen::Matrix4d> factor(normal);
  if (factor.info() != Eigen::Success || factor.rcond() < 1e-14) {
    solution->velocity_failure_reason = "singular Doppler geometry";
    return;
  }
  const Eigen::Vector4d x = factor.solve(design.transpose() * residual);
  const Eigen::Matrix4d covariance = factor.solve(Eigen::Matrix4d::Identity());
  solution->velocity_ecef_m_per_s = x.head<3>();
  solution->clock_drift_m_per_s = x(3);
  solution->velocity_covariance_ecef_m2_per_s2 = covariance.topLeftCorner<3, 3>();
  for (int r = 0; r < n; ++r) {
    const double sigma = std::sqrt(measurements[rows[r]].range_rate_variance_m2_per_s2);
    solution->satellites[rows[r]].range_rate_residual_m_per_s = (residual(r) - design.row(r).dot(x)) * sigma;
  }
  solution->dopplers_used = n;
  solution->velocity_valid = true;
  solution->velocity_failure_reason.clear();
}

}  // namespace rfgo::gnss
