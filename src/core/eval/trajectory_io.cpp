#include "rfgo/eval/trajectory_io.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "csv_fields.h"

namespace rfgo::eval {
namespace {

using internal::isCommentOrBlank;
using internal::parseNumber;
using internal::splitFields;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::ifstream openOrThrow(const std::string& path) {
  std::ifstream stream(path);
  if (!stream) throw InputError({path, 0, "", "cannot open trajectory file"});
  return stream;
}

void throwIfEmpty(const Trajectory& trajectory, const std::string& path) {
  if (trajectory.points.empty()) throw InputError({path, 0, "", "no usable trajectory row"});
}

/// Parses "# enu_origin: lat_deg,lon_deg,height_m" comment lines.
bool parseOriginComment(const std::string& line, geodesy::Geodetic* origin) {
  const auto key = line.find("enu_origin");
  if (key == std::string::npos) return false;
  const auto colon = line.find_first_of(":=", key);
  if (colon == std::string::npos) return false;
  const std::vector<std::string> fields = splitFields(line.substr(colon + 1), ", \t");
  double values[3];
  if (fields.size() < 3) return false;
  for (int i = 0; i < 3; ++i) {
    if (!parseNumber(fields[static_cast<std::size_t>(i)], &values[i])) return false;
  }
  origin->latitude_rad = geodesy::degToRad(values[0]);
  origin->longitude_rad = geodesy::degToRad(values[1]);
  origin->height_m = values[2];
  return true;
}

/// The columns written and read, in order (extras follow).
const std::vector<std::string>& positionColumns() {
  static const std::vector<std::string> names{"lat_deg", "lon_deg", "height_m", "ecef_x_m", "ecef_y_m", "ecef_z_m",
                                              "east_m", "north_m", "up_m"};
  return names;
}
const std::vector<std::string> kVelocityColumns{"vel_east_m_per_s", "vel_north_m_per_s", "vel_up_m_per_s"};
const std::vector<std::string> kAttitudeColumns{"qw", "qx", "qy", "qz", "roll_deg", "pitch_deg", "heading_deg"};
const std::vector<std::string> kPositionStdColumns{"std_east_m", "std_north_m", "std_up_m"};
const std::vector<std::string> kVelocityStdColumns{"std_vel_east_m_per_s", "std_vel_north_m_per_s", "std_vel_up_m_per_s"};
const std::vector<std::string> kAttitudeStdColumns{"std_roll_deg", "std_pitch_deg", "std_heading_deg"};

}  // namespace

Trajectory readRfgoTrajectoryCsv(const std::string& path, InputReport* report) {
  std::ifstream stream = openOrThrow(path);
  Trajectory trajectory;
  trajectory.name = path;
  std::map<std::string, std::size_t> column;
  std::vector<std::string> header;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(stream, line)) {
    ++line_number;
    if (isCommentOrBlank(line)) {
      geodesy::Geodetic origin;
      if (parseOriginComment(line, &origin)) trajectory.enu_origin = origin;
      continue;
    }
    const std::vector<std::string> fields = splitFields(line, ",");
    if (header.empty()) {
      header = fields;
      for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
      if (!column.count("gps_week") || !column.count("gps_tow_s")) {
        throw InputError({path, line_number, "header", "needs the columns gps_week and gps_tow_s"});
      }
      static const std::vector<std::string> known = [] {
        std::vector<std::string> all = positionColumns();
        for (const auto* group : {&kVelocityColumns, &kAttitudeColumns, &kPositionStdColumns, &kVelocityStdColumns,
                                  &kAttitudeStdColumns}) {
          all.insert(all.end(), group->begin(), group->end());
        }
        all.push_back("gps_week");
        all.push_back("gps_tow_s");
        return all;
      }();
      for (const std::string& name : header) {
        if (std::find(known.begin(), known.end(), name) == known.end()) trajectory.extra_columns.push_back(name);
      }
      continue;
    }
    auto value = [&](const std::string& name) {
      const auto found = column.find(name);
      double number = kNan;
      if (found == column.end() || found->second >= fields.size()) return kNan;
      if (!parseNumber(fields[found->second], &number)) return kNan;
      return number;
    };
    auto vector3 = [&](const std::vector<std::string>& names, std::size_t first) {
      return Eigen::Vector3d(value(names[first]), value(names[first + 1]), value(names[first + 2]));
    };
    auto reject = [&](const std::string& field, const std::string& message) {
      report->add({path, line_number, field, message});
      ++report->skipped_records;
    };
    const double week = value("gps_week");
    const double tow = value("gps_tow_s");
    if (!std::isfinite(week) || !std::isfinite(tow)) {
      reject("gps_week/gps_tow_s", "missing or malformed time");
      continue;
    }
    TrajectoryPoint point;
    point.time = gnss::GnssTime::fromGpsWeekSeconds(static_cast<int>(week), tow);
    const Eigen::Vector3d ecef = vector3(positionColumns(), 3);
    const Eigen::Vector3d geodetic = vector3(positionColumns(), 0);
    const Eigen::Vector3d enu = vector3(positionColumns(), 6);
    if (ecef.allFinite()) {
      point.position_ecef_m = ecef;
    } else if (geodetic.allFinite()) {
      point.position_ecef_m = geodesy::geodeticToEcef(
          {geodesy::degToRad(geodetic.x()), geodesy::degToRad(geodetic.y()), geodetic.z()});
    } else if (enu.allFinite() && trajectory.enu_origin) {
      point.position_ecef_m = geodesy::LocalEnuFrame(*trajectory.enu_origin).enuToEcef(enu);
    } else {
      reject("position", "no complete ECEF, lat/lon/height or east/north/up (with enu_origin) position");
      continue;
    }
    if (const Eigen::Vector3d velocity = vector3(kVelocityColumns, 0); velocity.allFinite()) {
      point.velocity_enu_m_per_s = velocity;
    }
    const Eigen::Vector4d quaternion(value("qw"), value("qx"), value("qy"), value("qz"));
    const Eigen::Vector3d euler_deg = vector3(kAttitudeColumns, 4);
    if (quaternion.allFinite() && quaternion.norm() > 0.5) {
      point.attitude_enu_body = Eigen::Quaterniond(quaternion[0], quaternion[1], quaternion[2], quaternion[3]).normalized();
    } else if (euler_deg.allFinite()) {
      point.attitude_enu_body = attitudeFromRollPitchHeading(geodesy::degToRad(euler_deg.x()),
                                                             geodesy::degToRad(euler_deg.y()),
                                                             geodesy::degToRad(euler_deg.z()));
    }
    if (const Eigen::Vector3d std_m = vector3(kPositionStdColumns, 0); std_m.allFinite()) point.position_std_enu_m = std_m;
    if (const Eigen::Vector3d std_v = vector3(kVelocityStdColumns, 0); std_v.allFinite()) {
      point.velocity_std_enu_m_per_s = std_v;
    }
    if (const Eigen::Vector3d std_deg = vector3(kAttitudeStdColumns, 0); std_deg.allFinite()) {
      point.attitude_std_rad = std_deg * (geodesy::kPi / 180.0);
    }
    for (const std::string& name : trajectory.extra_columns) point.extra_values.push_back(value(name));
    if (!trajectory.points.empty() && point.time <= trajectory.points.back().time) {
      reject("gps_tow_s", "time not after the previous row");
      continue;
    }
    trajectory.points.push_back(std::move(point));
  }
  throwIfEmpty(trajectory, path);
  return trajectory;
}

