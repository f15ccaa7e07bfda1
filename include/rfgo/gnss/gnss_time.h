#pragma once
/// @file gnss_time.h
/// A point in time for GNSS work, and the conversions between the GNSS time systems, UTC and ROS time.
///
/// Internally a GnssTime is GPS time (GPST) as whole seconds since the GPS epoch
/// (1980-01-06 00:00:00 GPST) plus a fraction in [0, 1) s, so that sub-nanosecond differences survive
/// 40 years of seconds. Every other time system is converted at the boundary:
///   GST  (Galileo) = GPST                     (week numbering: GST week = GPS week - 1024)
///   QZSST          = GPST
///   BDT  (BeiDou)  = GPST - 14 s              (BDT week 0 began 2006-01-01 00:00:00 UTC)
///   UTC            = GPST - leap seconds      (18 s since 2017-01-01)
///   GLONASST       = UTC + 3 h
///   ROS time       = UTC seconds since 1970 = GPST - leap seconds + 315964800 s

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rfgo::gnss {

/// The time systems that appear in RINEX files and receivers.
enum class TimeSystem : std::uint8_t { kGps = 0, kGalileo = 1, kBeidou = 2, kGlonass = 3, kQzss = 4, kUtc = 5 };

/// RINEX 3 three-letter name ("GPS", "GAL", "BDT", "GLO", "QZS", "UTC").
std::string timeSystemName(TimeSystem system);
/// Parses a RINEX 3 time-system name; returns false for an unknown name.
bool parseTimeSystemName(const std::string& name, TimeSystem* system);

/// Broken-down calendar time. Which time system it is in is up to the caller.
struct CalendarTime {
  int year = 1980;
  int month = 1;   ///< 1..12
  int day = 6;     ///< 1..31
  int hour = 0;
  int minute = 0;
  double second = 0.0;  ///< [0, 61)
};

/// Seconds per GPS week.
constexpr double kSecondsPerWeek = 604800.0;
/// GPST - UTC offset of the Unix epoch: 1980-01-06 minus 1970-01-01 [s].
constexpr std::int64_t kGpsEpochInUnixSeconds = 315964800;
/// GPST - BDT [s].
constexpr double kGpsMinusBeidouSeconds = 14.0;
/// GPS week in which BDT week 0 starts.
constexpr int kBeidouWeekZeroInGpsWeeks = 1356;
/// GPS week in which GST week 0 starts (GST week = GPS week - 1024).
constexpr int kGalileoWeekZeroInGpsWeeks = 1024;

/// A point in time, stored as GPST (see the file comment).
class GnssTime {
 public:
  GnssTime() = default;
  /// From whole GPST seconds since the GPS epoch and a fraction (any value, it is normalized).
  GnssTime(std::int64_t whole_seconds, double fraction_seconds);

  /// GPS week and time of week [s] (full, not truncated, week).
  static GnssTime fromGpsWeekSeconds(int gps_week, double time_of_week_s);
  /// Continuous GPST seconds since the GPS epoch (loses precision below ~0.1 us; prefer the exact forms).
  static GnssTime fromGpsSeconds(double gps_seconds);
  /// Calendar time read in the given time system (UTC and GLONASST need the leap seconds).
  static GnssTime fromCalendar(const CalendarTime& calendar, TimeSystem system, int gps_minus_utc_s);

  std::int64_t wholeSeconds() const { return whole_seconds_; }
  double fractionSeconds() const { return fraction_seconds_; }
  /// Continuous GPST seconds since the GPS epoch as a double.
  double gpsSeconds() const { return static_cast<double>(whole_seconds_) + fraction_seconds_; }
  int gpsWeek() const;
  double gpsTimeOfWeek() const;
  /// Calendar time in GPST (no leap seconds applied).
  CalendarTime toGpsCalendar() const;
  /// Calendar time in the given system.
  CalendarTime toCalendar(TimeSystem system, int gps_minus_utc_s) const;
  /// Week number and time of week [s] in the given system (BDT, GST and GPST have their own weeks;
  /// for UTC/GLONASST the GPS week convention is used on the shifted time scale).
  std::pair<int, double> toSystemWeekSeconds(TimeSystem system, int gps_minus_utc_s) const;
  static GnssTime fromSystemWeekSeconds(TimeSystem system, int week, double time_of_week_s, int gps_minus_utc_s);

  /// Difference in seconds (this - other), exact to the fraction's precision.
  double operator-(const GnssTime& other) const;
  GnssTime operator+(double seconds) const;
  GnssTime operator-(double seconds) const { return *this + (-seconds); }
  GnssTime& operator+=(double seconds) { return *this = *this + seconds; }
  bool operator<(const GnssTime& other) const { return (*this - other) < 0.0; }
  bool operator>(const GnssTime& other) const { return (*this - other) > 0.0; }
  bool operator<=(const GnssTime& other) const { return (*this - other) <= 0.0; }
  bool operator>=(const GnssTime& other) const { return (*this - other) >= 0.0; }
  bool operator==(const GnssTime& other) const {
    return whole_seconds_ == other.whole_seconds_ && fraction_seconds_ == other.fraction_seconds_;
  }
  bool operator!=(const GnssTime& other) const { return !(*this == other); }

  /// ISO-like text "YYYY-MM-DD hh:mm:ss.sss GPST" for messages.
  std::string toString() const;

 private:
  std::int64_t whole_seconds_ = 0;
  double fraction_seconds_ = 0.0;
};

/// ROS-style time (seconds and nanoseconds since 1970-01-01 UTC, leap seconds not counted),
/// kept here without any ROS header.
struct RosStamp {
  std::int64_t seconds = 0;
  std::uint32_t nanoseconds = 0;
  double toSec() const { return static_cast<double>(seconds) + 1e-9 * nanoseconds; }
};

/// GPST - UTC [s] since 2017-01-01 (the newest entry of LeapSecondTable's built-in history): the value used
/// where no table or header is at hand, and for conversions in which it cancels (GPST <-> BDT/GST).
constexpr int kCurrentGpsMinusUtcSeconds = 18;

/// The GPST - UTC leap-second history (IERS Bulletin C), extendable at run time from a RINEX header
/// or a receiver message. Each instance is independent: there is no global table.
class LeapSecondTable {
 public:
  /// The built-in history, complete up to the 2017-01-01 leap second (GPST - UTC = 18 s).
  LeapSecondTable();
  /// GPST - UTC [s] in force at the given GPS time.
  int gpsMinusUtcAtGps(const GnssTime& gps_time) const;
  /// GPST - UTC [s] in force at a UTC calendar instant expressed as "GPST-like" seconds without leaps.
  int gpsMinusUtcAtUtc(const CalendarTime& utc) const;
  /// Records that from the given GPS time on, GPST - UTC is the given value (e.g. a RINEX LEAP SECONDS line).
  void addLeapSecond(const GnssTime& effective_gps_time, int gps_minus_utc_s);
  /// GPS time -> ROS time (UTC since 1970): ros = gpst - leap + 315964800.
  RosStamp gpsToRos(const GnssTime& gps_time) const;
  /// ROS time -> GPS time.
  GnssTime rosToGps(const RosStamp& ros_stamp) const;
  /// GPS time -> UTC calendar.
  CalendarTime gpsToUtcCalendar(const GnssTime& gps_time) const;
  /// UTC calendar -> GPS time.
  GnssTime utcCalendarToGps(const CalendarTime& utc) const;

 private:
  struct Entry {
    std::int64_t effective_gps_whole_seconds;  ///< the first GPS second at which the value holds
    int gps_minus_utc_s;
  };
  std::vector<Entry> entries_;  ///< sorted by effective time
};

/// Days since 1970-01-01 of a proleptic Gregorian date (negative before).
std::int64_t daysFromCivil(int year, int month, int day);
/// Inverse of daysFromCivil.
void civilFromDays(std::int64_t days, int* year, int* month, int* day);

/// Resolves a truncated week number (GPS LNAV: 10 bits, modulus 1024; GPS CNAV: 13 bits, 8192;
/// BeiDou: 13 bits; Galileo: 12 bits) to the full week nearest to a reference week.
int resolveTruncatedWeek(int truncated_week, int modulus, int reference_full_week);

}  // namespace rfgo::gnss
