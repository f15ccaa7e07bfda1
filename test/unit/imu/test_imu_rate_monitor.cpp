// The IMU rate seen in the stamps: the fast average follows the rate, the usual rate holds through a short
// burst and takes over a rate that stays changed for its time constant; gaps do not count.
#include <gtest/gtest.h>

#include "rfgo/imu/imu_rate_monitor.h"

namespace rfgo::imu {
namespace {

TEST(ImuRateMonitor, FollowsTheRateAndKeepsTheUsualOneThroughABurst) {
  ImuRateMonitor monitor;
  double t = 0.0;
  for (int i = 0; i < 4000; ++i) monitor.addSampleTime(t += 0.01);  // 100 Hz for 40 s
  EXPECT_NEAR(monitor.rateHz(), 100.0, 1e-6);
  EXPECT_NEAR(monitor.usualRateHz(), 100.0, 1e-6);
  for (int i = 0; i < 400; ++i) monitor.addSampleTime(t += 0.0025);  // 400 Hz for 1 s
  EXPECT_GT(monitor.rateHz(), 300.0);
  EXPECT_LT(monitor.usualRateHz(), 110.0);  // a burst stands out
  monitor.addSampleTime(t += 5.0);          // a gap: not a rate
  EXPECT_GT(monitor.rateHz(), 300.0);
  for (int i = 0; i < 400 * 70; ++i) monitor.addSampleTime(t += 0.0025);  // 400 Hz for 70 s
  EXPECT_NEAR(monitor.usualRateHz(), 400.0, 1.0);  // a changed rate becomes the usual one
}

TEST(ImuRateMonitor, ResetForgetsThePreviousStamp) {
  ImuRateMonitor monitor;
  monitor.addSampleTime(10.0);
  monitor.addSampleTime(10.01);
  monitor.reset();
  monitor.addSampleTime(3.0);  // a stream that jumped back: no spacing from 10.01
  EXPECT_NEAR(monitor.rateHz(), 100.0, 1e-9);
  monitor.addSampleTime(3.01);
  EXPECT_NEAR(monitor.rateHz(), 100.0, 1e-6);
}

}  // namespace
}  // namespace rfgo::imu
