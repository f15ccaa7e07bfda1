// rfgo_benchmark --grid-search --shard K/N on a tiny simulated drive: the parts, merged with --merge-grid, give
// byte for byte the grid.csv and grid_summary.txt of the unsharded search; incomplete or mixed parts are refused.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../baselines/short_drive.h"

namespace rfgo::app {
namespace {
namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

class GridShards : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dataset_ = new test::SimulatedDataset(test::simulateShortDrive("grid_shards")); }
  static void TearDownTestSuite() { delete dataset_; }

  /// Runs rfgo_benchmark with the dataset and a 3 x 2 grid plus `extra`; returns its exit status, log in DIR/log.txt.
  static int benchmark(const fs::path& output, const std::string& extra) {
    fs::create_directories(output);
    const std::string command =
        test::toolPath("rfgo_benchmark").string() + " --obs " + dataset_->observation_file.string() + " --nav " +
        dataset_->navigation_file.string() + " --imu " + dataset_->imu_file.string() + " --reference rfgo:" +
        dataset_->truth_file.string() + " --reference-step 1 --config " +
        (fs::path(RFGO_SOURCE_DIR) / "config" / "sim_drive.yaml").string() +
        " --grid-alpha -2:0:1 --grid-scale 0.5:1:0.5 --no-plots --quiet --output-dir " + output.string() + " " + extra +
        " > " + (output / "log.txt").string() + " 2>&1";
    return std::system(command.c_str());
  }
  static int merge(const fs::path& output, const std::string& parts) {
    fs::create_directories(output);
    const std::string command = test::toolPath("rfgo_benchmark").string() + " --no-plots --output-dir " + output.string() +
                                " " + parts + " > " + (output / "log.txt").string() + " 2>&1";
    return std::system(command.c_str());
  }

  static test::SimulatedDataset* dataset_;
};
test::SimulatedDataset* GridShards::dataset_ = nullptr;

TEST_F(GridShards, TwoShardsMergedEqualTheUnshardedSearch) {
  ASSERT_TRUE(dataset_->ok()) << dataset_->describe();
  const fs::path root = dataset_->directory / "grid", whole = root / "whole", first = root / "part1", second = root / "part2",
                 merged = root / "merged";
  ASSERT_EQ(benchmark(whole, "--grid-search"), 0) << readText(whole / "log.txt");
  ASSERT_EQ(benchmark(first, "--grid-search --shard 1/2"), 0) << readText(first / "log.txt");
  ASSERT_EQ(benchmark(second, "--grid-search --shard 2/2"), 0) << readText(second / "log.txt");
  EXPECT_FALSE(fs::exists(first / "grid.csv")) << "a part writes only its part file";
  ASSERT_TRUE(fs::exists(first / "grid_shard_1_of_2.csv"));
  ASSERT_EQ(merge(merged, "--merge-grid " + first.string() + " --merge-grid " + (second / "grid_shard_2_of_2.csv").string()), 0)
      << readText(merged / "log.txt");

  const std::string whole_csv = readText(whole / "grid.csv"), whole_summary = readText(whole / "grid_summary.txt");
  // 3 alphas x 2 scales, each with a finite objective, and a choice.
  EXPECT_EQ(std::count(whole_csv.begin(), whole_csv.end(), '\n'), 7) << whole_csv;
  EXPECT_EQ(whole_csv.find("nan"), std::string::npos) << whole_csv;
  EXPECT_NE(whole_summary.find("chosen by the mean squared pseudorange residual"), std::string::npos) << whole_summary;
  EXPECT_EQ(readText(merged / "grid.csv"), whole_csv);
  EXPECT_EQ(readText(merged / "grid_summary.txt"), whole_summary);
  std::printf("grid.csv (unsharded = merged 1/2 + 2/2):\n%s%s", whole_csv.c_str(), whole_summary.c_str());
}

TEST_F(GridShards, MergeRefusesAMissingOrRepeatedPart) {
  ASSERT_TRUE(dataset_->ok()) << dataset_->describe();
  const fs::path root = dataset_->directory / "grid_bad", part = root / "part1";
  ASSERT_EQ(benchmark(part, "--grid-search --shard 1/2"), 0) << readText(part / "log.txt");
  const fs::path file = part / "grid_shard_1_of_2.csv";
  EXPECT_NE(merge(root / "missing", "--merge-grid " + file.string()), 0);
  EXPECT_NE(readText(root / "missing" / "log.txt").find("part 2/2 is missing"), std::string::npos)
      << readText(root / "missing" / "log.txt");
  EXPECT_NE(merge(root / "repeated", "--merge-grid " + file.string() + " --merge-grid " + file.string()), 0);
  EXPECT_NE(readText(root / "repeated" / "log.txt").find("part 1 is also in"), std::string::npos)
      << readText(root / "repeated" / "log.txt");
  // A damaged row names the file, line and column.
  std::string text = readText(file);
  text.replace(text.find('\n', text.find('\n') + 1) + 1, 1, "x");
  std::ofstream(root / "damaged.csv") << text;
  EXPECT_NE(merge(root / "damaged", "--merge-grid " + (root / "damaged.csv").string()), 0);
  EXPECT_NE(readText(root / "damaged" / "log.txt").find("damaged.csv:3: alpha: expected a number"), std::string::npos)
      << readText(root / "damaged" / "log.txt");
  EXPECT_FALSE(fs::exists(root / "damaged" / "grid.csv"));
}

}  // namespace
}  // namespace rfgo::app
