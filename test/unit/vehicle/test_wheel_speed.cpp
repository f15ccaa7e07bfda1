// Wheel odometry input: the CSV (good rows, every kind of bad row named by line and field), the buffer's speed at a
// keyframe time, and the simulator's wheel speed (scale error, standstill, side slip in turns).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>

#include "rfgo/gnss/gnss_time.h"
#include "rfgo/sim/route.h"
#include "rfgo/sim/wheel_speed_synthesis.h"
#include "rfgo/vehicle/wheel_speed.h"
#include "rfgo/vehicle/wheel_speed_csv.h"

namespace rfgo::vehicle {
namespace {

TEST(WheelSpeedCsv, ReadsWhatItWritesAndNamesEveryBadRow) {
  const double t0 = gnss::GnssTime::fromGpsWeekSeconds(2300, 1000.0).gpsSeconds();
  std::stringstream written;
  writeWheelSpeedCsv(written, {{t0, 1.25}, {t0 + 0.1, -0.5}});
  InputReport report;
  const std::vector<WheelSpeedSample> read = readWheelSpeedCsv(written, "written", &report);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_NEAR(read[1].time_s - t0, 0.1, 1e-6);
  EXPECT_DOUBLE_EQ(read[1].forward_speed_m_per_s, -0.5);
  EXPECT_TRUE(report.clean());

  std::stringstream bad("gps_week,gps_tow_s,forward_speed_m_per_s\n"
                        "2300,1000.0,1.0\n"
                        "2300,1000.1,nan\n"           // line 3: not finite
                        "2300,1000.2\n"               // line 4: field count
                        "2300.5,1000.3,1.0\n"         // line 5: week
                        "2300,700000,1.0\n"           // line 6: time of week
                        "2300,1000.0,1.0\n"           // line 7: out of order
                        "2300,1000.4,2.0\n");
  const std::vector<WheelSpeedSample> kept = readWheelSpeedCsv(bad, "bad.csv", &report);
  ASSERT_EQ(kept.size(), 2u);
  ASSERT_EQ(report.issues.size(), 5u);
  EXPECT_EQ(report.skipped_records, 5u);
  const char* fields[] = {"forward_speed_m_per_s", "row", "gps_week", "gps_tow_s", "gps_tow_s"};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(report.issues[i].line, i + 3) << report.issues[i].toString();
    EXPECT_EQ(report.issues[i].field, fields[i]) << report.issues[i].toString();
    EXPECT_EQ(report.issues[i].source, "bad.csv");
  }
  std::stringstream empty("# nothing\n");
  EXPECT_THROW(readWheelSpeedCsv(empty, "empty.csv", nullptr), InputError);
  EXPECT_THROW(readWheelSpeedCsv("/nonexistent/wheel.csv", nullptr), InputError);
}

TEST(WheelSpeedBuffer, InterpolatesAcrossShortGapsOnlyAndRejectsDisorder) {
  WheelSpeedBuffer buffer;
  EXPECT_TRUE(buffer.add({10.0, 1.0}));
  EXPECT_TRUE(buffer.add({10.1, 2.0}));
  EXPECT_FALSE(buffer.add({10.1, 3.0}));  // duplicate
  EXPECT_FALSE(buffer.add({10.05, 3.0}));  // out of order
  EXPECT_FALSE(buffer.add({10.2, std::nan("")}));
  EXPECT_EQ(buffer.rejectedSamples(), 3u);
  EXPECT_TRUE(buffer.add({12.0, 4.0}));
  WheelSpeedLookupOptions options;  // interpolation up to 0.5 s apart, else the nearest within 0.1 s
  EXPECT_NEAR(*buffer.speedAt(10.05, options), 1.5, 1e-12);
  EXPECT_NEAR(*buffer.speedAt(10.15, options), 2.0, 1e-12);  // 1.9 s gap: the nearest, 0.05 s away
  EXPECT_FALSE(buffer.speedAt(11.0, options).has_value());     // nothing within 0.1 s
  EXPECT_FALSE(buffer.speedAt(12.2, options).has_value());     // past the newest by more than 0.1 s
  EXPECT_NEAR(*buffer.speedAt(12.05, options), 4.0, 1e-12);
}

TEST(WheelSpeedSynthesis, ScaleErrorStandstillAndSideSlip) {
  sim::RouteOptions route;
  route.origin = {22.3 * M_PI / 180.0, 114.17 * M_PI / 180.0, 10.0};
  route.start_time_s = gnss::GnssTime::fromGpsWeekSeconds(2300, 0.0).gpsSeconds();
  using Type = sim::RouteSegment::Type;
  const auto segment = [](Type type, double length_m, double angle_deg, double radius_m, double speed_kmh, double stop_s) {
    sim::RouteSegment s;
    s.type = type;
    s.length_m = length_m;
    s.turn_angle_rad = angle_deg * M_PI / 180.0;
    s.radius_m = radius_m;
    s.speed_m_per_s = speed_kmh / 3.6;
    s.stop_duration_s = stop_s;
    return s;
  };
  route.segments = {segment(Type::kStop, 0, 0, 0, 0, 5.0), segment(Type::kStraight, 200, 0, 0, 36, 0),
                    segment(Type::kTurn, 0, 90, 20, 25, 0), segment(Type::kStraight, 100, 0, 0, 36, 0),
                    segment(Type::kStop, 0, 0, 0, 0, 5.0)};
  const sim::Route planned = sim::planRoute(route);
  sim::WheelSpeedSynthesisOptions options;
  options.noise_std_m_per_s = 0.0;
  options.resolution_m_per_s = 0.0;
  const auto samples = sim::synthesizeWheelSpeed(planned.trajectory, route.start_time_s,
                                                 route.start_time_s + planned.duration_s, options);
  ASSERT_GT(samples.size(), 100u);
  EXPECT_DOUBLE_EQ(samples.front().forward_speed_m_per_s, 0.0);  // standing: exactly zero
  double largest_lateral = 0.0;
  for (const WheelSpeedSample& sample : samples) {
    const sim::VehicleState state = planned.trajectory.state(sample.time_s);
    const double truth = sim::trueOdometerSpeed(state, options.odometer_lever_arm_body_m);
    if (std::abs(truth) > 1.0) {
      EXPECT_NEAR(sample.forward_speed_m_per_s / truth, 1.0 + options.scale_error, 1e-9);
    }
    const Eigen::Vector3d body = state.rotation_enu_body.transpose() * state.velocity_enu_m_per_s;
    largest_lateral = std::max(largest_lateral, std::abs(body.y()));
  }
  // 25 km/h on a 20 m radius: 2.4 m/s^2 lateral, a quarter of a degree per m/s^2: ~0.07 m/s of side slip.
  EXPECT_GT(largest_lateral, 0.03);
  EXPECT_LT(largest_lateral, 0.2);
}

}  // namespace
}  // namespace rfgo::vehicle
