#pragma once
/// @file wheel_speed_csv.h
/// The rfgo wheel-speed CSV, read by rfgo_replay --wheel-speed and rfgo_make_bag, written by rfgo_sim:
///   gps_week,gps_tow_s,forward_speed_m_per_s
/// one sample per row, GPST stamps, the signed forward speed at the odometer [m/s] (docs/formats.md). Lines
/// starting with '#' are comments; a header row whose first field is not a number is skipped.

#include <iosfwd>
#include <string>
#include <vector>

#include "rfgo/common/input_error.h"
#include "rfgo/vehicle/wheel_speed.h"

namespace rfgo::vehicle {

/// Reads a whole wheel-speed CSV. Malformed rows (field count, text, NaN, a week outside [0, 9999], a time of
/// week outside [0, 604800)) and rows not after the previous one are skipped and recorded in `report` (file,
/// line, field). Throws rfgo::InputError when the file cannot be opened or holds no good sample.
std::vector<WheelSpeedSample> readWheelSpeedCsv(const std::string& path, InputReport* report);
/// The same from a stream; `source` names it in the report and the errors.
std::vector<WheelSpeedSample> readWheelSpeedCsv(std::istream& stream, const std::string& source, InputReport* report);

/// Writes samples in the same format, with a '#' header naming the columns. Throws std::runtime_error when
/// the file cannot be written.
void writeWheelSpeedCsv(const std::string& path, const std::vector<WheelSpeedSample>& samples);
void writeWheelSpeedCsv(std::ostream& stream, const std::vector<WheelSpeedSample>& samples);

}  // namespace rfgo::vehicle
