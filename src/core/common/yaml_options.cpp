#include "rfgo/common/yaml_options.h"

#include <Eigen/Geometry>

#include <cstdio>
#include <cstdlib>
#include <regex>

#include "rfgo/common/geodesy.h"

namespace rfgo::schema {
namespace {

Eigen::Matrix3d rotationFromRpyDegrees(const Eigen::Vector3d& rpy_deg) {
  return (Eigen::AngleAxisd(geodesy::degToRad(rpy_deg.z()), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(geodesy::degToRad(rpy_deg.y()), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(geodesy::degToRad(rpy_deg.x()), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Degrees for writing: rounded to 1e-9 deg (removes the rad <-> deg conversion noise), no "-0".
double cleanDegrees(double degrees) { return std::round(degrees * 1e9) / 1e9 + 0.0; }

}  // namespace

// ---------------------------------------------------------------------------------------------- reader

YamlOptionsReader::YamlOptionsReader(yaml::Section section, std::filesystem::path base_directory)
    : section_(std::move(section)), base_directory_(std::move(base_directory)) {}

void YamlOptionsReader::number(const std::string& key, double& value, const std::string& /*comment*/, Range range) {
  double read = value;
  if (!section_.read(key, &read)) return missing_.push_back(key);
  if (!range.contains(read)) {
    section_.failHere(key, "must be " + range.describe() + ", got " + YamlOptionsWriter::formatNumber(read));
  }
  value = read;
}

void YamlOptionsReader::integer(const std::string& key, int& value, const std::string& /*comment*/, Range range) {
  int read = value;
  if (!section_.read(key, &read)) return missing_.push_back(key);
  if (!range.contains(read)) section_.failHere(key, "must be " + range.describe() + ", got " + std::to_string(read));
  value = read;
}

void YamlOptionsReader::flag(const std::string& key, bool& value, const std::string& /*comment*/) {
  if (!section_.read(key, &value)) missing_.push_back(key);
}

bool YamlOptionsReader::readText(const std::string& key, std::string* value) {
  if (section_.read(key, value)) return true;
  missing_.push_back(key);
  return false;
}

void YamlOptionsReader::text(const std::string& key, std::string& value, const std::string& /*comment*/) {
  readText(key, &value);
}

void YamlOptionsReader::textList(const std::string& key, std::vector<std::string>& value, const std::string& /*comment*/) {
  const YAML::Node list = section_.get(key);
  if (!list.IsDefined()) return missing_.push_back(key);
  if (!list.IsSequence()) section_.fail(list, key, "must be a list");
  std::vector<std::string> items;
  for (const YAML::Node& item : list) items.push_back(section_.as<std::string>(item, key));
  value = items;
}

void YamlOptionsReader::numberList(const std::string& key, double* values, std::size_t count,
                                   const std::string& /*comment*/, Range range) {
  const YAML::Node list = section_.get(key);
  if (!list.IsDefined()) return missing_.push_back(key);
  const std::string expected = "must be a list of " + std::to_string(count) + " numbers";
  if (!list.IsSequence() || list.size() != count) section_.fail(list, key, expected);
  std::vector<double> read(count);
  for (std::size_t i = 0; i < count; ++i) {
    read[i] = section_.as<double>(list[i], key);
    if (!range.contains(read[i])) section_.fail(list[i], key, "every element must be " + range.describe());
  }
  std::copy(read.begin(), read.end(), values);
}

void YamlOptionsReader::degrees(const std::string& key, double& radians, const std::string& comment, Range range_deg) {
  double value_deg = geodesy::radToDeg(radians);
  const std::size_t missing_before = missing_.size();
  number(key, value_deg, comment, range_deg);
  if (missing_.size() == missing_before) radians = geodesy::degToRad(value_deg);
}

void YamlOptionsReader::rotationRpyDegrees(const std::string& key, Eigen::Matrix3d& rotation, const std::string& comment) {
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();
  const std::size_t missing_before = missing_.size();
  numberList(key, rpy_deg.data(), 3, comment);
  if (missing_.size() == missing_before) rotation = rotationFromRpyDegrees(rpy_deg);
}

// ---------------------------------------------------------------------------------------------- writer

std::string YamlOptionsWriter::formatNumber(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[40];
  if (std::floor(value) == value && std::fabs(value) < 1e15) {  // 120, not 1.2e+02
    std::snprintf(buffer, sizeof(buffer), "%.0f", value + 0.0);
    return buffer;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string YamlOptionsWriter::quoted(const std::string& text) {
  static const std::regex kPlain("[A-Za-z0-9_][A-Za-z0-9_./-]*");
  static const std::regex kSpecial("(true|false|yes|no|on|off|y|n|null|~|[-+]?[0-9.]+([eE][-+]?[0-9]+)?)",
                                   std::regex::icase);
  if (std::regex_match(text, kPlain) && !std::regex_match(text, kSpecial)) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string YamlOptionsWriter::flowList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out + "]";
}

void YamlOptionsWriter::line(const std::string& key, const std::string& value, const std::string& comment,
                             const std::string& range) {
  std::string text = std::string(indent_, ' ') + key + ": " + value;
  if (with_comments_) {
    std::string note = comment;
    if (!range.empty()) note += (note.empty() ? "" : "; ") + range;
    if (!note.empty()) {
      const std::size_t column = 44;
      text += std::string(text.size() + 2 < column ? column - text.size() : 2, ' ') + "# " + note;
    }
  }
  lines_.push_back(text);
}

void YamlOptionsWriter::number(const std::string& key, double& value, const std::string& comment, Range range) {
  line(key, formatNumber(value), comment, range.describe() == "any finite number" ? "" : range.describe());
}

void YamlOptionsWriter::integer(const std::string& key, int& value, const std::string& comment, Range range) {
  line(key, std::to_string(value), comment, range.describe() == "any finite number" ? "" : range.describe());
}

void YamlOptionsWriter::flag(const std::string& key, bool& value, const std::string& comment) {
  line(key, value ? "true" : "false", comment, "");
}

void YamlOptionsWriter::text(const std::string& key, std::string& value, const std::string& comment) {
  line(key, quoted(value), comment, "");
}

void YamlOptionsWriter::textList(const std::string& key, std::vector<std::string>& value, const std::string& comment) {
  std::vector<std::string> items;
  for (const std::string& item : value) items.push_back(quoted(item));
  line(key, flowList(items), comment, "");
}

void YamlOptionsWriter::numberList(const std::string& key, double* values, std::size_t count, const std::string& comment,
                                   Range range) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < count; ++i) items.push_back(formatNumber(values[i]));
  line(key, flowList(items), comment, range.describe() == "any finite number" ? "" : "each " + range.describe());
}

void YamlOptionsWriter::degrees(const std::string& key, double& radians, const std::string& comment, Range range_deg) {
  double value_deg = cleanDegrees(geodesy::radToDeg(radians));
  number(key, value_deg, comment, range_deg);
}

void YamlOptionsWriter::rotationRpyDegrees(const std::string& key, Eigen::Matrix3d& rotation, const std::string& comment) {
  // Inverse of R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d& r = rotation;
  double rpy_deg[3] = {cleanDegrees(geodesy::radToDeg(std::atan2(r(2, 1), r(2, 2)))),
                       cleanDegrees(geodesy::radToDeg(std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2))))),
                       cleanDegrees(geodesy::radToDeg(std::atan2(r(1, 0), r(0, 0))))};
  numberList(key, rpy_deg, 3, comment);
}

std::string YamlOptionsWriter::text() const {
  std::string out;
  for (const std::string& text_line : lines_) out += text_line + "\n";
  return out;
}

}  // namespace rfgo::schema
