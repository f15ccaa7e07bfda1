#include "rfgo/estimator/startup_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "rfgo/common/geodesy.h"
#include "rfgo/gnss/spp.h"

namespace rfgo::estimator {

std::string timeOffsetAcquisitionStateName(TimeOffsetAcquisitionState state) {
  switch (state) {
    case TimeOffsetAcquisitionState::kOff: return "off";
    case TimeOffsetAcquisitionState::kSearching: return "searching";
    case TimeOffsetAcquisitionState::kApplied: return "applied";
    case TimeOffsetAcquisitionState::kConfirmed: return "confirmed";
    case TimeOffsetAcquisitionState::kKeptConfigured: return "kept configured";
  }
  return "?";
}

namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char text[256];
  std::snprintf(text, sizeof(text), pattern, a, b, c, d);
  return text;
}

std::string rpyText(const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d rpy = rollPitchYawDeg(rotation);
  return format("[%.1f, %.1f, %.1f]", rpy.x(), rpy.y(), rpy.z());
}

}  // namespace

StartupCalibration::StartupCalibration(const EstimatorOptions& options)
    : options_(options), offset_std_s_(std::numeric_limits<double>::quiet_NaN()) {
  applied_.imu_time_offset_s = options.imu_time_offset_s;
  applied_.imu_to_body_rotation = options.imu_to_body_rotation;
  if (options.time_offset_acquisition.enabled) {
    searching_uncertainty_s_ = options.time_offset_acquisition.searching_offset_std_s;
    offset_searching_ = true;
    offset_state_ = TimeOffsetAcquisitionState::kSearching;
    offset_text_ = "searching";
  }
  mounting_decided_ = !options.mounting.enabled;
  if (options.mounting.enabled) mounting_text_ = "checking";
}

bool StartupCalibration::recording() const {
  return offset_searching_ || !mounting_decided_;
}

void StartupCalibration::addImu(const imu::ImuSample& sample) {
  if (!recording()) return;
  record_.addImu(sample.time_s + options_.imu_time_offset_s, sample.angular_rate_rad_per_s, sample.specific_force_m_per_s2);
}

void StartupCalibration::addEpoch(const gnss::ObservationEpoch& epoch, const gnss::EphemerisStore& ephemerides) {
  if (!recording()) return;
  const gnss::SppSolution fix =
      gnss::solveSpp(epoch, ephemerides, options_.spp, last_fix_ecef_m_ ? &*last_fix_ecef_m_ : nullptr);
  if (!fix.valid || !fix.velocity_valid) return;
  last_fix_ecef_m_ = fix.position_ecef_m;
  const geodesy::Geodetic where = geodesy::ecefToGeodetic(fix.position_ecef_m);
  const Eigen::Matrix3d to_enu = geodesy::ecefToEnuRotation(where.latitude_rad, where.longitude_rad);
  const Eigen::Matrix3d covariance_enu = to_enu * fix.velocity_covariance_ecef_m2_per_s2 * to_enu.transpose();
  GnssVelocitySample velocity;
  velocity.time_s = epoch.time.gpsSeconds();
  velocity.velocity_enu_m_per_s = to_enu * fix.velocity_ecef_m_per_s;
  velocity.horizontal_std_m_per_s = std::sqrt(std::max(covariance_enu(0, 0), covariance_enu(1, 1)));
  record_.addVelocity(velocity);
}

std::optional<CalibrationChange> StartupCalibration::evaluate() {
  if (!recording() || record_.velocityCount() == 0) return std::nullopt;
  const double now_s = record_.lastVelocityTime();
  if (next_evaluation_s_ < -1e299) next_evaluation_s_ = now_s + options_.time_offset_acquisition.evaluation_period_s;
  if (now_s < next_evaluation_s_) return std::nullopt;
  next_evaluation_s_ = now_s + options_.time_offset_acquisition.evaluation_period_s;
  const bool final = now_s - record_.firstVelocityTime() >= options_.time_offset_acquisition.maximum_duration_s;
  const double previous_offset_s = applied_.imu_time_offset_s;
  // The IMU the sequencer is sure to have had when it released the newest epoch: up to its time + imu_lead_s
  // with the offset in use, in the record's time (the configured offset).
  record_.setImuHorizon(now_s + options_.sequencer.imu_lead_s + options_.imu_time_offset_s - applied_.imu_time_offset_s);
  if (offset_searching_) decideOffset(searchTimeOffset(record_, options_.time_offset_acquisition), final);
  const bool offset_found = offset_state_ == TimeOffsetAcquisitionState::kApplied ||
                            offset_state_ == TimeOffsetAcquisitionState::kConfirmed || !offset_searching_;
  const bool mounting_changed = offset_found && !mounting_decided_ && decideMounting(final);
  if (!recording()) record_.clear();
  if (applied_.imu_time_offset_s != previous_offset_s || mounting_changed) return applied_;
  return std::nullopt;
}

