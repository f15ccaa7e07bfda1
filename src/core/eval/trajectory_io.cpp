#include "rfgo/eval/trajectory_io.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "csv_fields.h"
#include "rfgo/eval/trajectory_writers.h"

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

using internal::kAttitudeColumns;
using internal::kAttitudeStdColumns;
using internal::kPositionStdColumns;
using internal::kVelocityColumns;
using internal::kVelocityStdColumns;
using internal::kIntegrityColumns;
using internal::positionColumns;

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
                                  &kAttitudeStdColumns, &kIntegrityColumns}) {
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
    // An empty field is "not given"; text, NaN or infinity in a field is a malformed row (reported, skipped).
    std::string malformed_field, malformed_text;
    auto value = [&](const std::string& name) {
      const auto found = column.find(name);
      double number = kNan;
      if (found == column.end() || found->second >= fields.size() || fields[found->second].empty()) return kNan;
      if (!parseNumber(fields[found->second], &number) || !std::isfinite(number)) {
        if (malformed_field.empty()) {
          malformed_field = name;
          malformed_text = fields[found->second];
        }
        return kNan;
      }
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
      reject(malformed_field.empty() ? "gps_week/gps_tow_s" : malformed_field,
             malformed_field.empty() ? "missing time" : "not a finite number: '" + malformed_text + "'");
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
      if (!malformed_field.empty()) {
        reject(malformed_field, "not a finite number: '" + malformed_text + "'");
      } else {
        reject("position", "no complete ECEF, lat/lon/height or east/north/up (with enu_origin) position");
      }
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
    auto optional_value = [&](const std::string& name) {
      const double number = value(name);
      return std::isfinite(number) ? std::optional<double>(number) : std::nullopt;
    };
    point.position_covariance_east_north_m2 = optional_value(kIntegrityColumns[0]);
    point.horizontal_protection_level_m = optional_value(kIntegrityColumns[1]);
    point.vertical_protection_level_m = optional_value(kIntegrityColumns[2]);
    for (const std::string& name : trajectory.extra_columns) point.extra_values.push_back(value(name));
    if (!malformed_field.empty()) {
      reject(malformed_field, "not a finite number: '" + malformed_text + "'");
      continue;
    }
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
  RfgoCsvStreamWriter writer(stream, RfgoCsvColumns::of(trajectory),
                             options.enu_origin ? options.enu_origin : trajectory.enu_origin, options.position_decimals);
  for (const TrajectoryPoint& point : trajectory.points) writer.write(point);
  writer.finish();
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
  TumStreamWriter writer(stream, enu_origin);
  for (const TrajectoryPoint& point : trajectory.points) writer.write(point);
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
