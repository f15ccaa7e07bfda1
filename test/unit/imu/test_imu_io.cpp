// IMU CSV and noise YAML reading: round trip, clear errors, and the real files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "rfgo/imu/imu_csv.h"
#include "rfgo/imu/imu_sample.h"
#include "test_support.h"

namespace rfgo::imu {
namespace {

std::filesystem::path temporaryFile(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("rfgo_test_" + std::to_string(::getpid()) + "_" + name);
}

TEST(ImuCsv, RoundTripKeepsMicrosecondTimesAndValues) {
  std::vector<ImuSample> samples;
  for (int i = 0; i < 50; ++i) {
    ImuSample sample;
    sample.time_s = 2051 * 604800.0 + 46701.0 + i * 0.0025;
    sample.specific_force_m_per_s2 = {0.1 * i, -0.2, 9.81};
    sample.angular_rate_rad_per_s = {1e-4 * i, 0.0, -0.3};
    samples.push_back(sample);
  }
  const auto path = temporaryFile("imu.csv");
  writeImuCsv(path.string(), samples);
  InputReport report;
  const auto read = readImuCsv(path.string(), &report);
  std::filesystem::remove(path);
  ASSERT_EQ(read.size(), samples.size());
  EXPECT_TRUE(report.clean());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_NEAR(read[i].time_s, samples[i].time_s, 1e-6);
    EXPECT_NEAR((read[i].specific_force_m_per_s2 - samples[i].specific_force_m_per_s2).norm(), 0.0, 1e-8);
    EXPECT_NEAR((read[i].angular_rate_rad_per_s - samples[i].angular_rate_rad_per_s).norm(), 0.0, 1e-9);
  }
}

TEST(ImuCsv, MalformedRowsAreSkippedAndNamed) {
  const auto path = temporaryFile("bad_imu.csv");
  {
    std::ofstream stream(path);
    stream << "gps_week,gps_tow_s,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n"
           << "2051,46701.00,0,0,9.8,0,0,0\n"
           << "2051,46701.01,0,0,abc,0,0,0\n"
           << "2051,46701.02,0,0,9.8\n"
           << "2051,46701.03,0,0,9.8,0,0,nan\n"
           << "2051,46701.04,0,0,9.8,0,0,0\n";
  }
  InputReport report;
  const auto samples = readImuCsv(path.string(), &report);
  std::filesystem::remove(path);
  EXPECT_EQ(samples.size(), 2u);
  EXPECT_EQ(report.skipped_records, 3u);
  ASSERT_EQ(report.issues.size(), 3u);
  EXPECT_EQ(report.issues[0].line, 3u);
  EXPECT_EQ(report.issues[0].field, "acc_z");
  EXPECT_NE(report.issues[0].toString().find(path.string() + ":3: acc_z"), std::string::npos);
  EXPECT_EQ(report.issues[1].field, "row");
  EXPECT_EQ(report.issues[2].field, "gyro_z");
  EXPECT_THROW(readImuCsv("/nonexistent/imu.csv", &report), InputError);
}

TEST(ImuNoiseYaml, ReadsTheUrbanNavXsensFile) {
  RFGO_REQUIRE_SHARED_DATA(path, "urbannav_hk_20190428_tst/xsens_imu_noise.yaml");
  const ImuNoiseParameters noise = loadImuNoiseYaml(path.string());
  EXPECT_NEAR(noise.gyro_noise_density_rad_per_s_sqrt_hz, 1.0270904839480961e-02, 1e-15);
  EXPECT_NEAR(noise.gyro_bias_random_walk_rad_per_s2_sqrt_hz, 9.1355383994881894e-05, 1e-17);
  EXPECT_NEAR(noise.accel_noise_density_m_per_s2_sqrt_hz, 1.1197412605492375e-02, 1e-15);
  EXPECT_NEAR(noise.accel_bias_random_walk_m_per_s3_sqrt_hz, 1.1751767903346351e-04, 1e-17);
  EXPECT_DOUBLE_EQ(noise.rate_hz, 100.0);
}

TEST(ImuNoiseYaml, MissingKeyIsNamed) {
  const auto path = temporaryFile("noise.yaml");
  {
    std::ofstream stream(path);
    stream << "gyro_noise_density: 0.01\ngyro_random_walk: 1e-4\naccel_noise_density: -1\naccel_random_walk: 1e-4\n";
  }
  try {
    loadImuNoiseYaml(path.string());
    FAIL() << "a negative density must be rejected";
  } catch (const InputError& error) {
    EXPECT_EQ(error.issue().field, "accel_noise_density");
    EXPECT_EQ(error.issue().line, 3u);
  }
  std::filesystem::remove(path);
}

TEST(ImuNoiseYaml, ComplexKeyAndNonScalarValueAreNamed) {
  const auto path = temporaryFile("noise.yaml");
  const std::string densities = "gyro_noise_density: 0.01\ngyro_random_walk: 1e-4\naccel_noise_density: 0.1\n";
  const auto issueFor = [&](const std::string& content) {
    std::ofstream(path) << content;
    try {
      loadImuNoiseYaml(path.string());
    } catch (const InputError& error) {
      return error.issue();
    }
    ADD_FAILURE() << "no error for:\n" << content;
    return InputIssue{};
  };
  // A sequence as a key (yaml-cpp's "bad conversion" escaped before).
  const InputIssue complex_key = issueFor(densities + "accel_random_walk: 1e-4\n? - rate_hz\n: 100\n");
  EXPECT_EQ(complex_key.toString(), path.string() + ":5:3: a key must be a plain scalar, got a sequence");
  const InputIssue sequence_value = issueFor(densities + "accel_random_walk: [1e-4, 2e-4]\n");
  EXPECT_EQ(sequence_value.toString(), path.string() + ":4: accel_random_walk: not a number");
  std::filesystem::remove(path);
}

TEST(ImuCsv, ReadsTheRealWalkLog) {
  RFGO_REQUIRE_SHARED_DATA(path, "walk_20250828_boulder/imu.csv");
  InputReport report;
  const auto samples = readImuCsv(path.string(), &report);
  EXPECT_TRUE(report.clean()) << (report.issues.empty() ? "" : report.issues.front().toString());
  ASSERT_GT(samples.size(), 15000u);
  // ~150 Hz over ~134 s; gravity on +z of the sensor in the first rows.
  const double span_s = samples.back().time_s - samples.front().time_s;
  EXPECT_NEAR(samples.size() / span_s, 150.0, 10.0);
  EXPECT_NEAR(samples.front().specific_force_m_per_s2.norm(), 9.8, 0.3);
}

}  // namespace
}  // namespace rfgo::imu
