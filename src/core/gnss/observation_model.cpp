#include "rfgo/gnss/observation_model.h"

#include "rfgo/common/geodesy.h"
#include "rfgo/gnss/gnss_constants.h"

namespace rfgo::gnss {
namespace {
constexpr double kOmegaOverC = geodesy::Wgs84::kEarthRotationRateRadPerS / kSpeedOfLightMPerS;  // [1/m]
}  // namespace

double sagnacCorrectionM(const Eigen::Vector3d& satellite, const Eigen::Vector3d& receiver) {
  return kOmegaOverC * (satellite.x() * receiver.y() - satellite.y() * receiver.x());
}

double modelledRangeM(const Eigen::Vector3d& satellite, const Eigen::Vector3d& receiver,
                      Eigen::Vector3d* gradient_receiver_position) {
  const Eigen::Vector3d difference = satellite - receiver;
  const double distance = difference.norm();
  if (gradient_receiver_position) {
    *gradient_receiver_position =
        -difference / distance + kOmegaOverC * Eigen::Vector3d(-satellite.y(), satellite.x(), 0.0);
  }
  return distance + sagnacCorrectionM(satellite, receiver);
}

double signalFlightTimeS(const Eigen::Vector3d& satellite, const Eigen::Vector3d& receiver) {
  return modelledRangeM(satellite, receiver) / kSpeedOfLightMPerS;
}

double modelledRangeRateMPerS(const Eigen::Vector3d& s, const Eigen::Vector3d& sv, const Eigen::Vector3d& r,
                              const Eigen::Vector3d& rv, Eigen::Vector3d* gradient_receiver_position,
                              Eigen::Vector3d* gradient_receiver_velocity, SagnacRateForm form) {
  const Eigen::Vector3d difference = s - r;
  const double distance = difference.norm();
  const Eigen::Vector3d unit = difference / distance;
  const Eigen::Vector3d relative_velocity = sv - rv;
  // kRtklib243 is the negative of the derivative's Sagnac rate.
  const double sign = form == SagnacRateForm::kTimeDerivative ? 1.0 : -1.0;
  const double sagnac_rate = sign * kOmegaOverC * (sv.x() * r.y() + s.x() * rv.y() - sv.y() * r.x() - s.y() * rv.x());
  if (gradient_receiver_position) {
    *gradient_receiver_position = -(relative_velocity - unit * unit.dot(relative_velocity)) / distance +
                                  sign * kOmegaOverC * Eigen::Vector3d(-sv.y(), sv.x(), 0.0);
  }
  if (gradient_receiver_velocity) {
    *gradient_receiver_velocity = -unit + sign * kOmegaOverC * Eigen::Vector3d(-s.y(), s.x(), 0.0);
  }
  return unit.dot(relative_velocity) + sagnac_rate;
}

double correctedPseudorangeM(double pseudorange_m, double satellite_clock_s, double ionosphere_delay_m,
                             double troposphere_delay_m) {
  return pseudorange_m + kSpeedOfLightMPerS * satellite_clock_s - ionosphere_delay_m - troposphere_delay_m;
}

double correctedCarrierPhaseM(double phase_cycles, double frequency_hz, double satellite_clock_s,
                              double ionosphere_delay_m, double troposphere_delay_m) {
  return kSpeedOfLightMPerS / frequency_hz * phase_cycles + kSpeedOfLightMPerS * satellite_clock_s + ionosphere_delay_m -
         troposphere_delay_m;
}

double rangeRateFromDopplerMPerS(double doppler_hz, double frequency_hz) {
  return -kSpeedOfLightMPerS * doppler_hz / frequency_hz;
}

double dopplerFromRangeRateHz(double range_rate_m_per_s, double frequency_hz) {
  return -range_rate_m_per_s * frequency_hz / kSpeedOfLightMPerS;
}

double correctedRangeRateMPerS(double doppler_hz, double frequency_hz, double satellite_clock_drift_s_per_s) {
  return rangeRateFromDopplerMPerS(doppler_hz, frequency_hz) + kSpeedOfLightMPerS * satellite_clock_drift_s_per_s;
}

}  // namespace rfgo::gnss