void writeRfgoTrajectoryCsv(const std::string& path, const Trajectory& trajectory, const RfgoCsvWriteOptions& options) {
  std::ofstream stream(path);
  if (!stream) throw InputError({path, 0, "", "cannot write trajectory file"});
  writeRfgoTrajectoryCsv(stream, trajectory, options);
}

void writeRfgoTrajectoryCsv(std::ostream& stream, const Trajectory& trajectory, const RfgoCsvWriteOptions& options) {
  bool has_velocity = false, has_attitude = false, has_position_std = false, has_velocity_std = false,
       has_attitude_std = false;
  for (const TrajectoryPoint& point : trajectory.points) {
    has_velocity |= point.velocity_enu_m_per_s.has_value();
    has_attitude |= point.attitude_enu_body.has_value();
    has_position_std |= point.position_std_enu_m.has_value();
    has_velocity_std |= point.velocity_std_enu_m_per_s.has_value();
    has_attitude_std |= point.attitude_std_rad.has_value();
  }
  geodesy::Geodetic origin;
  if (options.enu_origin) {
    origin = *options.enu_origin;
  } else if (trajectory.enu_origin) {
    origin = *trajectory.enu_origin;
  } else if (!trajectory.points.empty()) {
    origin = geodesy::ecefToGeodetic(trajectory.points.front().position_ecef_m);
  }
  const geodesy::LocalEnuFrame frame(origin);
  stream << "# rfgo trajectory v1 (docs/formats.md): GPST; velocity and std in local-level ENU; attitude body FLU -> ENU\n";
  stream << std::setprecision(12) << "# enu_origin: " << geodesy::radToDeg(origin.latitude_rad) << ","
         << geodesy::radToDeg(origin.longitude_rad) << "," << origin.height_m << "\n";
  std::vector<std::string> header{"gps_week", "gps_tow_s"};
  header.insert(header.end(), positionColumns().begin(), positionColumns().end());
  if (has_velocity) header.insert(header.end(), kVelocityColumns.begin(), kVelocityColumns.end());
  if (has_attitude) header.insert(header.end(), kAttitudeColumns.begin(), kAttitudeColumns.end());
  if (has_position_std) header.insert(header.end(), kPositionStdColumns.begin(), kPositionStdColumns.end());
  if (has_velocity_std) header.insert(header.end(), kVelocityStdColumns.begin(), kVelocityStdColumns.end());
  if (has_attitude_std) header.insert(header.end(), kAttitudeStdColumns.begin(), kAttitudeStdColumns.end());
  header.insert(header.end(), trajectory.extra_columns.begin(), trajectory.extra_columns.end());
  for (std::size_t i = 0; i < header.size(); ++i) stream << (i ? "," : "") << header[i];
  stream << "\n" << std::fixed;
  const int metres = options.position_decimals;
  auto write3 = [&stream](const std::optional<Eigen::Vector3d>& vector, int decimals, double scale) {
    for (int i = 0; i < 3; ++i) {
      stream << ",";
      if (vector) stream << std::setprecision(decimals) << (*vector)[i] * scale;
    }
  };
  for (const TrajectoryPoint& point : trajectory.points) {
    const geodesy::Geodetic geodetic = geodesy::ecefToGeodetic(point.position_ecef_m);
    const Eigen::Vector3d enu = frame.ecefToEnu(point.position_ecef_m);
    stream << point.time.gpsWeek() << "," << std::setprecision(6) << point.time.gpsTimeOfWeek() << ","
           << std::setprecision(metres + 6) << geodesy::radToDeg(geodetic.latitude_rad) << ","
           << geodesy::radToDeg(geodetic.longitude_rad) << "," << std::setprecision(metres) << geodetic.height_m;
    for (int i = 0; i < 3; ++i) stream << "," << point.position_ecef_m[i];
    for (int i = 0; i < 3; ++i) stream << "," << enu[i];
    if (has_velocity) write3(point.velocity_enu_m_per_s, 4, 1.0);
    if (has_attitude) {
      if (point.attitude_enu_body) {
        const Eigen::Quaterniond& q = *point.attitude_enu_body;
        const Eigen::Vector3d euler_deg = rollPitchHeadingFromAttitude(q) * (180.0 / geodesy::kPi);
        stream << std::setprecision(9) << "," << q.w() << "," << q.x() << "," << q.y() << "," << q.z()
               << std::setprecision(5) << "," << euler_deg.x() << "," << euler_deg.y() << "," << euler_deg.z();
      } else {
        stream << ",,,,,,,";
      }
    }
    if (has_position_std) write3(point.position_std_enu_m, 4, 1.0);
    if (has_velocity_std) write3(point.velocity_std_enu_m_per_s, 4, 1.0);
    if (has_attitude_std) write3(point.attitude_std_rad, 5, 180.0 / geodesy::kPi);
    for (std::size_t i = 0; i < trajectory.extra_columns.size(); ++i) {
      stream << ",";
      if (i < point.extra_values.size() && std::isfinite(point.extra_values[i])) {
        stream << std::setprecision(9) << std::defaultfloat << point.extra_values[i] << std::fixed;
      }
    }
    stream << "\n";
  }
}

