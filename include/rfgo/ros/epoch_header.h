#pragma once
/// @file epoch_header.h
/// The epoch-level time fields of the GNSS epoch messages (rfgo/GnssEpoch, rfgo/PrecomputedEpoch and
/// gnss_comm's GnssMeasMsg), checked in one place for the three conversions. ROS layer only.

#include <cstdint>
#include <optional>
#include <string>

#include "rfgo/common/input_error.h"
#include "rfgo/gnss/gnss_time.h"
#include "rfgo/gnss/observation.h"

namespace rfgo::ros_adapter {

/// An epoch message's time fields, as its conversion read them.
struct EpochHeader {
  /// The message's time_system field (rfgo::GnssEpoch::TIME_SYSTEM_*: 0 GPS ... 5 UTC); none for a message
  /// without one, whose time is GPST (gnss_comm).
  std::optional<std::uint8_t> time_system;
  int week = 0;                                            ///< week number in that time system
  double time_of_week_s = 0.0;                             ///< [s], valid in [0, 604800)
  int gps_minus_utc_s = gnss::kCurrentGpsMinusUtcSeconds;  ///< leap seconds for a UTC or GLONASS time [s]
  std::string time_of_week_field = "time_of_week_s";       ///< the field's name in the message, for the report
  bool quote_time_of_week = true;  ///< the report ends with the bad value (": 700000.000000")
};

/// Checks the time system and the time of week of an epoch message. Valid: *epoch becomes a new epoch at that
/// time (converted to GPST) stamped in that system, and the result is true. Else *epoch is left alone, the
/// first bad field is reported on `topic` (line 0: "time_system": "unknown time system 9";
/// `time_of_week_field`: "not in [0, 604800)", with the value when `quote_time_of_week`), one record counts
/// as skipped, and the result is false.
bool validateEpochHeader(const EpochHeader& header, const std::string& topic, gnss::ObservationEpoch* epoch,
                         InputReport* report);

}  // namespace rfgo::ros_adapter
