// TightlyCoupledEkf::update: the shared measurement gate (measurement_gate.h: clock warm start, jump reset,
// gross-error test) and the iterated (optionally robustly reweighted) update with the window's factors.
#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>
#include <memory>

#include "rfgo/baselines/tc_ekf.h"
#include "rfgo/estimator/doppler_factor.h"
#include "rfgo/estimator/measurement_gate.h"
#include "rfgo/estimator/pseudorange_factor.h"

namespace rfgo::baselines {
namespace {

constexpr int kPosition = 0, kAttitude = 3, kVelocity = 6, kAccelBias = 9, kClock = 15;
constexpr int kDrift = 15 + gnss::kConstellationCount;
using ErrorRow = Eigen::Matrix<double, 1, kEkfErrorStateSize>;

}  // namespace

struct EkfMeasurement {
  std::unique_ptr<estimator::PseudorangeFactor> pseudorange;
  std::unique_ptr<estimator::DopplerFactor> doppler;
  int clock_index = 0;
  std::size_t report_index = 0;
  double sigma_m = 1.0;
};

void TightlyCoupledEkf::update(std::vector<gnss::PreparedMeasurement> prepared, const Eigen::Vector3d& angular_rate_body_rad_per_s,
                               estimator::EpochSolution* solution) {
  const Eigen::Vector3d antenna_enu = Eigen::Map<const Eigen::Vector3d>(state_.position_enu_m) +
                                      Eigen::Map<const Eigen::Quaterniond>(state_.orientation_xyzw) * options_.antenna_lever_arm_body_m;
  // The shared gate; a clock it restarts (not seen at the previous epoch, or jumped) drops its correlations
  // and takes the initial clock sigma.
  estimator::ClockContinuity continuity;
  continuity.continued = clock_seen_;
  const estimator::MeasurementGateResult gated =
      estimator::gateMeasurements(prepared, frame_->enuToEcef(antenna_enu), continuity,
                                  estimator::measurementGateOptions(options_), &state_.clock_bias_m, &solution->residuals);
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    if (!gated.clock_restarted[s]) continue;
    covariance_.row(kClock + s).setZero();
    covariance_.col(kClock + s).setZero();
    covariance_(kClock + s, kClock + s) = std::pow(options_.initialization.clock_bias_std_m, 2);
  }
  std::vector<EkfMeasurement> used;
  clock_seen_.fill(false);
  for (const estimator::GatedMeasurement& accepted : gated.accepted) {
    const estimator::GnssMeasurement& measurement = accepted.measurement;
    EkfMeasurement entry;
    entry.pseudorange = std::make_unique<estimator::PseudorangeFactor>(measurement, *frame_, options_.antenna_lever_arm_body_m);
    if (measurement.hasRangeRate()) {
      entry.doppler = std::make_unique<estimator::DopplerFactor>(measurement, *frame_, options_.antenna_lever_arm_body_m,
                                                                 angular_rate_body_rad_per_s);
    }
    entry.clock_index = accepted.clock_index;
    entry.report_index = accepted.report_index;
    entry.sigma_m = measurement.pseudorange_sigma_m;
    used.push_back(std::move(entry));
    clock_seen_[accepted.clock_index] = true;
  }
  if (static_cast<int>(used.size()) < options_.health.minimum_satellites_for_gnss_update) return;  // IMU only

  // Information-form iterated update: minimize ½ Σ w (r + J δ)² + ½ (e + δ)ᵀ P⁻¹ (e + δ), e = x ⊟ x_pred.
  const estimator::KeyframeBlocks predicted = state_;
  const EkfCovariance prior_information = covariance_.ldlt().solve(EkfCovariance::Identity());
  EkfCovariance information = prior_information;
  std::vector<double> pseudorange_weights(used.size(), 1.0);
  const int passes = std::max(1, ekf_options_.iterations);
  for (int pass = 0; pass < passes; ++pass) {
    information = updatePass(used, predicted, prior_information, &pseudorange_weights);
    solution->iterations = pass + 1;
  }
  covariance_ = information.ldlt().solve(EkfCovariance::Identity());
  covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();
  reportResiduals(used, solution);
}

