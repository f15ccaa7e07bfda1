#include "rfgo/estimator/measurement_gate.h"

#include <cmath>
#include <limits>
#include <string>

#include "measurement_conversion.h"
#include "upper_median.h"
#include "rfgo/gnss/observation_model.h"
#include "rfgo/gnss/spp.h"
#include "rfgo/common/number_text.h"

namespace rfgo::estimator {
namespace {

using ClockArray = std::array<double, gnss::kConstellationCount>;

SatelliteResidualReport reportOf(const gnss::PreparedMeasurement& m) {
  SatelliteResidualReport report;
  report.satellite = m.satellite;
  report.signal_code = m.signal_code;
  report.elevation_rad = m.elevation_rad;
  report.azimuth_rad = m.azimuth_rad;
  report.cn0_dbhz = m.cn0_dbhz;
  if (!m.usable) {
    report.usage = internal::usageFromRejection(m.rejection);
    report.reason = gnss::measurementRejectionText(m.rejection);
  }
  return report;
}

// The innovation steps per clock (upper median), after a shared-clock jump and the restarts.
ClockArray warmStartClocks(const std::array<std::vector<double>, gnss::kConstellationCount>& innovations,
                           const ClockContinuity& continuity, const MeasurementGateOptions& options,
                           ClockArray* clock_bias_m, MeasurementGateResult* result) {
  ClockArray step{};
  std::vector<double> continued_steps;
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    if (innovations[s].empty()) continue;
    step[s] = internal::upperMedian(innovations[s]);
    if (continuity.continued[s]) continued_steps.push_back(step[s]);
  }
  const double jump_m = continued_steps.empty() ? 0.0 : internal::upperMedian(continued_steps);
  if (continuity.shared_reference >= 0 && options.detect_clock_jumps && std::abs(jump_m) > options.clock_jump_threshold_m) {
    // One receiver clock: a jump moves every constellation's bias alike.
    for (int s = 0; s < gnss::kConstellationCount; ++s) {
      (*clock_bias_m)[s] += jump_m;
      step[s] -= jump_m;
    }
    result->shared_clock_jump_m = jump_m;
    result->shared_clock_jumped = true;
  }
  for (int s = 0; s < gnss::kConstellationCount; ++s) {
    if (innovations[s].empty()) continue;
    const bool jumped = continuity.shared_reference < 0 && options.detect_clock_jumps &&
                        std::abs(step[s]) > options.clock_jump_threshold_m;
    if (jumped || !continuity.continued[s]) {
      result->clock_restarted[s] = true;
      (*clock_bias_m)[s] += step[s];
      step[s] = 0.0;
    }
  }
  return step;
}

}  // namespace

MeasurementGateOptions measurementGateOptions(const EstimatorOptions& options) {
  MeasurementGateOptions gate;
  gate.gross_error_threshold_m = options.health.gross_error_threshold_m;
  gate.clock_jump_threshold_m = options.health.clock_jump_threshold_m;
  gate.use_doppler = options.use_doppler;
  gate.qzss_shares_gps_clock = options.spp.qzss_shares_gps_clock;
  return gate;
}

MeasurementGateResult gateMeasurements(const std::vector<gnss::PreparedMeasurement>& prepared,
                                       const Eigen::Vector3d& antenna_ecef_m, const ClockContinuity& continuity,
                                       const MeasurementGateOptions& options, ClockArray* clock_bias_m,
                                       std::vector<SatelliteResidualReport>* reports) {
  MeasurementGateResult result;
  std::array<std::vector<double>, gnss::kConstellationCount> innovations;
  std::vector<GatedMeasurement> candidates;
  for (const gnss::PreparedMeasurement& m : prepared) {
    reports->push_back(reportOf(m));
    if (!m.usable) continue;
    GatedMeasurement candidate{internal::toGnssMeasurement(m),
                               gnss::receiverClockIndex(m.satellite.constellation, options.qzss_shares_gps_clock),
                               reports->size() - 1};
    GnssMeasurement& measurement = candidate.measurement;
    if (!options.use_doppler) measurement.corrected_range_rate_m_per_s = std::numeric_limits<double>::quiet_NaN();
    const double range = gnss::modelledRangeM(measurement.satellite_position_ecef_m, antenna_ecef_m);
    if (!std::isfinite(measurement.corrected_pseudorange_m - range)) {
      reports->back().usage = SignalUsage::kRejected;
      reports->back().reason = "non-finite pseudorange or satellite position";
      continue;
    }
    innovations[candidate.clock_index].push_back(measurement.corrected_pseudorange_m - range -
                                                 (*clock_bias_m)[candidate.clock_index]);
    candidates.push_back(std::move(candidate));
  }
  const ClockArray step = warmStartClocks(innovations, continuity, options, clock_bias_m, &result);
  for (GatedMeasurement& candidate : candidates) {
    const GnssMeasurement& measurement = candidate.measurement;
    const int s = candidate.clock_index;
    const double range = gnss::modelledRangeM(measurement.satellite_position_ecef_m, antenna_ecef_m);
    const double innovation = measurement.corrected_pseudorange_m - range - (*clock_bias_m)[s];
    if (std::abs(innovation - step[s]) > options.gross_error_threshold_m) {
      SatelliteResidualReport& report = (*reports)[candidate.report_index];
      report.usage = SignalUsage::kRejected;
      report.reason = "gross error of " + numberText(innovation - step[s], 1) + " m at the prediction";
      continue;
    }
    result.accepted.push_back(std::move(candidate));
  }
  return result;
}

}  // namespace rfgo::estimator
