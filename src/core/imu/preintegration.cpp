#include "rfgo/imu/preintegration.h"

#include <Eigen/Eigenvalues>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "preintegration_schemes.h"
#include "rfgo/imu/so3.h"

namespace rfgo::imu {
namespace {

bool isFinite(const ImuSample& sample) {
  return std::isfinite(sample.time_s) && sample.specific_force_m_per_s2.allFinite() &&
         sample.angular_rate_rad_per_s.allFinite();
}

}  // namespace

std::unique_ptr<Preintegration> Preintegration::create(const PreintegrationOptions& options,
                                                       const ImuNoiseParameters& noise,
                                                       const ImuBias& linearization_bias, double start_time_s) {
  if (!std::isfinite(start_time_s)) throw std::invalid_argument("Preintegration: start time is not finite");
  switch (options.scheme) {
    case IntegrationScheme::kEuler:
      return std::make_unique<internal::EulerPreintegration>(options, noise, linearization_bias, start_time_s);
    case IntegrationScheme::kMidpoint:
      break;
  }
  return std::make_unique<internal::MidpointPreintegration>(options, noise, linearization_bias, start_time_s);
}

Preintegration::Preintegration(const PreintegrationOptions& options, const ImuNoiseParameters& noise,
                               const ImuBias& linearization_bias, double start_time_s)
    : linearization_bias_(linearization_bias),
      options_(options),
      noise_(noise),
      start_time_s_(start_time_s),
      integrated_time_s_(start_time_s) {}

SampleStatus Preintegration::addSample(const ImuSample& sample) {
  if (finished_) {
    ++statistics_.after_finish;
    return SampleStatus::kAfterFinish;
  }
  if (!isFinite(sample)) {
    ++statistics_.invalid;
    return SampleStatus::kInvalid;
  }
  if (have_newest_) {
    if (std::fabs(sample.time_s - newest_time_s_) <= options_.duplicate_tolerance_s) {
      ++statistics_.duplicates;
      return SampleStatus::kDuplicate;
    }
    if (sample.time_s < newest_time_s_) {
      ++statistics_.out_of_order;
      return SampleStatus::kOutOfOrder;
    }
  }
  have_newest_ = true;
  newest_time_s_ = sample.time_s;
  ++statistics_.accepted;

  if (nodes_.empty()) {
    // Still before the first integrated node: decide the start sample.
    if (sample.time_s < start_time_s_ - options_.duplicate_tolerance_s) {
      before_start_ = sample;
      have_before_start_ = true;
      return SampleStatus::kBeforeStart;
    }
    ImuSample start_node;
    if (std::fabs(sample.time_s - start_time_s_) <= options_.duplicate_tolerance_s) {
      start_node = sample;
    } else if (have_before_start_) {
      start_node = interpolateSample(before_start_, sample, start_time_s_);
    } else {
      start_node = sample;
      statistics_.start_extrapolated = true;
    }
    start_node.time_s = start_time_s_;
    nodes_.push_back(start_node);
    if (have_before_start_) {
      last_raw_ = before_start_;
      have_last_raw_ = true;
    }
    if (std::fabs(sample.time_s - start_time_s_) <= options_.duplicate_tolerance_s) {
      last_raw_ = sample;
      have_last_raw_ = true;
      return SampleStatus::kIntegrated;
    }
  }
  // Integrate up to the previous pending sample; keep this one pending until the next sample or finish().
  if (have_pending_) {
    integrateTo(pending_);
    last_raw_ = pending_;
    have_last_raw_ = true;
  }
  pending_ = sample;
  have_pending_ = true;
  return SampleStatus::kIntegrated;
}

void Preintegration::integrateTo(const ImuSample& sample) {
  const ImuSample from = nodes_.back();
  const double dt = sample.time_s - from.time_s;
  if (!(dt > 0.0)) return;
  if (dt > options_.max_sample_interval_s) ++statistics_.long_gaps;
  IntervalJacobians jacobians;
  integrateInterval(from, sample, dt, &jacobians);
  propagate(jacobians, dt);
  delta_time_s_ += dt;
  integrated_time_s_ = sample.time_s;
  nodes_.push_back(sample);
}

// Σ' = F Σ Fᵀ + G Q Gᵀ and J' = F J + G with F = [[A, 0, 0], [B, I, 0], [C, δt·I, I]], block-wise
// (about a third of the dense 9×9 cost). Q = density²/δt per axis (interval-averaged white noise).
void Preintegration::propagate(const IntervalJacobians& jacobians, double dt) {
  const Eigen::Matrix3d& a = jacobians.rotation_rotation;
  const Eigen::Matrix3d& b = jacobians.velocity_rotation;
  const Eigen::Matrix3d& c = jacobians.position_rotation;
  const Eigen::Matrix<double, 9, 6>& g = jacobians.bias_input;

  const Eigen::Matrix3d s_rr = covariance_.block<3, 3>(0, 0);
  const Eigen::Matrix3d s_rv = covariance_.block<3, 3>(0, 3);
  const Eigen::Matrix3d s_rp = covariance_.block<3, 3>(0, 6);
  const Eigen::Matrix3d s_vv = covariance_.block<3, 3>(3, 3);
  const Eigen::Matrix3d s_vp = covariance_.block<3, 3>(3, 6);
  const Eigen::Matrix3d s_pp = covariance_.block<3, 3>(6, 6);
  const Eigen::Matrix3d x = s_rr * b.transpose() + s_rv;                   // cov(δθ, δv')
  const Eigen::Matrix3d y = s_rr * c.transpose() + dt * s_rv + s_rp;       // cov(δθ, δp')
  const Eigen::Matrix3d w = s_rv.transpose() * c.transpose() + dt * s_vv + s_vp;  // cov(δv, δp')
  const Eigen::Matrix3d z = s_rp.transpose() * c.transpose() + dt * s_vp.transpose() + s_pp;  // cov(δp, δp')

  Eigen::Matrix<double, 9, 9> propagated;
  propagated.block<3, 3>(0, 0) = a * s_rr * a.transpose();
  propagated.block<3, 3>(0, 3) = a * x;
  propagated.block<3, 3>(0, 6) = a * y;
  propagated.block<3, 3>(3, 3) = b * x + s_rv.transpose() * b.transpose() + s_vv;
  propagated.block<3, 3>(3, 6) = b * y + w;
  propagated.block<3, 3>(6, 6) = c * y + dt * w + z;
  propagated.block<3, 3>(3, 0) = propagated.block<3, 3>(0, 3).transpose();
  propagated.block<3, 3>(6, 0) = propagated.block<3, 3>(0, 6).transpose();
  propagated.block<3, 3>(6, 3) = propagated.block<3, 3>(3, 6).transpose();

  const double accel_density = noise_.accel_noise_density_m_per_s2_sqrt_hz;
  const double gyro_density = noise_.gyro_noise_density_rad_per_s_sqrt_hz;
  const Eigen::Matrix<double, 6, 3> g_accel = g.block<6, 3>(3, 0);  // the rotation rows are zero
  const Eigen::Matrix<double, 9, 3> g_gyro = g.block<9, 3>(0, 3);
  propagated.block<6, 6>(3, 3) += (accel_density * accel_density / dt) * g_accel * g_accel.transpose();
  propagated += (gyro_density * gyro_density / dt) * g_gyro * g_gyro.transpose();
  covariance_ = propagated;

  const Eigen::Matrix<double, 3, 6> j_r = bias_jacobian_.block<3, 6>(0, 0);
  const Eigen::Matrix<double, 3, 6> j_v = bias_jacobian_.block<3, 6>(3, 0);
  bias_jacobian_.block<3, 6>(6, 0) += c * j_r + dt * j_v + g.block<3, 6>(6, 0);
  bias_jacobian_.block<3, 6>(3, 0) += b * j_r + g.block<3, 6>(3, 0);
  bias_jacobian_.block<3, 6>(0, 0) = a * j_r + g.block<3, 6>(0, 0);
}

void Preintegration::integrateNewest() {
  if (finished_ || !have_pending_) return;
  integrateTo(pending_);
  last_raw_ = pending_;
  have_last_raw_ = true;
  have_pending_ = false;
}

void Preintegration::finish(double end_time_s) {
  if (finished_) throw std::logic_error("Preintegration::finish called twice");
  if (!(end_time_s > start_time_s_)) {
    throw std::invalid_argument("Preintegration::finish: end time " + std::to_string(end_time_s) +
                                " is not after the start time " + std::to_string(start_time_s_));
  }
  if (nodes_.empty() && !have_before_start_) throw std::logic_error("Preintegration::finish: no IMU sample");
  if (nodes_.empty()) {
    // Only samples before the start: hold the last one over the whole interval.
    ImuSample start_node = before_start_;
    start_node.time_s = start_time_s_;
    nodes_.push_back(start_node);
    statistics_.start_extrapolated = true;
    statistics_.end_extrapolated = true;
  }
  if (end_time_s < nodes_.back().time_s - options_.duplicate_tolerance_s) {
    throw std::invalid_argument("Preintegration::finish: end time " + std::to_string(end_time_s) +
                                " lies before already integrated samples");
  }
  if (have_pending_ && pending_.time_s <= end_time_s + options_.duplicate_tolerance_s) {
    ImuSample last = pending_;
    if (std::fabs(last.time_s - end_time_s) <= options_.duplicate_tolerance_s) last.time_s = end_time_s;
    integrateTo(last);
    last_raw_ = pending_;
    have_last_raw_ = true;
    have_pending_ = false;
  }
  if (nodes_.back().time_s < end_time_s - options_.duplicate_tolerance_s) {
    ImuSample end_node;
    if (have_pending_) {
      end_node = interpolateSample(nodes_.back(), pending_, end_time_s);
    } else {
      end_node = nodes_.back();
      statistics_.end_extrapolated = true;
    }
    end_node.time_s = end_time_s;
    integrateTo(end_node);
  }
  handover_.clear();
  if (have_last_raw_) handover_.push_back(last_raw_);
  else if (have_before_start_) handover_.push_back(before_start_);
  if (have_pending_) handover_.push_back(pending_);
  have_pending_ = false;
  finished_ = true;
  updateSqrtInformation();
}

std::vector<ImuSample> Preintegration::handoverSamples() const {
  if (!finished_) throw std::logic_error("Preintegration::handoverSamples before finish()");
  return handover_;
}

void Preintegration::resetDeltas() {
  delta_rotation_ = Eigen::Quaterniond::Identity();
  delta_velocity_.setZero();
  delta_position_.setZero();
  bias_jacobian_.setZero();
  covariance_.setZero();
  delta_time_s_ = 0.0;
  integrated_time_s_ = start_time_s_;
}

void Preintegration::repropagate(const ImuBias& bias) {
  linearization_bias_ = bias;
  std::vector<ImuSample> nodes;
  nodes.swap(nodes_);
  resetDeltas();
  const int long_gaps_before = statistics_.long_gaps;
  if (!nodes.empty()) {
    nodes_.push_back(nodes.front());
    for (size_t index = 1; index < nodes.size(); ++index) integrateTo(nodes[index]);
  }
  statistics_.long_gaps = long_gaps_before;  // the same intervals again: don't count them twice
  if (finished_) updateSqrtInformation();
}

bool Preintegration::needsRepropagation(const ImuBias& bias) const {
  const double accel_change =
      (bias.accelerometer_m_per_s2 - linearization_bias_.accelerometer_m_per_s2).cwiseAbs().maxCoeff();
  const double gyro_change = (bias.gyroscope_rad_per_s - linearization_bias_.gyroscope_rad_per_s).cwiseAbs().maxCoeff();
  return accel_change > options_.repropagation_threshold_accelerometer_m_per_s2 ||
         gyro_change > options_.repropagation_threshold_gyroscope_rad_per_s;
}

Preintegration::Delta Preintegration::corrected(const ImuBias& bias) const {
  const Eigen::Vector3d delta_accel = bias.accelerometer_m_per_s2 - linearization_bias_.accelerometer_m_per_s2;
  const Eigen::Vector3d delta_gyro = bias.gyroscope_rad_per_s - linearization_bias_.gyroscope_rad_per_s;
  Delta delta;
  delta.rotation = (delta_rotation_ * quaternionExp(bias_jacobian_.block<3, 3>(0, 3) * delta_gyro)).normalized();
  delta.velocity = delta_velocity_ + bias_jacobian_.block<3, 3>(3, 0) * delta_accel +
                   bias_jacobian_.block<3, 3>(3, 3) * delta_gyro;
  delta.position = delta_position_ + bias_jacobian_.block<3, 3>(6, 0) * delta_accel +
                   bias_jacobian_.block<3, 3>(6, 3) * delta_gyro;
  return delta;
}

namespace {
/// The ends' rates of timeShiftJacobian() are straight-line fits over this much of the interval, evaluated at
/// the end, so that one noisy sample does not set them and a changing rate is not taken at the window's middle [s].
constexpr double kTimeShiftEndFitS = 0.1;

/// The angular rate and specific force at `end_s` from a least-squares line through the nodes within
/// kTimeShiftEndFitS of it (the mean when they share one time).
std::pair<Eigen::Vector3d, Eigen::Vector3d> ratesAtEnd(const std::vector<ImuSample>& nodes, double end_s) {
  double count = 0.0, sum_t = 0.0, sum_tt = 0.0;
  Eigen::Vector3d rate = Eigen::Vector3d::Zero(), rate_t = rate, force = rate, force_t = rate;
  for (const ImuSample& node : nodes) {
    const double t = node.time_s - end_s;
    if (std::abs(t) > kTimeShiftEndFitS) continue;
    count += 1.0;
    sum_t += t;
    sum_tt += t * t;
    rate += node.angular_rate_rad_per_s;
    rate_t += t * node.angular_rate_rad_per_s;
    force += node.specific_force_m_per_s2;
    force_t += t * node.specific_force_m_per_s2;
  }
  const double determinant = count * sum_tt - sum_t * sum_t;
  if (determinant <= 1e-12 * std::max(1.0, count * sum_tt)) return {rate / count, force / count};
  // Intercept of the line at t = 0 (the end): (sum_tt * sum_y - sum_t * sum_ty) / determinant.
  return {(sum_tt * rate - sum_t * rate_t) / determinant, (sum_tt * force - sum_t * force_t) / determinant};
}
}  // namespace

Eigen::Matrix<double, 9, 1> Preintegration::timeShiftJacobian() const {
  Eigen::Matrix<double, 9, 1> jacobian = Eigen::Matrix<double, 9, 1>::Zero();
  if (nodes_.size() < 2) return jacobian;
  const ImuBias& bias = linearization_bias_;
  const auto [raw_rate_start, raw_force_start] = ratesAtEnd(nodes_, nodes_.front().time_s);
  const auto [raw_rate_end, raw_force_end] = ratesAtEnd(nodes_, nodes_.back().time_s);
  const Eigen::Vector3d rate_start = raw_rate_start - bias.gyroscope_rad_per_s;
  const Eigen::Vector3d force_start = raw_force_start - bias.accelerometer_m_per_s2;
  const Eigen::Vector3d rate_end = raw_rate_end - bias.gyroscope_rad_per_s;
  const Eigen::Vector3d force_end = raw_force_end - bias.accelerometer_m_per_s2;
  const Eigen::Matrix3d delta_rotation = delta_rotation_.toRotationMatrix();
  jacobian.segment<3>(0) = rate_end - delta_rotation.transpose() * rate_start;
  jacobian.segment<3>(3) = delta_rotation * force_end - force_start + delta_velocity_.cross(rate_start);
  jacobian.segment<3>(6) = delta_velocity_ - delta_time_s_ * force_start + delta_position_.cross(rate_start);
  return jacobian;
}

void Preintegration::setTimeShiftStd(double std_s, const Eigen::Vector3d& up_body) {
  if (!(std_s >= 0.0)) throw std::invalid_argument("Preintegration::setTimeShiftStd: the sigma must be >= 0");
  if (!(up_body.norm() > 0.0) || !up_body.allFinite()) {
    throw std::invalid_argument("Preintegration::setTimeShiftStd: the vertical must be a finite non-zero vector");
  }
  time_shift_std_s_ = std_s;
  time_shift_up_body_ = up_body.normalized();
  if (finished_) updateSqrtInformation();
}

Eigen::Matrix<double, 15, 15> Preintegration::factorCovariance() const {
  Eigen::Matrix<double, 15, 15> covariance = Eigen::Matrix<double, 15, 15>::Zero();
  covariance.topLeftCorner<9, 9>() = covariance_;
  if (time_shift_std_s_ > 0.0) {
    // The yaw part of the rotation; the horizontal parts of velocity and position, in every horizontal direction.
    const Eigen::Matrix<double, 9, 1> shift = timeShiftJacobian();
    const Eigen::Vector3d& up = time_shift_up_body_;
    const Eigen::Matrix3d vertical = up * up.transpose();
    const Eigen::Matrix3d horizontal = Eigen::Matrix3d::Identity() - vertical;
    const double variance = time_shift_std_s_ * time_shift_std_s_;
    const double yaw = up.dot(shift.segment<3>(0));
    covariance.block<3, 3>(0, 0) += variance * yaw * yaw * vertical;
    for (int block = 1; block < 3; ++block) {
      covariance.block<3, 3>(3 * block, 3 * block) += variance * (horizontal * shift.segment<3>(3 * block)).squaredNorm() * horizontal;
    }
  }
  const double accel_walk = noise_.accel_bias_random_walk_m_per_s3_sqrt_hz;
  const double gyro_walk = noise_.gyro_bias_random_walk_rad_per_s2_sqrt_hz;
  covariance.block<3, 3>(9, 9) = accel_walk * accel_walk * delta_time_s_ * Eigen::Matrix3d::Identity();
  covariance.block<3, 3>(12, 12) = gyro_walk * gyro_walk * delta_time_s_ * Eigen::Matrix3d::Identity();
  return covariance;
}

void Preintegration::updateSqrtInformation() {
  Eigen::Matrix<double, 15, 15> covariance = factorCovariance();
  covariance = 0.5 * (covariance + covariance.transpose());
  Eigen::LLT<Eigen::Matrix<double, 15, 15>> covariance_factor(covariance);
  if (covariance_factor.info() != Eigen::Success) {
    // Zero noise densities (a noise-free simulation) or a degenerate interval: floor the variances so
    // the factor stays finite (very stiff rather than singular).
    // Rounding in the propagation can also leave a tiny negative eigenvalue (small noise densities over a
    // short interval): clamp the spectrum from below rather than give up.
    if (!covariance.allFinite()) throw std::runtime_error("Preintegration: the factor covariance is not finite");
    const double floor = std::max(1e-12 * covariance.diagonal().maxCoeff(), 1e-30);
    for (int d = 0; d < 15; ++d) covariance(d, d) = std::max(covariance(d, d), floor);
    covariance_factor.compute(covariance);
    if (covariance_factor.info() != Eigen::Success) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 15, 15>> spectrum(covariance);
      const Eigen::Matrix<double, 15, 1> clamped = spectrum.eigenvalues().cwiseMax(floor);
      covariance = spectrum.eigenvectors() * clamped.asDiagonal() * spectrum.eigenvectors().transpose();
      covariance = 0.5 * (covariance + covariance.transpose());
      covariance_factor.compute(covariance);
    }
    if (covariance_factor.info() != Eigen::Success) {
      throw std::runtime_error("Preintegration: the factor covariance is not positive definite");
    }
  }
  // Information Σ⁻¹ from the covariance's Cholesky factor, then L = the upper Cholesky factor of Σ⁻¹.
  Eigen::Matrix<double, 15, 15> information = covariance_factor.solve(Eigen::Matrix<double, 15, 15>::Identity());
  information = 0.5 * (information + information.transpose());
  Eigen::LLT<Eigen::Matrix<double, 15, 15>> information_factor(information);
  if (information_factor.info() != Eigen::Success) {
    throw std::runtime_error("Preintegration: the factor information is not positive definite");
  }
  sqrt_information_ = information_factor.matrixU();
}

