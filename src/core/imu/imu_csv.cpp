#include "rfgo/imu/imu_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "rfgo/common/number_text.h"
#include "rfgo/gnss/gnss_time.h"

namespace rfgo::imu {
namespace {

constexpr const char* kColumnNames[] = {"gps_week", "gps_tow_s", "acc_x", "acc_y", "acc_z",
                                        "gyro_x", "gyro_y", "gyro_z"};
constexpr double kMaximumGpsWeek = 9999.0;
constexpr double kSecondsPerWeek = 604800.0;

std::string formatSeconds(double seconds) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.6f", seconds);
  return text;
}

}  // namespace

struct ImuCsvReader::Stream {
  std::ifstream file;
  std::istream* in = nullptr;
};

ImuCsvReader::ImuCsvReader(const std::string& path) : stream_(std::make_unique<Stream>()), path_(path) {
  stream_->file.open(path);
  if (!stream_->file) throw InputError({path, 0, "", "cannot open IMU CSV file"});
  stream_->in = &stream_->file;
}

ImuCsvReader::ImuCsvReader(std::istream& stream, const std::string& source)
    : stream_(std::make_unique<Stream>()), path_(source) {
  stream_->in = &stream;
}

ImuCsvReader::~ImuCsvReader() = default;

bool ImuCsvReader::next(ImuSample* sample) {
  std::string line;
  while (std::getline(*stream_->in, line)) {
    ++line_number_;
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    std::vector<std::string> fields;
    std::stringstream splitter(line);
    std::string field;
    while (std::getline(splitter, field, ',')) fields.push_back(field);
    double values[8];
    bool ok = fields.size() == 8;
    std::size_t bad_field = fields.size() == 8 ? 8 : 0;
    for (std::size_t i = 0; ok && i < 8; ++i) {
      if (!parseFiniteNumber(fields[i], &values[i])) {
        ok = false;
        bad_field = i;
      }
    }
    if (!ok) {
      if (first_data_row_ && bad_field == 0) {  // a header row
        first_data_row_ = false;
        continue;
      }
      const std::string what = fields.size() != 8 ? "expected 8 comma-separated fields, found " + std::to_string(fields.size())
                                                  : "not a finite number: '" + fields[bad_field] + "'";
      report_.add({path_, line_number_, fields.size() != 8 ? "row" : kColumnNames[bad_field], what});
      ++report_.skipped_records;
      continue;
    }
    first_data_row_ = false;
    if (!(values[0] >= 0.0 && values[0] <= kMaximumGpsWeek && values[0] == std::floor(values[0]))) {
      report_.add({path_, line_number_, "gps_week", "not a GPS week (a whole number in [0, 9999]): '" + fields[0] + "'"});
      ++report_.skipped_records;
      continue;
    }
    if (!(values[1] >= 0.0 && values[1] < kSecondsPerWeek)) {
      report_.add({path_, line_number_, "gps_tow_s", "not a time of week in [0, 604800) s: '" + fields[1] + "'"});
      ++report_.skipped_records;
      continue;
    }
    const double time_s = gnss::GnssTime::fromGpsWeekSeconds(static_cast<int>(values[0]), values[1]).gpsSeconds();
    if (!(time_s > previous_time_s_)) {
      report_.add({path_, line_number_, "gps_tow_s",
                   "time " + formatSeconds(values[1]) + " s is not after the previous sample's (" +
                       formatSeconds(gnss::GnssTime::fromGpsSeconds(previous_time_s_).gpsTimeOfWeek()) +
                       " s): out of order or duplicate"});
      ++report_.skipped_records;
      ++out_of_order_rows_;
      continue;
    }
    previous_time_s_ = time_s;
    sample->time_s = time_s;
    sample->specific_force_m_per_s2 = {values[2], values[3], values[4]};
    sample->angular_rate_rad_per_s = {values[5], values[6], values[7]};
    ++samples_read_;
    return true;
  }
  return false;
}

void ImuCsvReader::requireSamples() const {
  if (samples_read_ > 0) return;
  std::string detail = report_.skipped_records == 0
                           ? "no data row"
                           : std::to_string(report_.skipped_records) + " rows, none usable; first: " +
                                 report_.issues.front().toString();
  throw InputError({path_, 0, "", "no IMU sample (" + detail + "); expected rows gps_week,gps_tow_s,acc_x,acc_y,acc_z,"
                                  "gyro_x,gyro_y,gyro_z [m/s^2, rad/s]"});
}

std::vector<ImuSample> readImuCsv(const std::string& path, InputReport* report) {
  ImuCsvReader reader(path);
  std::vector<ImuSample> samples;
  ImuSample sample;
  while (reader.next(&sample)) samples.push_back(sample);
  if (report) *report = reader.report();
  reader.requireSamples();
  return samples;
}

void writeImuCsv(std::ostream& stream, const std::vector<ImuSample>& samples) {
  stream << "# gps_week,gps_tow_s,acc_x_mps2,acc_y_mps2,acc_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n";
  char row[256];
  for (const ImuSample& sample : samples) {
    const gnss::GnssTime time = gnss::GnssTime::fromGpsSeconds(sample.time_s);
    std::snprintf(row, sizeof(row), "%d,%.6f,%.9f,%.9f,%.9f,%.10f,%.10f,%.10f\n", time.gpsWeek(),
                  time.gpsTimeOfWeek(), sample.specific_force_m_per_s2.x(), sample.specific_force_m_per_s2.y(),
                  sample.specific_force_m_per_s2.z(), sample.angular_rate_rad_per_s.x(),
                  sample.angular_rate_rad_per_s.y(), sample.angular_rate_rad_per_s.z());
    stream << row;
  }
}

void writeImuCsv(const std::string& path, const std::vector<ImuSample>& samples) {
  std::ofstream stream(path);
  if (!stream) throw InputError({path, 0, "", "cannot create IMU CSV file"});
  writeImuCsv(stream, samples);
}

}  // namespace rfgo::imu