EkfCovariance TightlyCoupledEkf::updatePass(const std::vector<EkfMeasurement>& used, const estimator::KeyframeBlocks& predicted,
                                            const EkfCovariance& prior_information, std::vector<double>* pseudorange_weights) {
  const bool robust_pseudorange = ekf_options_.robust && pseudorange_loss_.options().type != robust::KernelType::kL2;
  Eigen::Matrix<double, kEkfErrorStateSize, 1> gradient = Eigen::Matrix<double, kEkfErrorStateSize, 1>::Zero();
  EkfCovariance information = prior_information;
  Eigen::Matrix<double, 4, 3, Eigen::RowMajor> plus_jacobian;
  orientation_manifold_.PlusJacobian(state_.orientation_xyzw, plus_jacobian.data());
  auto accumulate = [&](const ErrorRow& jacobian, double residual, double weight) {
    information += weight * jacobian.transpose() * jacobian;
    gradient += weight * jacobian.transpose() * residual;
  };
  for (std::size_t u = 0; u < used.size(); ++u) {
    const EkfMeasurement& entry = used[u];
    double residual = 0.0;
    Eigen::Matrix<double, 1, 3, Eigen::RowMajor> d_position, d_velocity;
    Eigen::Matrix<double, 1, 4, Eigen::RowMajor> d_orientation;
    Eigen::Matrix<double, 1, 6, Eigen::RowMajor> d_biases;
    double d_clock = 0.0, d_drift = 0.0;
    {
      const double* parameters[] = {state_.position_enu_m, state_.orientation_xyzw, &state_.clock_bias_m[entry.clock_index]};
      double* jacobians[] = {d_position.data(), d_orientation.data(), &d_clock};
      entry.pseudorange->Evaluate(parameters, &residual, jacobians);
      ErrorRow jacobian = ErrorRow::Zero();
      jacobian.segment<3>(kPosition) = d_position;
      jacobian.segment<3>(kAttitude) = d_orientation * plus_jacobian;
      jacobian(kClock + entry.clock_index) = d_clock;
      if (robust_pseudorange) (*pseudorange_weights)[u] = robust::relativeWeight(pseudorange_loss_, residual * residual);
      accumulate(jacobian, residual, (*pseudorange_weights)[u]);
    }
    if (!entry.doppler) continue;
    const double* parameters[] = {state_.position_enu_m, state_.orientation_xyzw, state_.velocity_enu_m_per_s,
                                  state_.imu_biases, state_.clock_drift_m_per_s};
    double* jacobians[] = {d_position.data(), d_orientation.data(), d_velocity.data(), d_biases.data(), &d_drift};
    entry.doppler->Evaluate(parameters, &residual, jacobians);
    ErrorRow jacobian = ErrorRow::Zero();
    jacobian.segment<3>(kPosition) = d_position;
    jacobian.segment<3>(kAttitude) = d_orientation * plus_jacobian;
    jacobian.segment<3>(kVelocity) = d_velocity;
    jacobian.segment<6>(kAccelBias) = d_biases;
    jacobian(kDrift) = d_drift;
    accumulate(jacobian, residual, robust::relativeWeight(doppler_loss_, residual * residual));
  }
  const Eigen::Matrix<double, kEkfErrorStateSize, 1> error = difference(state_, predicted);
  const Eigen::Matrix<double, kEkfErrorStateSize, 1> step = information.ldlt().solve(-gradient - prior_information * error);
  state_ = plus(state_, step);
  return information;
}

void TightlyCoupledEkf::reportResiduals(const std::vector<EkfMeasurement>& used, estimator::EpochSolution* solution) const {
  const bool robust_pseudorange = ekf_options_.robust && pseudorange_loss_.options().type != robust::KernelType::kL2;
  solution->satellites_used = static_cast<int>(used.size());
  solution->satellites_downweighted = 0;
  for (const EkfMeasurement& entry : used) {
    estimator::SatelliteResidualReport& report = solution->residuals[entry.report_index];
    const double residual = entry.pseudorange->residualMetres(state_.position_enu_m, state_.orientation_xyzw,
                                                              &state_.clock_bias_m[entry.clock_index]);
    report.usage = estimator::SignalUsage::kUsed;
    report.pseudorange_residual_m = residual;
    report.pseudorange_sigma_m = entry.sigma_m;
    report.whitened_residual = residual / entry.sigma_m;
    report.robust_weight = robust_pseudorange
                               ? robust::relativeWeight(pseudorange_loss_, report.whitened_residual * report.whitened_residual)
                               : 1.0;
    if (report.robust_weight < options_.downweight_threshold) ++solution->satellites_downweighted;
  }
}

}  // namespace rfgo::baselines
