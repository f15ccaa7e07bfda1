#pragma once
/// Test helpers for the simulator's outputs: a modified copy of a named scenario simulated (rfgo_sim at test
/// time, test_support.h), and the rows of a CSV output such as gnss_truth.csv by column name.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "test_support.h"

namespace rfgo::test {

/// config/sim/<name>.yaml.
inline std::filesystem::path scenarioFile(const std::string& name) {
  return std::filesystem::path(RFGO_SOURCE_DIR) / "config" / "sim" / (name + ".yaml");
}

/// Simulates a modified copy of a named scenario (name `variant`, its IMU noise file made absolute); returns the
/// dataset (a test failure when rfgo_sim fails) and the YAML that was simulated.
inline std::pair<SimulatedDataset, YAML::Node> simulateVariant(const std::string& base, const std::string& variant,
                                                               const std::function<void(YAML::Node&)>& modify) {
  const std::filesystem::path directory = scratchDirectory(variant);
  YAML::Node scenario = YAML::LoadFile(scenarioFile(base).string());
  scenario["name"] = variant;
  scenario["imu"]["noise_yaml"] = (scenarioFile(base).parent_path() / "imu_noise_mems.yaml").string();
  modify(scenario);
  {
    std::ofstream file(directory / (variant + ".yaml"));
    file << scenario;
  }
  SimulatedDataset dataset = simulate((directory / (variant + ".yaml")).string());
  EXPECT_TRUE(dataset.ok()) << dataset.describe();
  return {dataset, scenario};
}

/// The rows of a comma-separated file with a header line, by column name ('#' lines and blank lines skipped).
inline std::vector<std::map<std::string, std::string>> readCsvRecords(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> records;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    if (header.empty()) {
      header = fields;
      continue;
    }
    std::map<std::string, std::string>& record = records.emplace_back();
    for (std::size_t i = 0; i < fields.size() && i < header.size(); ++i) record[header[i]] = fields[i];
  }
  return records;
}

}  // namespace rfgo::test
