// GNSS time: GPST/UTC with leap seconds, the other systems, week rollover and GPST -> ROS time.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rfgo/gnss/gnss_time.h"

namespace rfgo::gnss {
namespace {

TEST(GnssTime, GpsEpochIsWeekZero) {
  const GnssTime epoch = GnssTime::fromCalendar({1980, 1, 6, 0, 0, 0.0}, TimeSystem::kGps, 0);
  EXPECT_EQ(epoch.wholeSeconds(), 0);
  EXPECT_EQ(epoch.gpsWeek(), 0);
  EXPECT_DOUBLE_EQ(epoch.gpsTimeOfWeek(), 0.0);
}

TEST(GnssTime, CalendarAndWeekAgreeOnTheUrbanNavDrive) {
  // The UrbanNav TST log starts 2019-04-28 12:44:34 GPST = GPS week 2051, TOW 45874 (a Sunday).
  const GnssTime start = GnssTime::fromCalendar({2019, 4, 28, 12, 44, 34.0}, TimeSystem::kGps, 18);
  EXPECT_EQ(start.gpsWeek(), 2051);
  EXPECT_DOUBLE_EQ(start.gpsTimeOfWeek(), 45874.0);
  const CalendarTime back = GnssTime::fromGpsWeekSeconds(2051, 47633.0).toGpsCalendar();
  EXPECT_EQ(back.year, 2019);
  EXPECT_EQ(back.month, 4);
  EXPECT_EQ(back.day, 28);
  EXPECT_EQ(back.hour, 13);
  EXPECT_EQ(back.minute, 13);
  EXPECT_DOUBLE_EQ(back.second, 53.0);
}

TEST(GnssTime, LeapSecondsFollowTheIersHistory) {
  const LeapSecondTable table;
  EXPECT_EQ(table.gpsMinusUtcAtUtc({1980, 1, 6, 0, 0, 0.0}), 0);
  EXPECT_EQ(table.gpsMinusUtcAtUtc({1981, 6, 30, 23, 59, 59.0}), 0);
  EXPECT_EQ(table.gpsMinusUtcAtUtc({1981, 7, 1, 0, 0, 0.0}), 1);
  EXPECT_EQ(table.gpsMinusUtcAtUtc({1999, 8, 22, 0, 0, 0.0}), 13);
  EXPECT_EQ(table.gpsMinusUtcAtUtc({2016, 12, 31, 23, 59, 59.0}), 17);
  EXPECT_EQ(table.gpsMinusUtcAtUtc({2017, 1, 1, 0, 0, 0.0}), 18);
  EXPECT_EQ(table.gpsMinusUtcAtUtc({2025, 8, 28, 17, 30, 0.0}), 18);
  // 2017-01-01 00:00:00 UTC is 00:00:18 GPST; one GPS second earlier UTC still had 17 leap seconds.
  const GnssTime at_step = table.utcCalendarToGps({2017, 1, 1, 0, 0, 0.0});
  EXPECT_EQ(at_step.toGpsCalendar().second, 18.0);
  EXPECT_EQ(table.gpsMinusUtcAtGps(at_step), 18);
  EXPECT_EQ(table.gpsMinusUtcAtGps(at_step - 1.0), 17);
  const CalendarTime utc = table.gpsToUtcCalendar(GnssTime::fromGpsWeekSeconds(2051, 45874.0));
  EXPECT_EQ(utc.hour, 12);
  EXPECT_EQ(utc.minute, 44);
  EXPECT_DOUBLE_EQ(utc.second, 16.0);
}

TEST(GnssTime, RinexLeapSecondLineExtendsTheTable) {
  LeapSecondTable table;
  const GnssTime future = GnssTime::fromCalendar({2030, 1, 1, 0, 0, 19.0}, TimeSystem::kGps, 0);
  EXPECT_EQ(table.gpsMinusUtcAtGps(future), 18);
  table.addLeapSecond(future, 19);
  EXPECT_EQ(table.gpsMinusUtcAtGps(future), 19);
  EXPECT_EQ(table.gpsMinusUtcAtGps(future - 1.0), 18);
  EXPECT_EQ(table.gpsMinusUtcAtGps(GnssTime::fromGpsWeekSeconds(2051, 0.0)), 18);
}

TEST(GnssTime, GpsToRosTime) {
  const LeapSecondTable table;
  // ROS = GPST - leap seconds + 315964800 s.
  const GnssTime gps = GnssTime::fromGpsWeekSeconds(2051, 45874.25);
  const RosStamp ros = table.gpsToRos(gps);
  EXPECT_EQ(ros.seconds, 1556455456);  // 2019-04-28 12:44:16 UTC
  EXPECT_EQ(ros.nanoseconds, 250000000u);
  EXPECT_EQ(ros.seconds, gps.wholeSeconds() - 18 + 315964800);
  const GnssTime back = table.rosToGps(ros);
  EXPECT_NEAR(back - gps, 0.0, 1e-9);
  // Across the 2017 leap second: ROS 1483228800 (2017-01-01 00:00:00 UTC) is GPST 00:00:18.
  const GnssTime after_leap = table.rosToGps({1483228800, 0});
  EXPECT_EQ(table.gpsMinusUtcAtGps(after_leap), 18);
  EXPECT_EQ(after_leap.toGpsCalendar().second, 18.0);
  EXPECT_EQ(table.gpsToRos(after_leap).seconds, 1483228800);
  // The GPS epoch itself is Unix time 315964800.
  EXPECT_EQ(table.gpsToRos(GnssTime()).seconds, kGpsEpochInUnixSeconds);
}

TEST(GnssTime, WeekRolloverIsResolvedAgainstAReferenceWeek) {
  // 10-bit GPS LNAV weeks: the second rollover happened 2019-04-07 (week 2048).
  EXPECT_EQ(resolveTruncatedWeek(3, 1024, 2051), 2051);
  EXPECT_EQ(resolveTruncatedWeek(1023, 1024, 2049), 2047);  // just before the 2019 rollover
  EXPECT_EQ(resolveTruncatedWeek(0, 1024, 2047), 2048);
  EXPECT_EQ(resolveTruncatedWeek(1023, 1024, 1024), 1023);  // just before the 1999 rollover
  EXPECT_EQ(resolveTruncatedWeek(333, 1024, 2381), 2381);   // 2025 walk: 2381 mod 1024 = 333
  EXPECT_EQ(resolveTruncatedWeek(2381, 8192, 2380), 2381);  // 13-bit CNAV week
  // Adding seconds across a week boundary carries into the week.
  const GnssTime end_of_week = GnssTime::fromGpsWeekSeconds(2047, 604799.5);
  EXPECT_EQ((end_of_week + 1.0).gpsWeek(), 2048);
  EXPECT_DOUBLE_EQ((end_of_week + 1.0).gpsTimeOfWeek(), 0.5);
  // A time of week outside [0, 604800) is normalized.
  EXPECT_EQ(GnssTime::fromGpsWeekSeconds(2051, -10.0).gpsWeek(), 2050);
  EXPECT_DOUBLE_EQ(GnssTime::fromGpsWeekSeconds(2051, -10.0).gpsTimeOfWeek(), 604790.0);
}

TEST(GnssTime, OtherTimeSystems) {
  const GnssTime gps = GnssTime::fromGpsWeekSeconds(2051, 45874.0);
  // BDT = GPST - 14 s, and BDT week 0 began at GPS week 1356.
  const auto [bdt_week, bdt_seconds] = gps.toSystemWeekSeconds(TimeSystem::kBeidou, 18);
  EXPECT_EQ(bdt_week, 2051 - 1356);
  EXPECT_DOUBLE_EQ(bdt_seconds, 45860.0);
  EXPECT_NEAR(GnssTime::fromSystemWeekSeconds(TimeSystem::kBeidou, bdt_week, bdt_seconds, 18) - gps, 0.0, 1e-12);
  // BDT week 0 starts 2006-01-01 00:00:00 UTC = 00:00:14 GPST.
  const GnssTime bdt_zero = GnssTime::fromSystemWeekSeconds(TimeSystem::kBeidou, 0, 0.0, 14);
  EXPECT_EQ(LeapSecondTable().gpsToRos(bdt_zero).seconds, 1136073600);
  // GST = GPST; GST week = GPS week - 1024.
  EXPECT_EQ(gps.toSystemWeekSeconds(TimeSystem::kGalileo, 18).first, 2051 - 1024);
  EXPECT_DOUBLE_EQ(gps.toSystemWeekSeconds(TimeSystem::kGalileo, 18).second, 45874.0);
  // GLONASST = UTC + 3 h: 12:44:16 UTC is 15:44:16 Moscow time.
  const CalendarTime glonass = gps.toCalendar(TimeSystem::kGlonass, 18);
  EXPECT_EQ(glonass.hour, 15);
  EXPECT_EQ(glonass.minute, 44);
  EXPECT_DOUBLE_EQ(glonass.second, 16.0);
  EXPECT_NEAR(GnssTime::fromCalendar(glonass, TimeSystem::kGlonass, 18) - gps, 0.0, 1e-12);
  TimeSystem parsed;
  ASSERT_TRUE(parseTimeSystemName("BDT", &parsed));
  EXPECT_EQ(parsed, TimeSystem::kBeidou);
  EXPECT_FALSE(parseTimeSystemName("XYZ", &parsed));
}

TEST(GnssTime, FractionsSurviveLargeSeconds) {
  const GnssTime a = GnssTime::fromGpsWeekSeconds(2381, 63057.75);
  const GnssTime b = a + 1e-9;
  EXPECT_NEAR(b - a, 1e-9, 1e-15);
  EXPECT_LT(a, b);
  EXPECT_NEAR((a + 0.123456789) - a, 0.123456789, 1e-15);
}

TEST(GnssTime, NonFiniteOrAbsurdFractionsGiveAnInvalidTime) {
  // The sanitizer run found the cast of floor(NaN) (and the fuzzer of DBL_MAX) to the integer seconds, which is
  // undefined; such a time is now invalid (NaN fraction), as the validations expect.
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::max(), -2e15}) {
    const GnssTime time(1000, bad);
    EXPECT_TRUE(std::isnan(time.fractionSeconds())) << bad;
    EXPECT_EQ(time.wholeSeconds(), 1000) << bad;
    EXPECT_TRUE(std::isnan(GnssTime::fromGpsWeekSeconds(2100, bad).gpsSeconds())) << bad;
  }
  // The largest accepted fraction still normalizes exactly.
  const GnssTime far(0, 1e15 + 0.5);
  EXPECT_EQ(far.wholeSeconds(), 1000000000000000);
  EXPECT_DOUBLE_EQ(far.fractionSeconds(), 0.5);
}

TEST(GnssTime, CivilDaysRoundTrip) {
  for (std::int64_t days = -800000; days <= 800000; days += 997) {
    int year, month, day;
    civilFromDays(days, &year, &month, &day);
    ASSERT_EQ(daysFromCivil(year, month, day), days);
  }
  EXPECT_EQ(daysFromCivil(1970, 1, 1), 0);
  EXPECT_EQ(daysFromCivil(1980, 1, 6), 3657);
  EXPECT_EQ(daysFromCivil(2000, 3, 1), 11017);
}

}  // namespace
}  // namespace rfgo::gnss
