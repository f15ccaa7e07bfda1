#include "rfgo/gnss/gnss_time.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rfgo::gnss {
namespace {

constexpr std::int64_t kSecondsPerDay = 86400;
constexpr std::int64_t kWholeSecondsPerWeek = 604800;
constexpr std::int64_t kGpsEpochUnixDays = 3657;  // 1980-01-06

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

// Seconds of a calendar date as if it were GPST (no leap seconds), split into whole + fraction.
GnssTime calendarAsGpsScale(const CalendarTime& calendar) {
  const std::int64_t days = daysFromCivil(calendar.year, calendar.month, calendar.day) - kGpsEpochUnixDays;
  const double whole_second = std::floor(calendar.second);
  const std::int64_t whole = days * kSecondsPerDay + calendar.hour * 3600 + calendar.minute * 60 +
                             static_cast<std::int64_t>(whole_second);
  return GnssTime(whole, calendar.second - whole_second);
}

CalendarTime gpsScaleAsCalendar(const GnssTime& time) {
  const std::int64_t days = floorDiv(time.wholeSeconds(), kSecondsPerDay);
  std::int64_t second_of_day = time.wholeSeconds() - days * kSecondsPerDay;
  CalendarTime calendar;
  civilFromDays(days + kGpsEpochUnixDays, &calendar.year, &calendar.month, &calendar.day);
  calendar.hour = static_cast<int>(second_of_day / 3600);
  second_of_day -= calendar.hour * 3600;
  calendar.minute = static_cast<int>(second_of_day / 60);
  calendar.second = static_cast<double>(second_of_day - calendar.minute * 60) + time.fractionSeconds();
  return calendar;
}

// Offset (system - GPST) in seconds for a time system.
double systemMinusGpsSeconds(TimeSystem system, int gps_minus_utc_s) {
  switch (system) {
    case TimeSystem::kGps:
    case TimeSystem::kGalileo:
    case TimeSystem::kQzss:
      return 0.0;
    case TimeSystem::kBeidou:
      return -kGpsMinusBeidouSeconds;
    case TimeSystem::kUtc:
      return -static_cast<double>(gps_minus_utc_s);
    case TimeSystem::kGlonass:
      return -static_cast<double>(gps_minus_utc_s) + 3.0 * 3600.0;
  }
  return 0.0;
}

int weekZeroInGpsWeeks(TimeSystem system) {
  switch (system) {
    case TimeSystem::kBeidou:
      return kBeidouWeekZeroInGpsWeeks;
    case TimeSystem::kGalileo:
      return kGalileoWeekZeroInGpsWeeks;
    default:
      return 0;
  }
}

}  // namespace

std::string timeSystemName(TimeSystem system) {
  switch (system) {
    case TimeSystem::kGps: return "GPS";
    case TimeSystem::kGalileo: return "GAL";
    case TimeSystem::kBeidou: return "BDT";
    case TimeSystem::kGlonass: return "GLO";
    case TimeSystem::kQzss: return "QZS";
    case TimeSystem::kUtc: return "UTC";
  }
  return "GPS";
}

bool parseTimeSystemName(const std::string& name, TimeSystem* system) {
  static constexpr std::pair<const char*, TimeSystem> kNames[] = {
      {"GPS", TimeSystem::kGps}, {"GAL", TimeSystem::kGalileo}, {"BDT", TimeSystem::kBeidou},
      {"BDS", TimeSystem::kBeidou}, {"GLO", TimeSystem::kGlonass}, {"QZS", TimeSystem::kQzss},
      {"UTC", TimeSystem::kUtc}, {"GST", TimeSystem::kGalileo}};
  for (const auto& [text, value] : kNames) {
    if (name == text) {
      *system = value;
      return true;
    }
  }
  return false;
}

namespace {
constexpr double kLargestFractionS = 1e15;
}  // namespace

