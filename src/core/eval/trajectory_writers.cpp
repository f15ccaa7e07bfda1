#include "rfgo/eval/trajectory_writers.h"

#include <iomanip>

#include "csv_fields.h"

namespace rfgo::eval {

using internal::kAttitudeColumns;
using internal::kAttitudeStdColumns;
using internal::kIntegrityColumns;
using internal::kPositionStdColumns;
using internal::kVelocityColumns;
using internal::kVelocityStdColumns;
using internal::positionColumns;

RfgoCsvColumns RfgoCsvColumns::of(const Trajectory& trajectory) {
  RfgoCsvColumns columns;
  for (const TrajectoryPoint& point : trajectory.points) {
    columns.velocity |= point.velocity_enu_m_per_s.has_value();
    columns.attitude |= point.attitude_enu_body.has_value();
    columns.position_std |= point.position_std_enu_m.has_value();
    columns.velocity_std |= point.velocity_std_enu_m_per_s.has_value();
    columns.attitude_std |= point.attitude_std_rad.has_value();
    columns.integrity |= point.position_covariance_east_north_m2.has_value() ||
                         point.horizontal_protection_level_m.has_value();
  }
  columns.extra = trajectory.extra_columns;
  return columns;
}

RfgoCsvStreamWriter::RfgoCsvStreamWriter(std::ostream& stream, RfgoCsvColumns columns,
                                         std::optional<geodesy::Geodetic> enu_origin, int position_decimals)
    : stream_(stream), columns_(std::move(columns)), origin_(enu_origin), position_decimals_(position_decimals) {}

void RfgoCsvStreamWriter::writeHeader(const geodesy::Geodetic& origin) {
  frame_.emplace(origin);
  stream_ << "# rfgo trajectory v1 (docs/formats.md): GPST; velocity and std in local-level ENU; attitude body FLU -> ENU\n";
  stream_ << std::setprecision(12) << std::defaultfloat << "# enu_origin: " << geodesy::radToDeg(origin.latitude_rad)
          << "," << geodesy::radToDeg(origin.longitude_rad) << "," << origin.height_m << "\n";
  std::vector<std::string> header{"gps_week", "gps_tow_s"};
  header.insert(header.end(), positionColumns().begin(), positionColumns().end());
  if (columns_.velocity) header.insert(header.end(), kVelocityColumns.begin(), kVelocityColumns.end());
  if (columns_.attitude) header.insert(header.end(), kAttitudeColumns.begin(), kAttitudeColumns.end());
  if (columns_.position_std) header.insert(header.end(), kPositionStdColumns.begin(), kPositionStdColumns.end());
  if (columns_.velocity_std) header.insert(header.end(), kVelocityStdColumns.begin(), kVelocityStdColumns.end());
  if (columns_.attitude_std) header.insert(header.end(), kAttitudeStdColumns.begin(), kAttitudeStdColumns.end());
  if (columns_.integrity) header.insert(header.end(), kIntegrityColumns.begin(), kIntegrityColumns.end());
  header.insert(header.end(), columns_.extra.begin(), columns_.extra.end());
  for (std::size_t i = 0; i < header.size(); ++i) stream_ << (i ? "," : "") << header[i];
  stream_ << "\n" << std::fixed;
}

void RfgoCsvStreamWriter::finish() {
  if (!frame_) writeHeader(origin_.value_or(geodesy::Geodetic{}));
}

void RfgoCsvStreamWriter::write(const TrajectoryPoint& point) {
  if (!frame_) writeHeader(origin_ ? *origin_ : geodesy::ecefToGeodetic(point.position_ecef_m));
  std::ostream& stream = stream_;
  auto write3 = [&stream](const std::optional<Eigen::Vector3d>& vector, int decimals, double scale) {
    for (int i = 0; i < 3; ++i) {
      stream << ",";
      if (vector) stream << std::setprecision(decimals) << (*vector)[i] * scale;
    }
  };
  const int metres = position_decimals_;
  const geodesy::Geodetic geodetic = geodesy::ecefToGeodetic(point.position_ecef_m);
  const Eigen::Vector3d enu = frame_->ecefToEnu(point.position_ecef_m);
  stream << point.time.gpsWeek() << "," << std::setprecision(6) << point.time.gpsTimeOfWeek() << ","
         << std::setprecision(metres + 6) << geodesy::radToDeg(geodetic.latitude_rad) << ","
         << geodesy::radToDeg(geodetic.longitude_rad) << "," << std::setprecision(metres) << geodetic.height_m;
  for (int i = 0; i < 3; ++i) stream << "," << point.position_ecef_m[i];
  for (int i = 0; i < 3; ++i) stream << "," << enu[i];
  if (columns_.velocity) write3(point.velocity_enu_m_per_s, 4, 1.0);
  if (columns_.attitude) {
    if (point.attitude_enu_body) {
      const Eigen::Quaterniond& q = *point.attitude_enu_body;
      const Eigen::Vector3d euler_deg = rollPitchHeadingFromAttitude(q) * (180.0 / geodesy::kPi);
      stream << std::setprecision(9) << "," << q.w() << "," << q.x() << "," << q.y() << "," << q.z()
             << std::setprecision(5) << "," << euler_deg.x() << "," << euler_deg.y() << "," << euler_deg.z();
    } else {
      stream << ",,,,,,,";
    }
  }
  if (columns_.position_std) write3(point.position_std_enu_m, 4, 1.0);
  if (columns_.velocity_std) write3(point.velocity_std_enu_m_per_s, 4, 1.0);
  if (columns_.attitude_std) write3(point.attitude_std_rad, 5, 180.0 / geodesy::kPi);
  if (columns_.integrity) {
    for (const std::optional<double>* value : {&point.position_covariance_east_north_m2,
                                               &point.horizontal_protection_level_m, &point.vertical_protection_level_m}) {
      stream << ",";
      if (*value && std::isfinite(**value)) stream << std::setprecision(5) << **value;
    }
  }
  for (std::size_t i = 0; i < columns_.extra.size(); ++i) {
    stream << ",";
    if (i < point.extra_values.size() && std::isfinite(point.extra_values[i])) {
      stream << std::setprecision(9) << std::defaultfloat << point.extra_values[i] << std::fixed;
    }
  }
  stream << "\n";
}

TumStreamWriter::TumStreamWriter(std::ostream& stream, const geodesy::Geodetic& enu_origin)
    : stream_(stream), frame_(enu_origin) {
  stream_ << "# timestamp(GPST s) tx ty tz (ENU m) qx qy qz qw (body FLU -> ENU)\n" << std::fixed;
}

void TumStreamWriter::write(const TrajectoryPoint& point) {
  const Eigen::Vector3d enu = frame_.ecefToEnu(point.position_ecef_m);
  const Eigen::Quaterniond q = point.attitude_enu_body.value_or(Eigen::Quaterniond::Identity());
  stream_ << std::setprecision(6) << point.time.gpsSeconds() << " " << std::setprecision(4) << enu.x() << " " << enu.y()
          << " " << enu.z() << " " << std::setprecision(9) << q.x() << " " << q.y() << " " << q.z() << " " << q.w()
          << "\n";
}

}  // namespace rfgo::eval