Trajectory readTumTrajectory(const std::string& path, const TumReadOptions& options, InputReport* report) {
  std::ifstream stream = openOrThrow(path);
  Trajectory trajectory;
  trajectory.name = path;
  trajectory.enu_origin = options.enu_origin;
  const geodesy::LocalEnuFrame frame(options.enu_origin);
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(stream, line)) {
    ++line_number;
    if (isCommentOrBlank(line)) continue;
    const std::vector<std::string> fields = splitFields(line, " \t,");
    double values[8];
    bool ok = fields.size() >= 8;
    for (int i = 0; ok && i < 8; ++i) ok = parseNumber(fields[static_cast<std::size_t>(i)], &values[i]) && std::isfinite(values[i]);
    if (!ok) {
      report->add({path, line_number, "row", "expected 8 numbers: timestamp tx ty tz qx qy qz qw"});
      ++report->skipped_records;
      continue;
    }
    TrajectoryPoint point;
    point.time = gnss::GnssTime::fromGpsSeconds(values[0] + options.time_offset_s);
    point.position_ecef_m = frame.enuToEcef(Eigen::Vector3d(values[1], values[2], values[3]));
    const Eigen::Quaterniond q(values[7], values[4], values[5], values[6]);
    if (q.norm() > 0.5) point.attitude_enu_body = q.normalized();
    if (!trajectory.points.empty() && point.time <= trajectory.points.back().time) {
      report->add({path, line_number, "timestamp", "time not after the previous row"});
      ++report->skipped_records;
      continue;
    }
    trajectory.points.push_back(std::move(point));
  }
  throwIfEmpty(trajectory, path);
  return trajectory;
}

