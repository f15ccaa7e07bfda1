#pragma once
/// @file mounting_detection.h
/// The IMU mounting (imu_to_body_rotation: f_body = R f_sensor, body forward-left-up) from the data
/// (estimator_options.h: MountingDetectionOptions), with the time-offset correction found:
/// - up: the sensor-frame mean specific force over the unaccelerated GNSS intervals (gravity, at rest or at a
///   constant velocity), normalised; this gives roll and pitch;
/// - forward: in the sensor's level plane (basis e1, e2 = up x e1, e1 the sensor x axis, or y when x is near
///   the vertical, made level), the IMU's horizontal specific force h = (x, y) of an accelerated interval must
///   equal the GNSS acceleration (along, across the course): (along + i across) = (x + i y) e^{-i psi}, so
///   psi = arg sum (x + i y) conj(along + i across), and forward = cos psi e1 + sin psi e2.
/// Then R has the rows forward, up x forward, up.

#include <Eigen/Core>

#include <string>

#include "rfgo/estimator/calibration_record.h"
#include "rfgo/estimator/estimator_options.h"

namespace rfgo::estimator {

struct MountingDetectionResult {
  bool found = false;
  std::string reason;                  ///< why not found
  Eigen::Matrix3d imu_to_body_rotation = Eigen::Matrix3d::Identity();
  int unaccelerated_intervals = 0, accelerated_intervals = 0;
  double coherence = 0.0;              ///< |sum of the phasors| / sum of their magnitudes
};

/// The mounting from `record`, with GNSS time = record time + correction_s.
MountingDetectionResult detectMounting(const CalibrationRecord& record, double correction_s,
                                       const TimeOffsetAcquisitionOptions& interval_options,
                                       const MountingDetectionOptions& options);

/// The angle of the rotation a b^T [deg].
double rotationDifferenceDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);
/// R = Rz(yaw) Ry(pitch) Rx(roll) as [roll, pitch, yaw] in degrees (imu_to_body_rpy_deg).
Eigen::Vector3d rollPitchYawDeg(const Eigen::Matrix3d& rotation);

}  // namespace rfgo::estimator
