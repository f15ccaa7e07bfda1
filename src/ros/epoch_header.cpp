#include "rfgo/ros/epoch_header.h"

#include <cmath>

#include "rfgo/GnssEpoch.h"

namespace rfgo::ros_adapter {

bool validateEpochHeader(const EpochHeader& header, const std::string& topic, gnss::ObservationEpoch* epoch,
                         InputReport* report) {
  if (header.time_system && *header.time_system > rfgo::GnssEpoch::TIME_SYSTEM_UTC) {
    report->add({topic, 0, "time_system", "unknown time system " + std::to_string(*header.time_system)});
    ++report->skipped_records;
    return false;
  }
  constexpr double kSecondsPerWeek = 604800.0;
  if (!std::isfinite(header.time_of_week_s) || header.time_of_week_s < 0.0 || header.time_of_week_s >= kSecondsPerWeek) {
    const std::string value = header.quote_time_of_week ? ": " + std::to_string(header.time_of_week_s) : "";
    report->add({topic, 0, header.time_of_week_field, "not in [0, 604800)" + value});
    ++report->skipped_records;
    return false;
  }
  const auto system = static_cast<gnss::TimeSystem>(header.time_system.value_or(rfgo::GnssEpoch::TIME_SYSTEM_GPS));
  *epoch = gnss::ObservationEpoch();
  epoch->time = gnss::GnssTime::fromSystemWeekSeconds(system, header.week, header.time_of_week_s, header.gps_minus_utc_s);
  epoch->receiver_time_system = system;
  return true;
}

}  // namespace rfgo::ros_adapter
