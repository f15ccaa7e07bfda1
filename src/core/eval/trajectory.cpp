#include "rfgo/eval/trajectory.h"

#include <algorithm>
#include <cmath>

namespace rfgo::eval {
namespace {

Eigen::Matrix3d enuFromNed() {
  Eigen::Matrix3d rotation;
  rotation << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return rotation;
}

/// Axes forward-left-up -> forward-right-down (its own inverse): the Euler angles are defined on FRD.
Eigen::Matrix3d frdFromFlu() { return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal(); }

}  // namespace

Eigen::Vector3d rollPitchHeadingFromAttitude(const Eigen::Quaterniond& attitude_enu_body) {
  const Eigen::Matrix3d ned_from_body = enuFromNed().transpose() * attitude_enu_body.toRotationMatrix() * frdFromFlu();
  const double pitch = std::asin(std::clamp(-ned_from_body(2, 0), -1.0, 1.0));
  const double roll = std::atan2(ned_from_body(2, 1), ned_from_body(2, 2));
  const double heading = std::atan2(ned_from_body(1, 0), ned_from_body(0, 0));
  return Eigen::Vector3d(roll, pitch, heading);
}

Eigen::Quaterniond attitudeFromRollPitchHeading(double roll_rad, double pitch_rad, double heading_rad) {
  const Eigen::Matrix3d ned_from_body =
      (Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return Eigen::Quaterniond(enuFromNed() * ned_from_body * frdFromFlu()).normalized();
}

}  // namespace rfgo::eval
