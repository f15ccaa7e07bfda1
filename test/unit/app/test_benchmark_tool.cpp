// rfgo_benchmark end to end on a tiny simulated scenario: the tool simulates it (rfgo_sim), runs a subset of
// the methods, and writes the tables, metrics.csv, the per-epoch CSVs, the figures and report.md.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "../baselines/short_drive.h"

namespace rfgo::app {
namespace {
namespace fs = std::filesystem;

std::map<std::string, std::map<std::string, std::string>> readMetrics(const fs::path& path) {
  std::ifstream file(path);
  std::string line;
  std::getline(file, line);
  std::vector<std::string> header;
  std::stringstream header_stream(line);
  for (std::string cell; std::getline(header_stream, cell, ',');) header.push_back(cell);
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(file, line)) {
    std::stringstream row(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    for (std::size_t i = 0; i < cells.size() && i < header.size(); ++i) rows[cells[0]][header[i]] = cells[i];
  }
  return rows;
}

TEST(BenchmarkTool, RunsEndToEndOnATinyScenario) {
  const test::SimulatedDataset sim = test::simulateShortDrive("benchmark_tool");
  const fs::path output = sim.directory / "benchmark", log = sim.directory / "benchmark.log";
  const bool plots = fs::exists("/usr/bin/python3");
  const std::string command = test::toolPath("rfgo_benchmark").string() + " --scenario " + sim.scenario_file.string() +
                              " --config " + (fs::path(RFGO_SOURCE_DIR) / "config" / "sim_drive.yaml").string() +
                              " --methods WLS,SFGO,RFGO,\"LC FGO\",\"batch RFGO\" --quiet --output-dir " + output.string() +
                              (plots ? "" : " --no-plots") + " > " + log.string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto metrics = readMetrics(output / "metrics.csv");
  // The selected rows, the EKF (always: the runtime baseline) and the SFGO run the batch starts from.
  for (const char* method : {"WLS", "EKF", "LC FGO", "SFGO", "RFGO", "batch RFGO"}) {
    ASSERT_TRUE(metrics.count(method)) << method;
    const double rmse = std::stod(metrics.at(method).at("rmse_2d_m"));
    const double availability = std::stod(metrics.at(method).at("availability_percent"));
    std::printf("%-10s availability %.1f %%, 2D RMSE %.3f m, median epoch %s ms\n", method, availability, rmse,
                metrics.at(method).at("epoch_time_median_ms").c_str());
    EXPECT_GT(availability, 85.0) << method;
    EXPECT_LT(rmse, 3.0) << method;
    EXPECT_GT(std::stod(metrics.at(method).at("epoch_time_median_ms")), 0.0) << method;
  }
  EXPECT_NEAR(std::stod(metrics.at("EKF").at("epoch_time_ratio_to_ekf")), 1.0, 1e-9);
  EXPECT_NEAR(std::stod(metrics.at("WLS").at("improvement_vs_wls_percent")), 0.0, 1e-9);
  // The fused methods beat WLS on this drive.
  EXPECT_GT(std::stod(metrics.at("RFGO").at("improvement_vs_wls_percent")), 0.0);
  for (const char* file : {"errors.csv", "trajectories.csv", "satellites.csv", "report.md"}) {
    EXPECT_TRUE(fs::exists(output / file)) << file;
  }
  {  // satellites.csv names the loss of every epoch: what the fixed kernels were configured with
    std::ifstream satellites(output / "satellites.csv");
    std::string line;
    std::getline(satellites, line);
    EXPECT_EQ(line, "method,gps_tow_s,received,used,downweighted,alpha,loss");
    std::map<std::string, std::set<std::string>> losses;
    while (std::getline(satellites, line)) {
      losses[line.substr(0, line.find(','))].insert(line.substr(line.rfind(',') + 1));
    }
    EXPECT_EQ(losses["RFGO"], std::set<std::string>{"barron"});
    EXPECT_EQ(losses["SFGO"], std::set<std::string>{"l2"});
  }
  std::ifstream report(output / "report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| RFGO |"), std::string::npos);
  EXPECT_NE(text.find("median / EKF"), std::string::npos);
  if (plots) {
    for (const char* figure : {"trajectory.png", "enu_errors.png", "error_2d_time.png", "error_2d_pdf.png", "error_2d_cdf.png",
                               "satellites.png"}) {
      EXPECT_TRUE(fs::exists(output / figure)) << figure;
      EXPECT_NE(text.find(std::string("](") + figure + ")"), std::string::npos) << figure;
    }
  }
}

TEST(BenchmarkTool, RejectsMissingInputs) {
  const fs::path log = fs::temp_directory_path() / ("rfgo_benchmark_inputs_" + std::to_string(::getpid()) + ".log");
  const auto run = [&](const std::string& arguments) {
    const std::string command = test::toolPath("rfgo_benchmark").string() + " " + arguments + " > " + log.string() + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream file(log);
    std::stringstream text;
    text << file.rdbuf();
    return std::make_pair(status, text.str());
  };
  EXPECT_NE(run("--obs x.obs").first, 0);
  // A UBX log replaces --obs/--nav, never both; without --imu it is incomplete.
  const auto both = run("--obs x.obs --ubx x.ubx --nav x.nav --imu imu.csv --reference span:x.csv");
  EXPECT_NE(both.first, 0);
  EXPECT_NE(both.second.find("--obs or --ubx, not both"), std::string::npos) << both.second;
  const auto no_imu = run("--ubx x.ubx --reference span:x.csv");
  EXPECT_NE(no_imu.first, 0);
  EXPECT_NE(no_imu.second.find("--ubx/--imu"), std::string::npos) << no_imu.second;
  // A log that does not exist is named.
  const auto missing = run("--ubx /nonexistent/walk.ubx --imu imu.csv --reference span:x.csv --no-plots --output-dir " +
                           (fs::temp_directory_path() / "rfgo_benchmark_missing_ubx").string());
  EXPECT_NE(missing.first, 0);
  EXPECT_NE(missing.second.find("/nonexistent/walk.ubx"), std::string::npos) << missing.second;
  fs::remove(log);
}

}  // namespace
}  // namespace rfgo::app
