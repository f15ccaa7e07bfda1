// Offline replay is deterministic: rfgo_replay run twice on the same simulated urban_canyon drive writes
// byte-identical trajectory, .pos, TUM and residual files, and status files that differ at most in the
// measured wall-clock column solve_time_s. (Offline the solver stops on its iteration limit only:
// app/offline_replay.h.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_support.h"

namespace rfgo::app {
namespace {

namespace fs = std::filesystem;

std::string readWhole(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  EXPECT_TRUE(stream.good()) << path;
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

/// The status file without its solve_time_s and covariance_time_s columns (the 6th and 7th), the two
/// wall-clock measurements.
std::string withoutSolveTime(const std::string& status) {
  std::istringstream lines(status);
  std::string line, kept;
  while (std::getline(lines, line)) {
    std::size_t start = 0;
    for (int comma = 0; comma < 5 && start != std::string::npos; ++comma) start = line.find(',', start) + 1;
    std::size_t end = line.find(',', start);
    if (end != std::string::npos) end = line.find(',', end + 1);
    kept += line.substr(0, start) + (end == std::string::npos ? "" : line.substr(end + 1)) + "\n";
  }
  return kept;
}

int run(const std::string& command) { return std::system(command.c_str()); }

TEST(ReplayDeterminism, TwoReplaysOfTheSameInputWriteIdenticalFiles) {
  const test::SimulatedDataset simulated = test::simulate("urban_canyon");
  ASSERT_TRUE(simulated.ok()) << simulated.describe();
  const fs::path& directory = simulated.directory;
  const std::string log = " >> " + (directory / "log.txt").string() + " 2>&1";
  const std::string replay = test::toolPath("rfgo_replay").string() + " --quiet --residuals --config " +
                             (fs::path(RFGO_SOURCE_DIR) / "config" / "sim_drive.yaml").string() + " --obs " +
                             simulated.observation_file.string() + " --nav " + simulated.navigation_file.string() +
                             " --imu " + simulated.imu_file.string();
  ASSERT_EQ(run(replay + " -o " + (directory / "first").string() + log), 0);
  ASSERT_EQ(run(replay + " -o " + (directory / "second").string() + log), 0);

  for (const std::string suffix : {".csv", ".pos", ".tum", "_residuals.csv"}) {
    const std::string first = readWhole(directory / ("first" + suffix));
    EXPECT_GT(first.size(), 1000u) << suffix;
    EXPECT_TRUE(first == readWhole(directory / ("second" + suffix))) << "first" << suffix << " and second" << suffix << " differ";
  }
  const std::string first_status = readWhole(directory / "first_status.csv");
  const std::string header = withoutSolveTime(first_status.substr(0, first_status.find('\n')));
  EXPECT_EQ(header.find("solve_time_s"), std::string::npos) << "the 6th column moved: " << header;
  EXPECT_EQ(header.find("covariance_time_s"), std::string::npos) << "the 7th column moved: " << header;
  EXPECT_NE(header.find("gnss_only,iterations"), std::string::npos) << header;
  EXPECT_TRUE(withoutSolveTime(first_status) == withoutSolveTime(readWhole(directory / "second_status.csv")))
      << "the status files differ beyond solve_time_s and covariance_time_s";
  test::removeSimulatedDataset(simulated);
}

}  // namespace
}  // namespace rfgo::app