GnssTime::GnssTime(std::int64_t whole_seconds, double fraction_seconds) {
  const double extra = std::floor(fraction_seconds);
  // No integer seconds for NaN, infinity or beyond +-1e15 s (31 million years): an invalid time, which the
  // validations see as a non-finite fraction. (Casting such a value to an integer is undefined behaviour.)
  if (!(std::abs(extra) <= kLargestFractionS)) {
    whole_seconds_ = whole_seconds;
    fraction_seconds_ = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  whole_seconds_ = whole_seconds + static_cast<std::int64_t>(extra);
  fraction_seconds_ = fraction_seconds - extra;
  if (fraction_seconds_ >= 1.0) {  // guards rounding of values just below an integer
    fraction_seconds_ -= 1.0;
    ++whole_seconds_;
  }
}

GnssTime GnssTime::fromGpsWeekSeconds(int gps_week, double time_of_week_s) {
  return GnssTime(static_cast<std::int64_t>(gps_week) * kWholeSecondsPerWeek, time_of_week_s);
}

GnssTime GnssTime::fromGpsSeconds(double gps_seconds) { return GnssTime(0, gps_seconds); }

GnssTime GnssTime::fromCalendar(const CalendarTime& calendar, TimeSystem system, int gps_minus_utc_s) {
  return calendarAsGpsScale(calendar) - systemMinusGpsSeconds(system, gps_minus_utc_s);
}

int GnssTime::gpsWeek() const { return static_cast<int>(floorDiv(whole_seconds_, kWholeSecondsPerWeek)); }

double GnssTime::gpsTimeOfWeek() const {
  return static_cast<double>(whole_seconds_ - gpsWeek() * kWholeSecondsPerWeek) + fraction_seconds_;
}

CalendarTime GnssTime::toGpsCalendar() const { return gpsScaleAsCalendar(*this); }

CalendarTime GnssTime::toCalendar(TimeSystem system, int gps_minus_utc_s) const {
  return gpsScaleAsCalendar(*this + systemMinusGpsSeconds(system, gps_minus_utc_s));
}

std::pair<int, double> GnssTime::toSystemWeekSeconds(TimeSystem system, int gps_minus_utc_s) const {
  const GnssTime shifted = *this + systemMinusGpsSeconds(system, gps_minus_utc_s);
  return {shifted.gpsWeek() - weekZeroInGpsWeeks(system), shifted.gpsTimeOfWeek()};
}

GnssTime GnssTime::fromSystemWeekSeconds(TimeSystem system, int week, double time_of_week_s, int gps_minus_utc_s) {
  const GnssTime shifted = fromGpsWeekSeconds(week + weekZeroInGpsWeeks(system), time_of_week_s);
  return shifted - systemMinusGpsSeconds(system, gps_minus_utc_s);
}

double GnssTime::operator-(const GnssTime& other) const {
  return static_cast<double>(whole_seconds_ - other.whole_seconds_) + (fraction_seconds_ - other.fraction_seconds_);
}

GnssTime GnssTime::operator+(double seconds) const {
  const double whole = std::floor(seconds);
  return GnssTime(whole_seconds_ + static_cast<std::int64_t>(whole), fraction_seconds_ + (seconds - whole));
}

std::string GnssTime::toString() const {
  const CalendarTime c = toGpsCalendar();
  char text[64];
  std::snprintf(text, sizeof(text), "%04d-%02d-%02d %02d:%02d:%06.3f GPST", c.year, c.month, c.day, c.hour,
                c.minute, c.second);
  return text;
}

LeapSecondTable::LeapSecondTable() {
  // UTC dates on which GPST - UTC stepped to the given value (IERS Bulletin C).
  struct Step { int year, month, value; };
  static constexpr Step kSteps[] = {
      {1981, 7, 1},  {1982, 7, 2},  {1983, 7, 3},  {1985, 7, 4},  {1988, 1, 5},  {1990, 1, 6},
      {1991, 1, 7},  {1992, 7, 8},  {1993, 7, 9},  {1994, 7, 10}, {1996, 1, 11}, {1997, 7, 12},
      {1999, 1, 13}, {2006, 1, 14}, {2009, 1, 15}, {2012, 7, 16}, {2015, 7, 17}, {2017, 1, kCurrentGpsMinusUtcSeconds}};
  entries_.push_back({std::numeric_limits<std::int64_t>::min(), 0});
  for (const Step& step : kSteps) {
    const std::int64_t utc_scale = (daysFromCivil(step.year, step.month, 1) - kGpsEpochUnixDays) * kSecondsPerDay;
    entries_.push_back({utc_scale + step.value, step.value});
  }
}

int LeapSecondTable::gpsMinusUtcAtGps(const GnssTime& gps_time) const {
  int value = 0;
  for (const Entry& entry : entries_) {
    if (gps_time.wholeSeconds() >= entry.effective_gps_whole_seconds) value = entry.gps_minus_utc_s;
  }
  return value;
}

int LeapSecondTable::gpsMinusUtcAtUtc(const CalendarTime& utc) const {
  const std::int64_t utc_scale = calendarAsGpsScale(utc).wholeSeconds();
  int value = 0;
  for (const Entry& entry : entries_) {
    if (entry.effective_gps_whole_seconds == std::numeric_limits<std::int64_t>::min() ||
        utc_scale >= entry.effective_gps_whole_seconds - entry.gps_minus_utc_s) {
      value = entry.gps_minus_utc_s;
    }
  }
  return value;
}

void LeapSecondTable::addLeapSecond(const GnssTime& effective_gps_time, int gps_minus_utc_s) {
  const std::int64_t effective = effective_gps_time.wholeSeconds();
  auto same = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) {
    return e.gps_minus_utc_s == gps_minus_utc_s;
  });
  if (same != entries_.end()) return;  // already known
  entries_.push_back({effective, gps_minus_utc_s});
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.effective_gps_whole_seconds < b.effective_gps_whole_seconds; });
}