void StartupCalibration::decideOffset(const TimeOffsetSearchResult& search, bool final) {
  const TimeOffsetAcquisitionOptions& o = options_.time_offset_acquisition;
  const std::string found = format("correction %+.3f s +- %.3f s, %.0f%% of the GNSS signal explained", search.correction_s,
                                   search.std_s, 100.0 * search.explained_fraction);
  offset_searching_ = !final;
  const bool unique_minimum = search.verdict == TimeOffsetSearchVerdict::kUncertain ||
                              search.verdict == TimeOffsetSearchVerdict::kFlat;
  if (unique_minimum && std::isfinite(search.std_s)) {
    searching_uncertainty_s_ = std::min(o.searching_offset_std_s, std::hypot(search.correction_s, search.std_s));
  }
  if (search.verdict != TimeOffsetSearchVerdict::kFound) {
    std::string why = timeOffsetSearchVerdictName(search.verdict);
    if (search.verdict == TimeOffsetSearchVerdict::kInconsistent) {
      why += format(" (gyro alone %+.3f s +- %.3f s, accelerometer alone %+.3f s +- %.3f s)", search.course_rate_correction_s,
                    search.course_rate_std_s, search.acceleration_correction_s, search.acceleration_std_s);
    }
    const std::string detail = why + (search.verdict == TimeOffsetSearchVerdict::kNoMotion ? "" : " (" + found + ")");
    if (search.verdict == TimeOffsetSearchVerdict::kInconsistent && offset_state_ == TimeOffsetAcquisitionState::kApplied) {
      // What was applied rested on evidence the two channels no longer share: back to the configured offset,
      // for good (no one offset fits this IMU).
      offset_text_ = format("kept the configured offset (%.3f s withdrawn): ", applied_.imu_time_offset_s) + detail;
      applied_.imu_time_offset_s = options_.imu_time_offset_s;
      offset_std_s_ = std::numeric_limits<double>::quiet_NaN();
      offset_state_ = TimeOffsetAcquisitionState::kKeptConfigured;
      offset_searching_ = false;
      return;
    }
    if (offset_state_ == TimeOffsetAcquisitionState::kSearching || offset_state_ == TimeOffsetAcquisitionState::kKeptConfigured) {
      offset_text_ = (final ? "kept the configured offset: " : "searching: ") + detail;
      if (final) offset_state_ = TimeOffsetAcquisitionState::kKeptConfigured;
    } else {
      offset_text_ = offset_decision_ + (final ? "; not refined: " : "; refining: ") + detail;
    }
    return;
  }
  offset_std_s_ = search.std_s;
  if (search.std_s <= o.maximum_std_s) offset_searching_ = false;
  const double applied_correction_s = applied_.imu_time_offset_s - options_.imu_time_offset_s;
  if (std::abs(search.correction_s - applied_correction_s) > o.significance_sigmas * search.std_s) {
    applied_.imu_time_offset_s = options_.imu_time_offset_s + search.correction_s;
  }
  const bool changed = applied_.imu_time_offset_s != options_.imu_time_offset_s;
  offset_state_ = changed ? TimeOffsetAcquisitionState::kApplied : TimeOffsetAcquisitionState::kConfirmed;
  offset_decision_ = changed ? format("acquired imu.time_offset_s %.3f s (applied); ", applied_.imu_time_offset_s) + found
                             : "confirmed the configured offset: " + found;
  offset_text_ = offset_decision_ + (offset_searching_ ? "; refining" : "");
}

bool StartupCalibration::decideMounting(bool final) {
  const MountingDetectionResult result =
      detectMounting(record_, applied_.imu_time_offset_s - options_.imu_time_offset_s, options_.time_offset_acquisition,
                     options_.mounting);
  if (!result.found) {
    mounting_text_ = (final ? "not determined: " : "checking: ") + result.reason;
    mounting_decided_ = final;
    return false;
  }
  mounting_decided_ = true;
  mounting_found_ = result.imu_to_body_rotation;
  const double difference_deg = rotationDifferenceDeg(result.imu_to_body_rotation, options_.imu_to_body_rotation);
  const std::string line = "imu_to_body_rpy_deg: " + rpyText(result.imu_to_body_rotation) +
                           format(" (%.1f deg from the configured; coherence %.2f)", difference_deg, result.coherence);
  if (difference_deg <= options_.mounting.difference_threshold_deg) {
    mounting_text_ = "confirmed: " + line;
    return false;
  }
  if (!options_.mounting.estimate) {
    mounting_text_ = "wrong, configured " + rpyText(options_.imu_to_body_rotation) + "; found " + line +
                     ": set it, or imu.mounting.estimate: true";
    return false;
  }
  applied_.imu_to_body_rotation = result.imu_to_body_rotation;
  mounting_text_ = "applied: " + line;
  return true;
}

double StartupCalibration::offsetUncertainty() const {
  return offset_state_ == TimeOffsetAcquisitionState::kSearching ? searching_uncertainty_s_ : 0.0;
}

void StartupCalibration::annotate(EpochSolution* solution) const {
  if (!solution->imu_time_offset_estimated) solution->imu_time_offset_s = applied_.imu_time_offset_s;
  solution->imu_time_offset_std_s = offset_std_s_;
  solution->time_offset_acquisition_state = offset_state_;
  solution->time_offset_acquisition = offset_text_;
  solution->imu_mounting = mounting_text_;
}

}  // namespace rfgo::estimator