void writeTumTrajectory(const std::string& path, const Trajectory& trajectory, const geodesy::Geodetic& enu_origin) {
  std::ofstream stream(path);
  if (!stream) throw InputError({path, 0, "", "cannot write TUM file"});
  const geodesy::LocalEnuFrame frame(enu_origin);
  stream << "# timestamp(GPST s) tx ty tz (ENU m) qx qy qz qw (body FLU -> ENU)\n" << std::fixed;
  for (const TrajectoryPoint& point : trajectory.points) {
    const Eigen::Vector3d enu = frame.ecefToEnu(point.position_ecef_m);
    const Eigen::Quaterniond q = point.attitude_enu_body.value_or(Eigen::Quaterniond::Identity());
    stream << std::setprecision(6) << point.time.gpsSeconds() << " " << std::setprecision(4) << enu.x() << " "
           << enu.y() << " " << enu.z() << " " << std::setprecision(9) << q.x() << " " << q.y() << " " << q.z()
           << " " << q.w() << "\n";
  }
}

Trajectory readSpanCsv(const std::string& path, InputReport* report) {
  std::ifstream stream = openOrThrow(path);
  Trajectory trajectory;
  trajectory.name = path;
  std::string line;
  std::size_t line_number = 0;
  bool first_data_line = true;
  while (std::getline(stream, line)) {
    ++line_number;
    if (isCommentOrBlank(line)) continue;
    const std::vector<std::string> fields = splitFields(line, ",");
    double values[5];
    bool ok = fields.size() >= 5;
    for (int i = 0; ok && i < 5; ++i) ok = parseNumber(fields[static_cast<std::size_t>(i)], &values[i]) && std::isfinite(values[i]);
    if (!ok) {
      if (!first_data_line) {  // a non-numeric first row is the header
        report->add({path, line_number, "row", "expected gps_week,gps_tow,lat_deg,lon_deg,h_m"});
        ++report->skipped_records;
      }
      first_data_line = false;
      continue;
    }
    first_data_line = false;
    if (std::abs(values[2]) > 90.0 || std::abs(values[3]) > 360.0) {
      report->add({path, line_number, "lat_deg/lon_deg", "out of range"});
      ++report->skipped_records;
      continue;
    }
    TrajectoryPoint point;
    point.time = gnss::GnssTime::fromGpsWeekSeconds(static_cast<int>(values[0]), values[1]);
    point.position_ecef_m = geodesy::geodeticToEcef({geodesy::degToRad(values[2]), geodesy::degToRad(values[3]), values[4]});
    if (!trajectory.points.empty() && point.time <= trajectory.points.back().time) {
      report->add({path, line_number, "gps_tow", "time not after the previous row"});
      ++report->skipped_records;
      continue;
    }
    trajectory.points.push_back(std::move(point));
  }
  throwIfEmpty(trajectory, path);
  return trajectory;
}

}  // namespace rfgo::eval