RosStamp LeapSecondTable::gpsToRos(const GnssTime& gps_time) const {
  RosStamp stamp;
  stamp.seconds = gps_time.wholeSeconds() - gpsMinusUtcAtGps(gps_time) + kGpsEpochInUnixSeconds;
  std::int64_t nanoseconds = std::llround(gps_time.fractionSeconds() * 1e9);
  if (nanoseconds >= 1000000000) {
    nanoseconds -= 1000000000;
    ++stamp.seconds;
  }
  stamp.nanoseconds = static_cast<std::uint32_t>(nanoseconds);
  return stamp;
}

GnssTime LeapSecondTable::rosToGps(const RosStamp& ros_stamp) const {
  const std::int64_t utc_scale = ros_stamp.seconds - kGpsEpochInUnixSeconds;
  const double fraction = 1e-9 * ros_stamp.nanoseconds;
  // The leap-second count is looked up on the UTC scale, then applied.
  int value = 0;
  for (const Entry& entry : entries_) {
    if (entry.effective_gps_whole_seconds == std::numeric_limits<std::int64_t>::min() ||
        utc_scale >= entry.effective_gps_whole_seconds - entry.gps_minus_utc_s) {
      value = entry.gps_minus_utc_s;
    }
  }
  return GnssTime(utc_scale + value, fraction);
}

CalendarTime LeapSecondTable::gpsToUtcCalendar(const GnssTime& gps_time) const {
  return gps_time.toCalendar(TimeSystem::kUtc, gpsMinusUtcAtGps(gps_time));
}

GnssTime LeapSecondTable::utcCalendarToGps(const CalendarTime& utc) const {
  return GnssTime::fromCalendar(utc, TimeSystem::kUtc, gpsMinusUtcAtUtc(utc));
}

std::int64_t daysFromCivil(int year, int month, int day) {
  // Howard Hinnant's days_from_civil algorithm (public domain description of the proleptic Gregorian calendar).
  year -= month <= 2 ? 1 : 0;
  const std::int64_t era = floorDiv(year, 400);
  const std::int64_t year_of_era = year - era * 400;
  const std::int64_t day_of_year = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const std::int64_t day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + day_of_era - 719468;
}

void civilFromDays(std::int64_t days, int* year, int* month, int* day) {
  days += 719468;
  const std::int64_t era = floorDiv(days, 146097);
  const std::int64_t day_of_era = days - era * 146097;
  const std::int64_t year_of_era = (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const std::int64_t day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
  const std::int64_t month_index = (5 * day_of_year + 2) / 153;
  *day = static_cast<int>(day_of_year - (153 * month_index + 2) / 5 + 1);
  *month = static_cast<int>(month_index < 10 ? month_index + 3 : month_index - 9);
  *year = static_cast<int>(year_of_era + era * 400 + (*month <= 2 ? 1 : 0));
}

int resolveTruncatedWeek(int truncated_week, int modulus, int reference_full_week) {
  const int base = reference_full_week - ((reference_full_week % modulus) + modulus) % modulus;
  int best = base + (truncated_week % modulus);
  for (int candidate : {best - modulus, best + modulus}) {
    if (std::abs(candidate - reference_full_week) < std::abs(best - reference_full_week)) best = candidate;
  }
  return best;
}

}  // namespace rfgo::gnss
