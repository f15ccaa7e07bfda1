#pragma once
/// @file body_origin_antenna_factors.h
/// The GNSS factors of an antenna at the body origin (zero lever arm), on only the parameter blocks they
/// depend on. With l = 0 the antenna is p and moves with v: the pseudorange does not depend on the
/// orientation, the Doppler neither on the orientation nor on the gyro bias (their Jacobians are exactly
/// zero). The window then gets 2 blocks per pseudorange and 3 per Doppler instead of 3 and 5, which is
/// fewer blocks for Ceres to evaluate, validate and multiply into J^T J (docs/estimator.md, "Solve time").
/// The model is still the plain factor's: each evaluates PseudorangeFactor / DopplerFactor (owned by the
/// keyframe's UsedSignal) with the identity orientation and zero biases in the unused slots.
///
/// Parameter blocks: pseudorange  position p [3] (ENU, m), clock bias [1] (m);
///                   Doppler      position p [3], velocity v [3] (ENU, m/s), clock drift [1] (m/s).

#include <ceres/sized_cost_function.h>

#include "rfgo/estimator/doppler_factor.h"
#include "rfgo/estimator/pseudorange_factor.h"

namespace rfgo::estimator {

/// PseudorangeFactor on the position and the clock bias; only for a factor with a zero lever arm.
class BodyOriginPseudorangeFactor final : public ceres::SizedCostFunction<1, 3, 1> {
 public:
  explicit BodyOriginPseudorangeFactor(const PseudorangeFactor* factor);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  const PseudorangeFactor* factor_;
};

/// DopplerFactor on the position, the velocity and the clock drift; only for a factor with a zero lever arm.
class BodyOriginDopplerFactor final : public ceres::SizedCostFunction<1, 3, 3, 1> {
 public:
  explicit BodyOriginDopplerFactor(const DopplerFactor* factor);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  const DopplerFactor* factor_;
};

}  // namespace rfgo::estimator
