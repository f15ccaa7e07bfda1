#pragma once
// Internal helpers of the eval readers: splitting delimited lines and parsing numbers strictly.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace rfgo::eval::internal {

/// Splits on any of the delimiter characters; with whitespace delimiters, runs count as one.
inline std::vector<std::string> splitFields(const std::string& line, const std::string& delimiters) {
  std::vector<std::string> fields;
  const bool merge_runs = delimiters.find(' ') != std::string::npos;  // whitespace-separated: runs are one
  std::string current;
  bool in_field = false;
  for (const char c : line) {
    if (delimiters.find(c) != std::string::npos) {
      if (!merge_runs || in_field) fields.push_back(current);
      current.clear();
      in_field = false;
    } else if (c != '\r') {
      current += c;
      in_field = true;
    }
  }
  if (in_field || (!merge_runs && !line.empty())) fields.push_back(current);
  for (std::string& field : fields) {
    const auto begin = field.find_first_not_of(" \t");
    const auto end = field.find_last_not_of(" \t");
    field = begin == std::string::npos ? std::string() : field.substr(begin, end - begin + 1);
  }
  return fields;
}

/// Parses a whole field as a double (NaN text allowed); false on anything else.
inline bool parseNumber(const std::string& field, double* value) {
  if (field.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(field.c_str(), &end);
  return end != nullptr && *end == '\0';
}

inline bool isCommentOrBlank(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#' || line[first] == '%';
}

/// The columns written and read, in order (extras follow).
inline const std::vector<std::string>& positionColumns() {
  static const std::vector<std::string> names{"lat_deg", "lon_deg", "height_m", "ecef_x_m", "ecef_y_m", "ecef_z_m",
                                              "east_m", "north_m", "up_m"};
  return names;
}
inline const std::vector<std::string> kVelocityColumns{"vel_east_m_per_s", "vel_north_m_per_s", "vel_up_m_per_s"};
inline const std::vector<std::string> kAttitudeColumns{"qw", "qx", "qy", "qz", "roll_deg", "pitch_deg", "heading_deg"};
inline const std::vector<std::string> kPositionStdColumns{"std_east_m", "std_north_m", "std_up_m"};
inline const std::vector<std::string> kVelocityStdColumns{"std_vel_east_m_per_s", "std_vel_north_m_per_s", "std_vel_up_m_per_s"};
inline const std::vector<std::string> kAttitudeStdColumns{"std_roll_deg", "std_pitch_deg", "std_heading_deg"};
/// The east-north covariance (with std_east_m, std_north_m: the whole horizontal covariance) and the protection levels.
inline const std::vector<std::string> kIntegrityColumns{"cov_east_north_m2", "hpl_m", "vpl_m"};

}  // namespace rfgo::eval::internal