ImuSample interpolateSample(const ImuSample& a, const ImuSample& b, double time_s) {
  const double span = b.time_s - a.time_s;
  double weight = span > 0.0 ? (time_s - a.time_s) / span : 0.0;
  weight = std::clamp(weight, 0.0, 1.0);
  ImuSample result;
  result.time_s = time_s;
  result.specific_force_m_per_s2 = (1.0 - weight) * a.specific_force_m_per_s2 + weight * b.specific_force_m_per_s2;
  result.angular_rate_rad_per_s = (1.0 - weight) * a.angular_rate_rad_per_s + weight * b.angular_rate_rad_per_s;
  return result;
}

std::unique_ptr<Preintegration> preintegrateBuffer(const std::vector<ImuSample>& samples, double start_time_s,
                                                   double end_time_s, const PreintegrationOptions& options,
                                                   const ImuNoiseParameters& noise, const ImuBias& bias) {
  std::unique_ptr<Preintegration> preintegration = Preintegration::create(options, noise, bias, start_time_s);
  // Feed from the last sample at or before the start up to the first sample at or after the end.
  size_t first = 0;
  for (size_t index = 0; index < samples.size(); ++index) {
    if (samples[index].time_s <= start_time_s) first = index;
    else break;
  }
  for (size_t index = first; index < samples.size(); ++index) {
    preintegration->addSample(samples[index]);
    if (samples[index].time_s >= end_time_s) break;
  }
  preintegration->finish(end_time_s);
  return preintegration;
}

}  // namespace rfgo::imu
