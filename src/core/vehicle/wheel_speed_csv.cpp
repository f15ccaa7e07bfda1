#include "rfgo/vehicle/wheel_speed_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rfgo/common/number_text.h"
#include "rfgo/gnss/gnss_time.h"

namespace rfgo::vehicle {
namespace {

constexpr const char* kColumnNames[] = {"gps_week", "gps_tow_s", "forward_speed_m_per_s"};
constexpr std::size_t kColumnCount = 3;
constexpr double kMaximumGpsWeek = 9999.0;
constexpr double kSecondsPerWeek = 604800.0;

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream splitter(line);
  std::string field;
  while (std::getline(splitter, field, ',')) fields.push_back(field);
  return fields;
}

// The problem of a data row, or an empty string when it is good (then `values` holds it).
std::string rowProblem(const std::vector<std::string>& fields, double* values, std::string* field_name) {
  if (fields.size() != kColumnCount) {
    *field_name = "row";
    return "expected " + std::to_string(kColumnCount) + " comma-separated fields, found " + std::to_string(fields.size());
  }
  for (std::size_t i = 0; i < kColumnCount; ++i) {
    if (!parseFiniteNumber(fields[i], &values[i])) {
      *field_name = kColumnNames[i];
      return "not a finite number: '" + fields[i] + "'";
    }
  }
  if (!(values[0] >= 0.0 && values[0] <= kMaximumGpsWeek && values[0] == std::floor(values[0]))) {
    *field_name = "gps_week";
    return "not a GPS week (a whole number in [0, 9999]): '" + fields[0] + "'";
  }
  if (!(values[1] >= 0.0 && values[1] < kSecondsPerWeek)) {
    *field_name = "gps_tow_s";
    return "not a time of week in [0, 604800) s: '" + fields[1] + "'";
  }
  *field_name = "forward_speed_m_per_s";
  return wheelSpeedProblem(values[2]);
}

}  // namespace

std::vector<WheelSpeedSample> readWheelSpeedCsv(std::istream& stream, const std::string& source, InputReport* report) {
  InputReport local;
  InputReport& issues = report ? *report : local;
  std::vector<WheelSpeedSample> samples;
  std::string line;
  std::size_t line_number = 0;
  bool first_data_row = true;
  while (std::getline(stream, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    const std::vector<std::string> fields = splitCommas(line);
    double values[kColumnCount];
    std::string field_name;
    const std::string problem = rowProblem(fields, values, &field_name);
    const bool header = first_data_row && !problem.empty() && field_name == "gps_week" &&
                        !parseFiniteNumber(fields.empty() ? "" : fields[0], &values[0]);
    first_data_row = false;
    if (header) continue;
    if (!problem.empty()) {
      issues.add({source, line_number, field_name, problem});
      ++issues.skipped_records;
      continue;
    }
    const double time_s = gnss::GnssTime::fromGpsWeekSeconds(static_cast<int>(values[0]), values[1]).gpsSeconds();
    if (!samples.empty() && !(time_s > samples.back().time_s)) {
      issues.add({source, line_number, "gps_tow_s", "time is not after the previous sample's: out of order or duplicate"});
      ++issues.skipped_records;
      continue;
    }
    samples.push_back({time_s, values[2]});
  }
  if (samples.empty()) {
    const std::string detail = issues.issues.empty() ? "no data row" : "first problem: " + issues.issues.front().toString();
    throw InputError({source, 0, "", "no wheel-speed sample (" + detail +
                                         "); expected rows gps_week,gps_tow_s,forward_speed_m_per_s"});
  }
  return samples;
}

std::vector<WheelSpeedSample> readWheelSpeedCsv(const std::string& path, InputReport* report) {
  std::ifstream file(path);
  if (!file) throw InputError({path, 0, "", "cannot open wheel-speed CSV file"});
  return readWheelSpeedCsv(file, path, report);
}

void writeWheelSpeedCsv(std::ostream& stream, const std::vector<WheelSpeedSample>& samples) {
  stream << "# rfgo wheel speed (docs/formats.md): GPST; signed forward speed at the odometer\n"
         << "gps_week,gps_tow_s,forward_speed_m_per_s\n";
  char row[128];
  for (const WheelSpeedSample& sample : samples) {
    const gnss::GnssTime time = gnss::GnssTime::fromGpsSeconds(sample.time_s);
    std::snprintf(row, sizeof(row), "%d,%.6f,%.6f\n", time.gpsWeek(), time.gpsTimeOfWeek(), sample.forward_speed_m_per_s);
    stream << row;
  }
}

void writeWheelSpeedCsv(const std::string& path, const std::vector<WheelSpeedSample>& samples) {
  std::ofstream file(path);
  if (!file) throw std::runtime_error("cannot write " + path);
  writeWheelSpeedCsv(file, samples);
  if (!file) throw std::runtime_error("error writing " + path);
}

}  // namespace rfgo::vehicle
