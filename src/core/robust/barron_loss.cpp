#include "rfgo/robust/barron_loss.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rfgo::robust {
namespace {

// Only large positive exponents are clamped (saturation instead of inf); exp(−∞) = 0 is exact.
double clampExponent(double exponent) { return std::min(exponent, kBarronMaxExponent); }

// Below this |α| the α = 0 closed form equals the general form to far better than double precision
// (the difference is O(α)), and the general form's b/α would overflow.
constexpr double kAlphaZeroGuard = 1e-150;

void evaluateCauchyLimit(double z, double out[3]) {
  const double one_plus_half_z = 1.0 + 0.5 * z;
  out[0] = std::log1p(0.5 * z);
  out[1] = 0.5 / one_plus_half_z;
  out[2] = -0.25 / one_plus_half_z / one_plus_half_z;
}

}  // namespace

void evaluateBarronNormalized(double z, double alpha, double out[3]) {
  if (z < 0.0) z = 0.0;
  if (z > std::numeric_limits<double>::max()) z = std::numeric_limits<double>::max();
  if (alpha == 2.0) {
    out[0] = 0.5 * z;
    out[1] = 0.5;
    out[2] = 0.0;
    return;
  }
  if (std::fabs(alpha) < kAlphaZeroGuard) {
    evaluateCauchyLimit(z, out);
    return;
  }
  if (std::isinf(alpha)) {
    if (alpha < 0.0) {  // Welsch: 1 − exp(−z/2)
      const double decay = std::exp(-0.5 * z);
      out[0] = -std::expm1(-0.5 * z);
      out[1] = 0.5 * decay;
      out[2] = -0.25 * decay;
    } else {  // exp(z/2) − 1, saturated
      const double exponent = clampExponent(0.5 * z);
      const double growth = std::exp(exponent);
      out[0] = std::expm1(exponent);
      out[1] = 0.5 * growth;
      out[2] = 0.25 * growth;
    }
    return;
  }
  // General branch. b = |α − 2| is exact for α near 2 (Sterbenz) and never below ~4.4e-16 there.
  const double alpha_minus_two = alpha - 2.0;
  const double b = std::fabs(alpha_minus_two);
  const double log_base = std::log1p(z / b);  // log(z/b + 1) >= 0, may be +inf for enormous z
  const double value_exponent = clampExponent(0.5 * alpha * log_base);
  out[0] = (b / alpha) * std::expm1(value_exponent);
  const double weight_growth = std::exp(clampExponent(0.5 * alpha_minus_two * log_base));
  out[1] = 0.5 * weight_growth;
  const double sign = alpha_minus_two > 0.0 ? 1.0 : -1.0;
  // exp((alpha - 4) L / 2) = exp((alpha - 2) L / 2) / (1 + z / b): one exp fewer. Both exponents are <= 0 for
  // alpha <= 2 (no clamping); above, the clamped form is kept.
  out[2] = alpha <= 2.0 && std::isfinite(log_base)
               ? 0.25 * sign * weight_growth / (1.0 + z / b)
               : 0.25 * sign * std::exp(clampExponent(0.5 * (alpha - 4.0) * log_base));
}

void evaluateBarron(double squared_residual, const BarronParameters& parameters, double out[3]) {
  const double c = parameters.scale;
  const double inverse_c2 = 1.0 / (c * c);
  double normalized[3];
  evaluateBarronNormalized(squared_residual * inverse_c2, parameters.alpha, normalized);
  const double factor = parameters.scaling == BarronScaling::kPaper ? 2.0 : 2.0 * c * c;
  constexpr double kLargest = std::numeric_limits<double>::max();
  out[0] = std::clamp(factor * normalized[0], -kLargest, kLargest);
  out[1] = std::clamp(factor * inverse_c2 * normalized[1], -kLargest, kLargest);
  out[2] = std::clamp(factor * inverse_c2 * inverse_c2 * normalized[2], -kLargest, kLargest);
}

BarronLoss::BarronLoss(const BarronParameters& parameters) { setParameters(parameters); }

void BarronLoss::Evaluate(double squared_residual, double out[3]) const {
  evaluateBarron(squared_residual, parameters_, out);
}

void BarronLoss::setParameters(const BarronParameters& parameters) {
  if (!(parameters.scale > 0.0) || !std::isfinite(parameters.scale)) {
    throw std::invalid_argument("BarronLoss: scale c must be finite and > 0, got " +
                                std::to_string(parameters.scale));
  }
  if (std::isnan(parameters.alpha)) throw std::invalid_argument("BarronLoss: alpha is NaN");
  parameters_ = parameters;
}

}  // namespace rfgo::robust
