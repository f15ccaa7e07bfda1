// The shared IMU buffer: the body rotation, rejection of old samples, trimming, and between() against the
// definition it replaces (sample i spans [start, end] when (t_i >= start or t_i+1 > start) and
// (t_i <= end or t_i-1 < end)), on buffers with samples exactly at and between the interval ends.
#include <gtest/gtest.h>

#include <random>

#include "rfgo/imu/imu_buffer.h"

namespace rfgo::imu {
namespace {

std::vector<double> definitionTimes(const std::vector<double>& times, double start_s, double end_s) {
  std::vector<double> kept;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const bool next_after_start = i + 1 < times.size() && times[i + 1] > start_s;
    const bool previous_before_end = i > 0 && times[i - 1] < end_s;
    if ((times[i] >= start_s || next_after_start) && (times[i] <= end_s || previous_before_end)) kept.push_back(times[i]);
  }
  return kept;
}

TEST(ImuBuffer, BetweenMatchesItsDefinitionAtEveryKindOfEnd) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> spacing(0.001, 0.02);
  for (int trial = 0; trial < 200; ++trial) {
    ImuBuffer buffer;
    std::vector<double> times;
    double t = 100.0;
    const int count = trial % 7 == 0 ? trial % 3 : 50;  // also empty and one- or two-sample buffers
    for (int i = 0; i < count; ++i) {
      t += spacing(random);
      ImuSample sample;
      sample.time_s = t;
      ASSERT_TRUE(buffer.add(sample));
      times.push_back(t);
    }
    std::vector<double> ends = {99.0, 200.0, 100.3, 100.31};
    for (double time : times) ends.push_back(time);  // ends exactly on samples
    std::uniform_int_distribution<std::size_t> pick(0, ends.size() - 1);
    for (int query = 0; query < 40; ++query) {
      double start_s = ends[pick(random)], end_s = ends[pick(random)];
      if (start_s > end_s) std::swap(start_s, end_s);
      std::vector<double> got;
      for (const ImuSample& sample : buffer.between(start_s, end_s)) got.push_back(sample.time_s);
      EXPECT_EQ(got, definitionTimes(times, start_s, end_s)) << "trial " << trial << " [" << start_s << ", " << end_s << "]";
    }
  }
}

TEST(ImuBuffer, RotatesIntoTheBodyFrameAndRejectsSamplesNotNewer) {
  Eigen::Matrix3d sensor_to_body;
  sensor_to_body << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // sensor x = body y
  ImuBuffer buffer(sensor_to_body);
  ImuSample sample;
  sample.time_s = 1.0;
  sample.specific_force_m_per_s2 = Eigen::Vector3d(1.0, 0.0, 9.8);
  sample.angular_rate_rad_per_s = Eigen::Vector3d(0.0, 0.5, 0.0);
  const std::optional<ImuSample> body = buffer.add(sample);
  ASSERT_TRUE(body);
  EXPECT_TRUE(body->specific_force_m_per_s2.isApprox(Eigen::Vector3d(0.0, 1.0, 9.8)));
  EXPECT_TRUE(body->angular_rate_rad_per_s.isApprox(Eigen::Vector3d(-0.5, 0.0, 0.0)));
  EXPECT_FALSE(buffer.add(sample));  // the same stamp
  sample.time_s = 0.5;
  EXPECT_FALSE(buffer.add(sample));  // older
  EXPECT_EQ(buffer.rejectedSamples(), 2u);
  EXPECT_EQ(buffer.size(), 1u);
}

TEST(ImuBuffer, DiscardKeepsTheSampleBeforeTheKeptTime) {
  ImuBuffer buffer;
  for (int i = 0; i < 10; ++i) {
    ImuSample sample;
    sample.time_s = i;
    buffer.add(sample);
  }
  buffer.discardBefore(5.5);
  ASSERT_EQ(buffer.between(-1.0, 100.0).front().time_s, 5.0);  // 5 stays to interpolate 5.5
  buffer.discardBefore(100.0);
  EXPECT_EQ(buffer.size(), 2u);  // two are always kept
}

TEST(ImuBuffer, AngularRateIsInterpolatedBetweenTheSamplesAround) {
  std::vector<ImuSample> samples(3);
  for (int i = 0; i < 3; ++i) {
    samples[i].time_s = i;
    samples[i].angular_rate_rad_per_s = Eigen::Vector3d::Constant(10.0 * i);
  }
  EXPECT_NEAR(angularRateAt(samples, 1.25).x(), 12.5, 1e-12);
  EXPECT_NEAR(angularRateAt(samples, 0.0).x(), 0.0, 1e-12);
  EXPECT_NEAR(angularRateAt(samples, 5.0).x(), 20.0, 1e-12);  // after the last: held
  EXPECT_TRUE(angularRateAt({}, 1.0).isZero());
  EXPECT_DOUBLE_EQ(largestSampleGap(samples, 0.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(largestSampleGap({}, 0.0, 2.0), 2.0);
}

}  // namespace
}  // namespace rfgo::imu
